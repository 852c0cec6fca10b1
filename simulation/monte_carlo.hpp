#pragma once
// Monte Carlo over seeded random initial states, plant parameter deviations and noise disturbances.
// Run i draws everything from Rng(derive_seed(seed, i)), runs are independent and stored by index, and
// the statistics are accumulated in index order afterwards: the results are bitwise identical for any
// thread count.
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "common/progress.hpp"
#include "control/controller_config.hpp"
#include "control/signal_config.hpp"
#include "model/model.hpp"
#include "simulation/metrics.hpp"
#include "simulation/run_scenario.hpp"
#include "simulation/simulation_config.hpp"

namespace afsmc::sim {

// What run `index` perturbs. Draw order (fixed, part of the format): q0 offsets (joints 1..3), then the
// factors of m1, m2, m3, Iz, then the noise seed.
struct MonteCarloDraw {
  std::uint64_t seed = 0;  // derive_seed(config.seed, index)
  Vec3<double> q0;
  model::Parameters<double> plant;
  control::DisturbanceConfig disturbance;  // the scenario's, or seeded noise of its amplitude
};
MonteCarloDraw draw_run(const model::Parameters<double>& plant, const Scenario& scenario,
                        const MonteCarloConfig& config, int index);

struct MonteCarloRun {
  int index = 0;
  MonteCarloDraw draw;
  RunStatus status = RunStatus::Ok;
  std::string message;
  Metrics metrics;
};

// Statistics of one per-joint metric over the runs that ended ok (a failed run's numbers are partial).
struct MetricStatistics {
  std::string name;
  std::array<double, 3> mean{}, min{}, max{};  // NaN when no complete run defines the metric
  std::array<int, 3> undefined{};              // complete runs where it is NaN (never settled, never reached)
};

struct MonteCarloSummary {
  int runs = 0;
  int complete = 0;  // runs that ended ok
  int failures = 0;  // runs that did not: their metrics are excluded from the statistics
  std::map<std::string, int> by_status;
  int lyapunov_monotone = 0;              // complete runs whose V never increased outside the boundary layer
  std::vector<MetricStatistics> metrics;  // in joint_metric_fields() order
};

struct MonteCarloResult {
  std::vector<MonteCarloRun> runs;  // by index
  MonteCarloSummary summary;
};

// One run of the campaign; run_scenario() unless a test substitutes another (fault injection).
using ScenarioRunner =
    std::function<SimulationResult(const model::Model<double>& plant, const control::ControllerConfig& controller,
                                   const Scenario& scenario, const IntegratorConfig& integrator)>;

// Throws InputError naming the field ("monte_carlo.runs", ...) for a bad configuration; `progress` (may be
// empty; called from the worker threads) hears of every finished run. A run that throws (in whichever thread) is
// recorded as RunStatus::Exception with the exception's message; the other runs complete.
MonteCarloResult run_monte_carlo(const model::Model<double>& plant, const control::ControllerConfig& controller,
                                 const Scenario& scenario, const IntegratorConfig& integrator,
                                 const MonteCarloConfig& config, const Vec3<double>& torque_limit = no_torque_limit(),
                                 const ScenarioRunner& runner = {}, const ProgressFn& progress = {});

// The runs of the given indices only (each in [0, config.runs)), in the order given: what one shard of a
// campaign does (common/shard.hpp). run_monte_carlo is this over every index, then summarise().
std::vector<MonteCarloRun> run_monte_carlo_indices(const model::Model<double>& plant,
                                                   const control::ControllerConfig& controller,
                                                   const Scenario& scenario, const IntegratorConfig& integrator,
                                                   const MonteCarloConfig& config, const std::vector<int>& indices,
                                                   const Vec3<double>& torque_limit = no_torque_limit(),
                                                   const ScenarioRunner& runner = {}, const ProgressFn& progress = {});

// Over the runs of the whole campaign in index order (the same sums for any thread or shard count).
MonteCarloSummary summarise(const std::vector<MonteCarloRun>& runs);

}  // namespace afsmc::sim
