#pragma once
// results.json: every evidence group, the metrics of every scenario run (not their series: those are in
// the CSV files), the Monte Carlo summary and the reproducibility record. No timings: the same
// configuration and seeds give the same bytes.
#include <nlohmann/json.hpp>

#include "campaign/results.hpp"

namespace afsmc::reports {

nlohmann::json metrics_json(const sim::Metrics& m);
nlohmann::json results_json(const campaign::Results& r);

}  // namespace afsmc::reports
