#include "campaign/evidence_from_json.hpp"

#include <limits>

#include "campaign/json_fields.hpp"
#include "common/errors.hpp"

namespace afsmc::campaign {

double number_from_json(const nlohmann::json& v, const std::string& field) {
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (v.is_string()) {  // the lossless form (common/evidence_json.hpp)
    const std::string s = v.get<std::string>();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "-nan") return -std::numeric_limits<double>::quiet_NaN();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
  }
  if (!v.is_number()) throw InputError(field, "expected a number, null, \"inf\", \"-inf\" or \"nan\"");
  return v.get<double>();
}

namespace {

double number(const nlohmann::json& v, const std::string& field) { return number_from_json(v, field); }

const auto& at = json_member;

Verdict verdict_of(const std::string& s, const std::string& field) {
  if (s == "PASS") return Verdict::Pass;
  if (s == "FAIL") return Verdict::Fail;
  if (s == "INCONCLUSIVE") return Verdict::Inconclusive;
  throw InputError(field, "unknown verdict '" + s + "'");
}

Strength strength_of(const std::string& s, const std::string& field) {
  for (Strength x : {Strength::Certified, Strength::Searched, Strength::Sampled, Strength::Simulated,
                     Strength::Identity, Strength::Fact})
    if (s == to_string(x)) return x;
  throw InputError(field, "unknown strength '" + s + "'");
}

}  // namespace

namespace {

Evidence read_evidence(const nlohmann::json& j, const std::string& field) {
  Evidence e;
  e.id = json_text(j, "id", field);
  e.equation = json_text(j, "equation", field);
  const auto& items = at(j, "paper_items", field);
  if (!items.is_array()) throw InputError(field + ".paper_items", "must be an array of the paper's item names");
  for (std::size_t k = 0; k < items.size(); ++k) {
    const std::string where = field + ".paper_items[" + std::to_string(k) + "]";
    if (!items[k].is_string()) throw InputError(where, "must be a string such as \"eq. (9)\"");
    const auto item = paper_item_from_string(items[k].get<std::string>());
    if (!item) throw InputError(where, "unknown paper item '" + items[k].get<std::string>() + "'");
    e.paper_items.push_back(*item);
  }
  e.claim = json_text(j, "claim", field);
  e.verdict = verdict_of(json_text(j, "verdict", field), field + ".verdict");
  e.strength = strength_of(json_text(j, "strength", field), field + ".strength");
  e.region = json_text(j, "region", field);
  e.samples = at(j, "samples", field).get<std::size_t>();
  e.solver_runs = at(j, "solver_runs", field).get<std::size_t>();
  e.worst_label = json_text(j, "worst_label", field);
  e.worst = number(at(j, "worst", field), field + ".worst");
  e.tolerance = number(at(j, "tolerance", field), field + ".tolerance");
  for (const auto& [k, v] : at(j, "counterexample", field).items()) {
    std::vector<double> xs;
    for (const auto& x : v) xs.push_back(number(x, field + ".counterexample." + k));
    e.counterexample[k] = xs;
  }
  const auto& seed = at(j, "seed", field);
  if (!seed.is_null()) e.seed = seed.get<std::uint64_t>();
  for (const auto& s : at(j, "solver_status", field)) e.solver_status.push_back(s.get<std::string>());
  for (const auto& [k, v] : at(j, "figures", field).items()) e.figures[k] = number(v, field + ".figures." + k);
  for (const auto& n : at(j, "notes", field)) e.notes.push_back(n.get<std::string>());
  return e;
}

}  // namespace

Evidence evidence_from_json(const nlohmann::json& j, const std::string& field) {
  return reading_json(field, [&] { return read_evidence(j, field); });
}

std::optional<EvidenceGroup> group_from_results_json(const nlohmann::json& results, const std::string& key) {
  for (const auto& g : at(results, "groups", "results")) {
    if (json_text(g, "key", "results.groups[]") != key) continue;
    EvidenceGroup out{
        key, json_text(g, "title", "results.groups." + key), at(g, "gating", "results.groups." + key).get<bool>(), {}};
    for (const auto& e : at(g, "evidence", "results.groups." + key))
      out.items.push_back(evidence_from_json(e, "results.groups." + key + ".evidence"));
    return out;
  }
  return std::nullopt;
}

}  // namespace afsmc::campaign
