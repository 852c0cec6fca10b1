#include "reports/markdown.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "campaign/groups.hpp"
#include "common/errors.hpp"
#include "common/text_format.hpp"
#include "reports/figures.hpp"
#include "reports/markdown_blocks.hpp"
#include "reports/report_sections.hpp"
#include "reports/results_json.hpp"
#include "reports/svg_plot.hpp"
#include "reports/tuning_text.hpp"

namespace afsmc::reports {

using namespace md;

namespace {

std::string main_body(const campaign::Results& r, const campaign::RenderOptions& o) {
  using namespace sections;
  return header_section(r, o) + verdict_summary_section(r) + assumptions_section(r) + traceability_section(r) +
         claims_section(r) + errata_section(r) + k_analysis_section(r) + comparison_section(r) +
         monte_carlo_section(r) + sensitivity_section(r);
}

std::string appendix_body(const campaign::Results& r, const campaign::RenderOptions& o) {
  using namespace sections;
  return heading(1, "Stability report, appendix: the checks in detail (study " + md_escape(r.study_name) + ")") +
         "Every check behind the verdicts of [the report](stability.md), group by group. Scope and verdict of each "
         "are in the report's [verdict summary](stability.md#verdict-summary).\n\n" +
         model_section(r) + fuzzy_section(r) + obligations_section(r) + certificates_section(r) +
         scenarios_section(r, o) + tuning_section(r) + properties_section(r) + reproducibility_section(r);
}

// The anchors of a document's headings.
std::vector<std::string> heading_anchors(const std::string& md) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos < md.size()) {
    const auto end = md.find('\n', pos);
    const std::string line = md.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    if (!line.empty() && line[0] == '#') {
      const auto text = line.find(' ');
      if (text != std::string::npos) out.push_back(md_anchor(line.substr(text + 1)));
    }
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  return out;
}

// Links "](#a)" to an anchor that only `other` has point into `other_file`.
std::string relink(const std::string& md, const std::string& other, const std::string& other_file) {
  const std::vector<std::string> own = heading_anchors(md), theirs = heading_anchors(other);
  std::string out;
  std::size_t pos = 0;
  for (;;) {
    const auto at = md.find("](#", pos);
    if (at == std::string::npos) break;
    const auto close = md.find(')', at);
    if (close == std::string::npos) break;
    const std::string anchor = md.substr(at + 3, close - at - 3);
    const bool elsewhere = std::find(own.begin(), own.end(), anchor) == own.end() &&
                           std::find(theirs.begin(), theirs.end(), anchor) != theirs.end();
    out += md.substr(pos, at - pos) + "](" + (elsewhere ? other_file : std::string()) + "#" + anchor + ")";
    pos = close + 1;
  }
  return out + md.substr(pos);
}

}  // namespace

std::string render_stability_md(const campaign::Results& r, const campaign::RenderOptions& o) {
  return relink(main_body(r, o), appendix_body(r, o), kAppendixFile);
}

std::string render_appendix_md(const campaign::Results& r, const campaign::RenderOptions& o) {
  return relink(appendix_body(r, o), main_body(r, o), "stability.md");
}

std::vector<ReportFile> render_report(const campaign::Results& r, const campaign::RenderOptions& o) {
  std::vector<ReportFile> files;
  files.push_back({"stability.md", render_stability_md(r, o)});
  files.push_back({kAppendixFile, render_appendix_md(r, o)});
  for (const auto& run : r.runs) {
    if (run.under_test)
      for (const auto& f : run_figures(run)) files.push_back({f.file, render_svg(f.figure)});
    files.push_back({run_csv_file(run), run_csv(run, o.csv_every)});
  }
  for (const auto& f : phase_plane_figures(r)) files.push_back({f.file, render_svg(f.figure)});
  for (const auto& f : certified_set_figures(r)) files.push_back({f.file, render_svg(f.figure)});
  for (const auto& f : enclosure_figures(r)) files.push_back({f.file, render_svg(f.figure)});
  std::vector<std::string> done;
  for (const auto& run : r.runs) {
    if (std::find(done.begin(), done.end(), run.scenario) != done.end()) continue;
    done.push_back(run.scenario);
    const NamedFigure f = comparison_figure(r, run.scenario);
    files.push_back({f.file, render_svg(f.figure)});
  }
  if (r.tuning) {
    for (const auto& f : tuning_figures(*r.tuning)) files.push_back({f.file, render_svg(f.figure)});
    files.push_back({"data/tuning-evaluations.csv", tuning_evaluations_csv(*r.tuning)});
    files.push_back({"data/tuning-sensitivity.csv", tuning_sensitivity_csv(*r.tuning)});
  }
  files.push_back({"results.json", results_json(r).dump(2) + "\n"});
  return files;
}

std::string render_timings_md(const campaign::Timings& t, const campaign::Results& r) {
  std::string s = heading(1, "Timings: study " + md_escape(r.study_name));
  s += "Wall-clock seconds per step of `afsmc report` (not deterministic; [the report](stability.md) is). The proof "
       "obligations run in a second thread beside the other steps, so the steps add up to more than the total.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& [name, sec] : t.steps) rows.push_back({md_escape(name), fmt_num(sec, 3)});
  rows.push_back({"**total (wall clock)**", fmt_num(t.total(), 3)});
  return s + table({"step", "seconds"}, rows);
}

void write_report(const std::string& dir, const campaign::Results& r, const campaign::Timings& t,
                  const campaign::RenderOptions& o) {
  namespace fs = std::filesystem;
  auto files = render_report(r, o);
  files.push_back({"timings.md", render_timings_md(t, r)});
  for (const auto& f : files) {
    const fs::path path = fs::path(dir) / f.path;
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    if (ec) throw IoError("cannot create directory '" + path.parent_path().string() + "': " + ec.message());
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << f.content;
    out.close();
    if (!out) throw IoError("cannot write '" + path.string() + "'");
  }
}

}  // namespace afsmc::reports
