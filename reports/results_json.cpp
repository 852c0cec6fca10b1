#include "reports/results_json.hpp"
#include "gate/gate.hpp"

#include "common/evidence_json.hpp"

namespace afsmc::reports {

nlohmann::json metrics_json(const sim::Metrics& m) {
  nlohmann::json joints = nlohmann::json::array();
  for (const auto& j : m.joint) {
    nlohmann::json o = nlohmann::json::object();
    for (const auto& f : sim::joint_metric_fields()) o[f.name] = number_or_null(j.*f.value);
    o["settled"] = j.settled;
    o["reached"] = j.reached;
    joints.push_back(o);
  }
  return {{"complete", m.complete},
          {"status", m.status},
          {"duration", number_or_null(m.duration)},
          {"joints", joints},
          {"lyapunov_increases", m.lyapunov_increases},
          {"lyapunov_intervals_outside", m.lyapunov_intervals_outside}};
}

namespace {

nlohmann::json groups_json(const campaign::Results& r) {
  nlohmann::json groups = nlohmann::json::array();
  for (const auto& g : r.groups) {
    groups.push_back({{"key", g.key},
                      {"title", g.title},
                      {"gating", g.gating},
                      {"verdict", to_string(overall(g.items))},
                      {"evidence", g.items}});
  }
  return groups;
}

nlohmann::json runs_json(const std::vector<campaign::ScenarioRun>& list) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& run : list) {
    nlohmann::json limit = nlohmann::json::array();
    for (int i = 0; i < 3; ++i) limit.push_back(number_or_null(run.torque_limit[i]));  // null: no limit
    runs.push_back({{"scenario", run.scenario},
                    {"controller", run.controller},
                    {"under_test", run.under_test},
                    {"paper_figures", run.paper_figures},
                    {"status", run.status},
                    {"message", run.message},
                    {"end_time", number_or_null(run.end_time)},
                    {"samples", run.series.size()},
                    {"torque_limit", limit},
                    {"metrics", metrics_json(run.metrics)}});
  }
  return runs;
}

nlohmann::json comparison_json(const campaign::Results& r) {
  nlohmann::json comparison = nlohmann::json::array();
  for (const campaign::MonteCarloComparison& c : r.monte_carlo_comparison)
    comparison.push_back({{"baseline", c.baseline},
                          {"paired", c.paired},
                          {"failed", c.failed},
                          {"mean_iae_under_test", c.mean_under_test},
                          {"mean_iae_baseline", c.mean_baseline},
                          {"mean_iae_difference", c.mean_difference},
                          {"half_width_95", c.half_width},
                          {"wins", c.wins}});
  return comparison;
}

nlohmann::json monte_carlo_json(const campaign::Results& r) {
  nlohmann::json mc = nlohmann::json::object();
  mc["ran"] = r.monte_carlo.ran;
  if (r.monte_carlo.ran) {
    const auto& s = r.monte_carlo.summary;
    nlohmann::json stats = nlohmann::json::array();
    for (const auto& m : s.metrics) {
      nlohmann::json mean = nlohmann::json::array(), mn = nlohmann::json::array(), mx = nlohmann::json::array();
      for (int i = 0; i < 3; ++i) {
        mean.push_back(number_or_null(m.mean[static_cast<std::size_t>(i)]));
        mn.push_back(number_or_null(m.min[static_cast<std::size_t>(i)]));
        mx.push_back(number_or_null(m.max[static_cast<std::size_t>(i)]));
      }
      stats.push_back({{"name", m.name}, {"mean", mean}, {"min", mn}, {"max", mx}, {"undefined", m.undefined}});
    }
    mc["scenario"] = r.monte_carlo.scenario;
    mc["seed"] = r.monte_carlo.config.seed;
    mc["runs"] = s.runs;
    mc["complete"] = s.complete;
    mc["failures"] = s.failures;
    mc["by_status"] = s.by_status;
    mc["lyapunov_monotone"] = s.lyapunov_monotone;
    mc["metrics"] = stats;
    mc["failed_runs"] = r.monte_carlo.failures;
  }
  return mc;
}

nlohmann::json reproducibility_json(const campaign::Reproducibility& p) {
  return {{"study", p.study_name},
          {"config_source", p.config_source},
          {"config_hash_fnv1a64", p.config_hash},
          {"effective_hash_fnv1a64", p.effective_hash},
          {"quick", p.quick},
          {"effective_changes", p.effective_changes},
          {"seeds", p.seeds},
          {"versions", p.versions},
          {"afsmc_version", p.afsmc_version},
          {"git_commit", p.git_commit}};
}

}  // namespace

nlohmann::json results_json(const campaign::Results& r) {
  return {{"format", "afsmc-results"},
          {"format_version", 1},
          {"study", r.study_name},
          {"description", r.study_description},
          {"controller", r.controller},
          {"law", r.law},
          {"switching", r.switching},
          {"plant_variant", r.plant_variant},
          {"nominal_variant", r.nominal_variant},
          {"verdict", to_string(gate::gate_verdict(r))},
          {"groups", groups_json(r)},
          {"runs", runs_json(r.runs)},
          {"equal_torque_runs", runs_json(r.equal_torque_runs)},
          {"monte_carlo", monte_carlo_json(r)},
          {"monte_carlo_comparison", comparison_json(r)},
          {"reproducibility", reproducibility_json(r.repro)}};
}

}  // namespace afsmc::reports
