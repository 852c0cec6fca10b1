#include "common/evidence_text.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "common/text_format.hpp"

namespace afsmc {

double figure_or_nan(const Evidence* e, const std::string& name) {
  if (!e) return std::nan("");
  const auto it = e->figures.find(name);
  return it == e->figures.end() ? std::nan("") : it->second;
}

std::string key_figure(const Evidence& e) {
  if (std::isnan(e.worst) && e.samples == 0) return "nothing evaluated";
  std::string s = (e.worst_label.empty() ? std::string("worst") : e.worst_label) + " = " + fmt_num(e.worst);
  if (std::isfinite(e.tolerance) || std::isinf(e.tolerance)) s += " (tolerance " + fmt_num(e.tolerance) + ")";
  return s;
}

std::string counterexample_text(const Evidence& e) {
  std::string s;
  for (const auto& [name, v] : e.counterexample) {
    if (!s.empty()) s += ", ";
    s += name + " = [";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt_exact(v[i]);
    s += "]";
  }
  return s;
}

std::string solver_status_summary(const Evidence& e) {
  std::vector<std::pair<std::string, std::size_t>> counts;
  for (const auto& st : e.solver_status) {
    auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& p) { return p.first == st; });
    if (it == counts.end()) counts.emplace_back(st, 1);
    else ++it->second;
  }
  std::string s;
  for (const auto& [st, n] : counts) s += (s.empty() ? "" : ", ") + st + (n > 1 ? " x " + std::to_string(n) : "");
  return s;
}

std::string evidence_details(const Evidence& e) {
  std::string s;
  s += "id: " + e.id + "\n";
  s += "equation: " + e.equation + "\n";
  s += "claim: " + e.claim + "\n";
  s += "verdict: " + std::string(to_string(e.verdict)) + "\n";
  if (!e.region.empty()) s += "region: " + e.region + "\n";
  s += "samples: " + std::to_string(e.samples) + ", solver runs: " + std::to_string(e.solver_runs) + "\n";
  s += "worst: " + key_figure(e) + "\n";
  const std::string cx = counterexample_text(e);
  if (!cx.empty()) s += "counterexample: " + cx + "\n";
  if (e.seed) s += "seed: " + std::to_string(*e.seed) + "\n";
  if (!e.solver_status.empty()) s += "solver status: " + solver_status_summary(e) + "\n";
  for (const auto& [k, v] : e.figures) s += "figure " + k + " = " + fmt_num(v, 6) + "\n";
  for (const auto& n : e.notes) s += "note: " + n + "\n";
  return s;
}

std::string figures_text(const Evidence& e) {
  std::string s;
  for (const auto& [k, v] : e.figures) {
    if (k == "points_evaluated" || k == "points_not_evaluated" || k == "points_violating") continue;
    s += (s.empty() ? "" : ", ") + k + " = " + fmt_num(v);
  }
  return s;
}

}  // namespace afsmc
