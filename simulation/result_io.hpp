#pragma once
// Machine-readable output of simulations: JSON (nlohmann; NaN = "does not exist" is written as null)
// and CSV with shortest round-trip decimals. Deterministic: same result, same bytes.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "simulation/closed_loop.hpp"
#include "simulation/metrics.hpp"
#include "simulation/monte_carlo.hpp"

namespace afsmc::sim {

// [{"joint": 1, "iae": …, …, "settled": bool, "reached": bool}, … × 3]
nlohmann::json joint_metrics_json(const Metrics& m);
// {"status", "message", "end_time", "flag_name", "complete", "metrics": [× 3], "lyapunov": {…}, "integrator": {…}}
nlohmann::json to_json(const SimulationResult& r, const Metrics& m);
// {"status": "ok" | "incomplete", "runs", "complete", "failures", "by_status", "lyapunov_monotone",
//  "statistics": {metric: {"mean": [3], "min": [3], "max": [3], "undefined": [3]}}, "run_status": [...]}
nlohmann::json to_json(const MonteCarloResult& r);

// Header "time,q1,q2,q3,qd1,qd2,qd3,qdes1,…,e1,…,s1,…,lambda1,…,tau1,…,V" (qd = q̇, qdes = q_d), one row per sample.
void write_series_csv(std::ostream& os, const std::vector<Sample>& series);
// One row per Monte Carlo run: run, seed, status, then <metric><joint> for every per-joint metric.
void write_runs_csv(std::ostream& os, const std::vector<MonteCarloRun>& runs);

// Shortest decimal that reads back to the same double ("nan"/"inf" spelled out).
std::string format_double(double x);

}  // namespace afsmc::sim
