#include "campaign/monte_carlo_comparison.hpp"

#include <cmath>
#include <limits>

#include "campaign/collect.hpp"
#include "control/validate.hpp"
#include "simulation/monte_carlo.hpp"
#include "study/load.hpp"

namespace afsmc::campaign {

namespace {

std::vector<sim::MonteCarloRun> campaign_of(const study::Study& s, const model::Model<double>& plant,
                                            control::ControllerKind kind) {
  const sim::Scenario& sc = study::find_scenario(s, s.monte_carlo.scenario, "monte_carlo.scenario");
  return sim::run_monte_carlo(plant, control::with_kind(s.controller, kind), sc, s.integrator, s.monte_carlo,
                              s.plant.torque_limit)
      .runs;
}

MonteCarloComparison paired(const std::string& baseline, const std::vector<sim::MonteCarloRun>& under_test,
                            const std::vector<sim::MonteCarloRun>& other) {
  MonteCarloComparison c;
  c.baseline = baseline;
  std::array<std::vector<double>, 3> diff;
  for (std::size_t k = 0; k < under_test.size() && k < other.size(); ++k) {
    if (under_test[k].status != sim::RunStatus::Ok || other[k].status != sim::RunStatus::Ok) {
      ++c.failed;
      continue;
    }
    ++c.paired;
    for (std::size_t i = 0; i < 3; ++i) {
      const double a = under_test[k].metrics.joint[i].iae, b = other[k].metrics.joint[i].iae;
      c.mean_under_test[i] += a;
      c.mean_baseline[i] += b;
      diff[i].push_back(a - b);
      if (a < b) ++c.wins[i];
    }
  }
  const double n = c.paired;
  for (std::size_t i = 0; i < 3; ++i) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    c.mean_under_test[i] = n > 0 ? c.mean_under_test[i] / n : nan;
    c.mean_baseline[i] = n > 0 ? c.mean_baseline[i] / n : nan;
    double mean = 0.0;
    for (double d : diff[i]) mean += d;
    mean = n > 0 ? mean / n : nan;
    double ss = 0.0;
    for (double d : diff[i]) ss += (d - mean) * (d - mean);
    c.mean_difference[i] = mean;
    c.half_width[i] = n >= 2 ? 1.96 * std::sqrt(ss / (n - 1)) / std::sqrt(n) : nan;
  }
  return c;
}

}  // namespace

std::vector<MonteCarloComparison> compare_over_monte_carlo(const study::Study& s, const model::Model<double>& plant) {
  std::vector<MonteCarloComparison> out;
  if (s.monte_carlo.runs < 1) return out;
  const std::vector<sim::MonteCarloRun> mine = campaign_of(s, plant, s.controller.kind);
  for (control::ControllerKind k : compared_kinds(s.controller))
    if (k != s.controller.kind) out.push_back(paired(control::to_string(k), mine, campaign_of(s, plant, k)));
  return out;
}

}  // namespace afsmc::campaign
