#include "campaign/results.hpp"

namespace afsmc::campaign {

const EvidenceGroup* Results::group(const std::string& key) const {
  for (const auto& g : groups)
    if (g.key == key) return &g;
  return nullptr;
}

EvidenceGroup* Results::group(const std::string& key) {
  for (auto& g : groups)
    if (g.key == key) return &g;
  return nullptr;
}

const Evidence* Results::find(const std::string& evidence_id) const {
  for (const auto& g : groups)
    for (const auto& e : g.items)
      if (e.id == evidence_id) return &e;
  return nullptr;
}

const ScenarioRun* Results::run(const std::string& scenario, const std::string& controller) const {
  for (const auto& r : runs)
    if (r.scenario == scenario && r.controller == controller) return &r;
  return nullptr;
}

Verdict overall_gating(const Results& r) {
  Verdict v = Verdict::Inconclusive;
  bool any = false;
  for (const auto& g : r.groups) {
    if (!g.gating) continue;
    v = any ? combine(v, overall(g.items)) : overall(g.items);
    any = true;
  }
  return v;
}

double Timings::total() const {
  if (wall > 0.0) return wall;
  double t = 0.0;
  for (const auto& [name, s] : steps) t += s;
  return t;
}

}  // namespace afsmc::campaign
