#include "simulation/monte_carlo.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "common/errors.hpp"
#include "common/limits.hpp"
#include "common/rng.hpp"
#include "common/text.hpp"
#include "simulation/run_scenario.hpp"

namespace afsmc::sim {

namespace {

void validate(const MonteCarloConfig& c) {
  if (c.runs < 1) throw InputError("monte_carlo.runs", "must be at least 1");
  if (c.runs > limits::kMaxMonteCarloRuns)
    throw InputError("monte_carlo.runs", "must be <= " + std::to_string(limits::kMaxMonteCarloRuns) + " (got " +
                                             std::to_string(c.runs) + ")");
  if (c.threads < 0) throw InputError("monte_carlo.threads", "must be ≥ 0 (0 = hardware concurrency)");
  if (!(c.parameter_deviation >= 0.0 && c.parameter_deviation < 1.0)) {
    throw InputError("monte_carlo.parameter_deviation", "must be in [0, 1) so that every parameter stays positive");
  }
  for (int i = 0; i < 3; ++i) {
    if (!(c.q0_spread[i] >= 0.0) || !std::isfinite(c.q0_spread[i])) {
      throw InputError("monte_carlo.q0_spread", "must be finite and ≥ 0");
    }
  }
}

int thread_count(const MonteCarloConfig& c) {
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::min(c.threads > 0 ? c.threads : hw, c.runs);
}

void record_exception(MonteCarloRun& run, const std::string& what) {
  run.status = RunStatus::Exception;
  run.message = std::string("exception: ") + what;
  run.metrics = Metrics{};
  run.metrics.status = to_string(run.status);
}

}  // namespace

MonteCarloDraw draw_run(const model::Parameters<double>& plant, const Scenario& scenario,
                        const MonteCarloConfig& config, int index) {
  MonteCarloDraw d;
  d.seed = derive_seed(config.seed, static_cast<std::uint64_t>(index));
  Rng rng(d.seed);
  for (int i = 0; i < 3; ++i) d.q0[i] = scenario.q0[i] + rng.uniform(-config.q0_spread[i], config.q0_spread[i]);
  const double dev = config.parameter_deviation;
  std::array<double, model::kDeviatedParameters> factor;  // 1 + δ_k, δ_k uniform in [-dev, dev]
  for (double& f : factor) f = rng.uniform(1.0 - dev, 1.0 + dev);
  d.plant = model::scale_deviated(plant, factor);
  d.disturbance = scenario.disturbance;
  const std::uint64_t noise_seed = rng.next();  // drawn even when unused: the order above stays fixed
  if (config.random_disturbance) {
    d.disturbance.kind = control::DisturbanceKind::Noise;
    d.disturbance.seed = noise_seed;
  }
  return d;
}

std::vector<MonteCarloRun> run_monte_carlo_indices(const model::Model<double>& plant,
                                                   const control::ControllerConfig& controller,
                                                   const Scenario& scenario, const IntegratorConfig& integrator,
                                                   const MonteCarloConfig& config, const std::vector<int>& indices,
                                                   const Vec3<double>& torque_limit, const ScenarioRunner& runner,
                                                   const ProgressFn& progress) {
  validate(config);
  make_closed_loop(plant, controller, scenario, integrator, torque_limit);  // bad input fails here, before any thread
  const Vec3<double> phi = boundary_layer(controller);

  const ScenarioRunner run_one =
      runner ? runner
             : ScenarioRunner([&torque_limit](const model::Model<double>& p, const control::ControllerConfig& c,
                                              const Scenario& sc, const IntegratorConfig& in) {
                 return run_scenario(p, c, sc, in, torque_limit);
               });

  for (const int i : indices)
    if (i < 0 || i >= config.runs)
      throw std::invalid_argument("run_monte_carlo_indices: index " + std::to_string(i) + " outside the campaign");
  const int count = static_cast<int>(indices.size());
  std::vector<MonteCarloRun> runs(indices.size());
  std::atomic<int> next{0}, done{0};

  auto worker = [&]() {
    for (int k = next++; k < count; k = next++) {
      const int i = indices[static_cast<std::size_t>(k)];
      MonteCarloRun& run = runs[static_cast<std::size_t>(k)];
      try {
        run.index = i;
        run.draw = draw_run(plant.parameters(), scenario, config, i);
        Scenario s = scenario;
        s.q0 = run.draw.q0;
        s.disturbance = run.draw.disturbance;
        SimulationResult sim =
            run_one(model::Model<double>(plant.variant(), run.draw.plant), controller, s, integrator);
        run.metrics = compute_metrics_or_fail(sim, phi);
        run.status = sim.status;
        run.message = sim.message;
      } catch (const std::exception& e) {
        // Escaping the thread would end the process; the run is reported as unknown instead.
        record_exception(run, e.what());
      } catch (...) {
        record_exception(run, "an exception that is not a std::exception");
      }
      const int finished = ++done;
      if (progress) progress("monte carlo", "runs", static_cast<std::size_t>(finished), indices.size());
    }
  };
  const int n_threads = thread_count(config);
  std::vector<std::thread> pool;
  for (int k = 1; k < n_threads; ++k) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // fewer threads than asked: the same results, later (runs are stored by index)
    }
  }
  worker();
  for (std::thread& t : pool) t.join();
  return runs;
}

MonteCarloResult run_monte_carlo(const model::Model<double>& plant, const control::ControllerConfig& controller,
                                 const Scenario& scenario, const IntegratorConfig& integrator,
                                 const MonteCarloConfig& config, const Vec3<double>& torque_limit,
                                 const ScenarioRunner& runner, const ProgressFn& progress) {
  validate(config);
  std::vector<int> all(static_cast<std::size_t>(std::max(0, config.runs)));
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  MonteCarloResult result;
  result.runs =
      run_monte_carlo_indices(plant, controller, scenario, integrator, config, all, torque_limit, runner, progress);
  result.summary = summarise(result.runs);
  return result;
}

MonteCarloSummary summarise(const std::vector<MonteCarloRun>& runs) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  MonteCarloSummary s;
  s.runs = static_cast<int>(runs.size());
  for (const MonteCarloRun& r : runs) {
    ++s.by_status[to_string(r.status)];
    if (r.metrics.complete) {
      ++s.complete;
      if (r.metrics.lyapunov_monotone()) ++s.lyapunov_monotone;
    } else {
      ++s.failures;
    }
  }
  for (const JointMetricField& f : joint_metric_fields()) {
    MetricStatistics st;
    st.name = f.name;
    for (std::size_t j = 0; j < 3; ++j) {
      double sum = 0.0, lo = kNaN, hi = kNaN;
      int n = 0;
      for (const MonteCarloRun& r : runs) {  // index order: the same sums for any thread count
        if (!r.metrics.complete) continue;
        const double v = r.metrics.joint[j].*f.value;
        if (std::isnan(v)) {
          ++st.undefined[j];
          continue;
        }
        sum += v;
        lo = n == 0 ? v : std::min(lo, v);
        hi = n == 0 ? v : std::max(hi, v);
        ++n;
      }
      st.mean[j] = n > 0 ? sum / n : kNaN;
      st.min[j] = lo;
      st.max[j] = hi;
    }
    s.metrics.push_back(st);
  }
  return s;
}

}  // namespace afsmc::sim
