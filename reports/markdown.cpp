#include "reports/markdown.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "common/errors.hpp"
#include "reports/figures.hpp"
#include "reports/markdown_blocks.hpp"
#include "reports/report_sections.hpp"
#include "reports/results_json.hpp"
#include "reports/svg_plot.hpp"
#include "reports/text_format.hpp"
#include "reports/tuning_text.hpp"

namespace afsmc::reports {

using namespace md;

std::string section_anchor(const std::string& group_key, const std::string& case_name) {
  if (group_key.rfind("model.", 0) == 0) return "model-structural-checks";
  if (group_key == "obligations") return case_name.empty() ? "proof-obligations" : md_anchor("Obligation " + case_name);
  if (group_key == "properties") return case_name.empty() ? "property-suite" : md_anchor("Property group " + case_name);
  if (group_key == "scenarios") {
    // case "scenario.<name>.<controller>"
    const auto a = case_name.find('.'), b = case_name.rfind('.');
    if (a == std::string::npos || b == a) return "closed-loop-scenarios";
    return md_anchor("Scenario " + case_name.substr(a + 1, b - a - 1));
  }
  if (group_key == "properties.claims") return "comparison-properties-not-gated";
  if (group_key == "monte_carlo") return "monte-carlo-robustness";
  if (group_key == "claims") return "the-papers-claims";
  if (group_key == "errata") return "errata";
  if (group_key == "certificates") return "certified-enclosures";
  if (group_key == "entry_times") return "trajectories-meet-the-certificates";
  if (group_key == "enclosures") return "validated-enclosures-of-the-runs";
  if (group_key == "tuning") return "tuning-search";
  return "verdict-summary";
}

std::string render_stability_md(const Results& r, const RenderOptions& o) {
  using namespace sections;
  return header_section(r, o) + verdict_summary_section(r) + traceability_section(r) + claims_section(r) +
         errata_section(r) + model_section(r) + fuzzy_section(r) + obligations_section(r) + certificates_section(r) +
         k_analysis_section(r) + scenarios_section(r, o) + comparison_section(r) + tuning_section(r) +
         monte_carlo_section(r) + properties_section(r) + sensitivity_section(r) + reproducibility_section(r);
}

std::vector<ReportFile> render_report(const Results& r, const RenderOptions& o) {
  std::vector<ReportFile> files;
  files.push_back({"stability.md", render_stability_md(r, o)});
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

std::string render_timings_md(const Timings& t, const Results& r) {
  std::string s = heading(1, "Timings: study " + md_escape(r.study_name));
  s += "Wall-clock seconds per step of `afsmc report` (not deterministic; [the report](stability.md) is). The proof "
       "obligations run in a second thread beside the other steps, so the steps add up to more than the total.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& [name, sec] : t.steps) rows.push_back({md_escape(name), fmt_num(sec, 3)});
  rows.push_back({"**total (wall clock)**", fmt_num(t.total(), 3)});
  return s + table({"step", "seconds"}, rows);
}

void write_report(const std::string& dir, const Results& r, const Timings& t, const RenderOptions& o) {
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
