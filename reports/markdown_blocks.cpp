#include "reports/markdown_blocks.hpp"

#include <cctype>

#include "common/evidence_text.hpp"
#include "common/text_format.hpp"
#include "proofs/region_point.hpp"

namespace afsmc::reports::md {

std::string link(const std::string& text, const std::string& anchor) { return "[" + text + "](#" + anchor + ")"; }

std::string verdict_md(Verdict v) { return std::string("**") + to_string(v) + "**"; }

std::string table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows) {
  std::string t = "|";
  for (const auto& h : head) t += " " + h + " |";
  t += "\n|";
  for (std::size_t i = 0; i < head.size(); ++i) t += " --- |";
  t += "\n";
  for (const auto& r : rows) {
    t += "|";
    for (const auto& c : r) t += " " + (c.empty() ? std::string(" ") : c) + " |";
    t += "\n";
  }
  return t + "\n";
}

std::string heading(int level, const std::string& text) {
  return std::string(static_cast<std::size_t>(level), '#') + " " + text + "\n\n";
}

// Counterexample with 4 significant digits, for table cells.
std::string point_short(const Evidence& e) {
  std::string s;
  for (const auto& [name, v] : e.counterexample) {
    if (!s.empty()) s += ", ";
    s += name + " = " + fmt_vec(v);
  }
  return s;
}

// Evidence computed on the study's own plant, controller and law, so that `afsmc eval` on the study re-derives
// it: the obligations, the certificates, and the sampled experiment on eq. (10)'s scope (the same system on the
// paper's wider region) with the claim it decides. The other errata change the law, the constants or the model.
bool replays_on_study(const Evidence& e) {
  const std::string& id = e.id;
  const bool obligation = id.size() > 1 && id[0] == 'O' && std::isdigit(static_cast<unsigned char>(id[1]));
  return obligation || id.rfind("C.", 0) == 0 || id.rfind("R.", 0) == 0 || id == "errata.eq10.global" ||
         id == "claim.stable";
}

// A table of evidence with, below it, the full counterexamples of what did not pass and every note.
std::string evidence_block(const std::vector<Evidence>& items, const std::string& config_source, bool show_figures) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& e : items) {
    rows.push_back({md_code(e.id), md_escape(e.claim), verdict_md(e.verdict), to_string(e.strength),
                    std::to_string(e.samples), md_escape(key_figure(e)), md_escape(point_short(e))});
  }
  std::string s = table({"check", "claim", "verdict", "strength", "points", "worst (tolerance)", "at"}, rows);
  std::string details;
  for (const auto& e : items) {
    std::string lines;
    if (!e.region.empty()) lines += "  - region: " + md_escape(e.region) + "\n";
    if (e.seed) lines += "  - seed: " + std::to_string(*e.seed) + "\n";
    if (e.solver_runs) lines += "  - solver runs: " + std::to_string(e.solver_runs) + "\n";
    if (!e.solver_status.empty()) lines += "  - solver status: " + md_escape(solver_status_summary(e)) + "\n";
    if (e.verdict != Verdict::Pass && !e.counterexample.empty())
      lines += "  - counterexample (exact): " + md_code(counterexample_text(e)) + "\n";
    if (e.verdict != Verdict::Pass && replays_on_study(e) && proofs::point_of_description(e.counterexample))
      lines +=
          "  - replay: " +
          md_code("afsmc eval" + (config_source.rfind("built-in default", 0) == 0 ? "" : " --config " + config_source) +
                  " --from-evidence " + e.id + " --results results.json") +
          "\n";
    if (show_figures) {
      const std::string f = figures_text(e);
      if (!f.empty()) lines += "  - figures: " + md_escape(f) + "\n";
    }
    for (const auto& n : e.notes) lines += "  - " + md_escape(n) + "\n";
    if (!lines.empty()) details += "- " + md_code(e.id) + " (" + md_escape(e.equation) + ")\n" + lines;
  }
  if (!details.empty()) s += details + "\n";
  return s;
}

std::string figure_md(const NamedFigure& f) {
  return "![" + md_escape(f.caption) + "](" + f.file + ")\n\n*" + md_escape(f.caption) + "*\n\n";
}

const campaign::EvidenceGroup& group_or_empty(const campaign::Results& r, const std::string& key) {
  static const campaign::EvidenceGroup kEmpty{};
  const campaign::EvidenceGroup* g = r.group(key);
  return g ? *g : kEmpty;
}

}  // namespace afsmc::reports::md
