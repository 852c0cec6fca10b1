#include "common/evidence_json.hpp"

#include <cmath>

namespace afsmc {

nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json number_lossless(double x) {
  if (std::isfinite(x)) return x;
  if (std::isnan(x)) return std::signbit(x) ? "-nan" : "nan";  // the sign shows in printf's output
  return x > 0 ? "inf" : "-inf";
}

namespace {

nlohmann::json evidence_json(const Evidence& e, nlohmann::json (*number_or_null)(double)) {
  nlohmann::json cx = nlohmann::json::object();
  for (const auto& [k, v] : e.counterexample) {
    nlohmann::json arr = nlohmann::json::array();
    for (double x : v) arr.push_back(number_or_null(x));
    cx[k] = arr;
  }
  nlohmann::json items = nlohmann::json::array();
  for (PaperItem p : e.paper_items) items.push_back(to_string(p));
  nlohmann::json figs = nlohmann::json::object();
  for (const auto& [k, v] : e.figures) figs[k] = number_or_null(v);
  return nlohmann::json{{"id", e.id},
                        {"equation", e.equation},
                        {"paper_items", items},
                        {"claim", e.claim},
                        {"verdict", to_string(e.verdict)},
                        {"strength", to_string(e.strength)},
                        {"region", e.region},
                        {"samples", e.samples},
                        {"solver_runs", e.solver_runs},
                        {"worst_label", e.worst_label},
                        {"worst", number_or_null(e.worst)},
                        {"tolerance", number_or_null(e.tolerance)},
                        {"counterexample", cx},
                        {"seed", e.seed ? nlohmann::json(*e.seed) : nlohmann::json(nullptr)},
                        {"solver_status", e.solver_status},
                        {"figures", figs},
                        {"notes", e.notes}};
}

}  // namespace

void to_json(nlohmann::json& j, const Evidence& e) { j = evidence_json(e, number_or_null); }
nlohmann::json evidence_lossless(const Evidence& e) { return evidence_json(e, number_lossless); }

}  // namespace afsmc
