// Simulation throughput: simulated seconds per wall second of the constant scenario (Section 4, 5 s,
// 1 kHz sampled-data, default AFSMC on the lagrangian plant), and CVODE against fixed-step RK4 at equal
// accuracy. Each benchmark reports its accuracy as a counter: max over the 5001 samples of |Δq|, |Δq̇|
// against a converged reference of the same mode (RK4 at h = 2 µs; its own error is ~1e-11, the
// floor of max_err), plus the right-hand-side evaluations and steps of one run.
//   build-X/bin/bench_simulation --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "control/controller_config.hpp"
#include "control/disturbance.hpp"
#include "control/sum_of_sines.hpp"
#include "simulation/cvode_options.hpp"
#include "simulation/monte_carlo.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::sim;

namespace {

const model::Model<double> kPlant(model::Variant::Lagrangian, model::Parameters<double>{});

ClosedLoopSystem constant_loop(double rtol, double atol, Mode mode = Mode::SampledData) {
  IntegratorConfig ic;  // defaults: sampled-data, Ts = 1 ms, rtol 1e-8, atol 1e-10
  ic.rtol = rtol;
  ic.atol = atol;
  ic.mode = mode;
  return make_closed_loop(kPlant, control::ControllerConfig{}, Scenario{}, ic);
}

// The loop on fixed-step RK4 with `substeps` steps per sample (h = Ts / substeps).
ClosedLoopSystem on_rk4(ClosedLoopSystem loop, int substeps) {
  loop.integrator.method = Method::Rk4;
  loop.integrator.rk4_substeps = substeps;
  return loop;
}

// Converged references, one per mode (they are different closed loops: held vs continuous torque).
const SimulationResult& reference(Mode mode) {
  static const auto make = [](Mode m) {
    return simulate_closed_loop(on_rk4(constant_loop(1e-8, 1e-10, m), 500));  // h = 2 µs
  };
  static const SimulationResult sampled = make(Mode::SampledData);
  static const SimulationResult continuous = make(Mode::Continuous);
  return mode == Mode::SampledData ? sampled : continuous;
}

// Runs `loop` once per iteration (on CVODE with `cvode` when given); the last run.
SimulationResult time_runs(benchmark::State& state, const ClosedLoopSystem& loop, const CvodeOptions* cvode = nullptr) {
  SimulationResult last;
  for (auto _ : state) {
    last = cvode ? simulate_closed_loop(loop, *cvode) : simulate_closed_loop(loop);
    benchmark::DoNotOptimize(last.series.data());
  }
  if (!last.ok()) state.SkipWithError(last.message.c_str());
  return last;
}

// max over the samples of |Δq| and of |Δq̇| against `ref`; -1 when the run failed or its samples differ.
std::pair<double, double> errors(const SimulationResult& r, const SimulationResult& ref) {
  if (!r.ok() || r.series.size() != ref.series.size()) return {-1.0, -1.0};
  double eq = 0.0, eqd = 0.0;
  for (std::size_t k = 0; k < r.series.size(); ++k) {
    eq = std::max(eq, (r.series[k].q - ref.series[k].q).cwiseAbs().maxCoeff());
    eqd = std::max(eqd, (r.series[k].qd - ref.series[k].qd).cwiseAbs().maxCoeff());
  }
  return {eq, eqd};
}

void report_cost(benchmark::State& state, const ClosedLoopSystem& loop, const SimulationResult& last) {
  // A rate counter divides by the CPU time: simulated seconds per second of one core.
  state.counters["sim_s_per_cpu_s"] =
      benchmark::Counter(loop.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rhs_evals"] = static_cast<double>(last.stats.rhs_evals);
  state.counters["steps"] = static_cast<double>(last.stats.steps);
}

void report(benchmark::State& state, const ClosedLoopSystem& loop, const SimulationResult& last) {
  const auto [eq, eqd] = errors(last, reference(last.torque_held ? Mode::SampledData : Mode::Continuous));
  report_cost(state, loop, last);
  state.counters["max_err"] = std::max(eq, eqd);
}

// CVODE at rtol = 10^-arg (atol = rtol/100); arg 8 is the default configuration.
void BM_ConstantScenarioCvode(benchmark::State& state) {
  const double rtol = std::pow(10.0, -static_cast<double>(state.range(0)));
  const ClosedLoopSystem loop = constant_loop(rtol, rtol * 1e-2);
  report(state, loop, time_runs(state, loop));
}
BENCHMARK(BM_ConstantScenarioCvode)->Arg(6)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond);

// Fixed-step RK4 with `arg` steps per 1 ms sample (h = Ts / arg); the same sampled-data loop.
void BM_ConstantScenarioRk4(benchmark::State& state) {
  const ClosedLoopSystem loop = on_rk4(constant_loop(1e-8, 1e-10), static_cast<int>(state.range(0)));
  report(state, loop, time_runs(state, loop));
}
BENCHMARK(BM_ConstantScenarioRk4)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);

// Continuous mode (controller inside the right-hand side): CVODE integrates 5 s without restarts.
void BM_ConstantScenarioCvodeContinuous(benchmark::State& state) {
  const double rtol = std::pow(10.0, -static_cast<double>(state.range(0)));
  const ClosedLoopSystem loop = constant_loop(rtol, rtol * 1e-2, Mode::Continuous);
  report(state, loop, time_runs(state, loop));
}
BENCHMARK(BM_ConstantScenarioCvodeContinuous)->Arg(6)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond);

void BM_ConstantScenarioRk4Continuous(benchmark::State& state) {
  const ClosedLoopSystem loop = on_rk4(constant_loop(1e-8, 1e-10, Mode::Continuous), static_cast<int>(state.range(0)));
  report(state, loop, time_runs(state, loop));
}
BENCHMARK(BM_ConstantScenarioRk4Continuous)->Arg(1)->Arg(4)->Arg(16)->Unit(benchmark::kMillisecond);

// ---------------------------------------------------------------------------------------------------------
// The default study as `afsmc simulate --scenario constant` runs it (K = [30, 300, 200], not the gentler K
// of the rows above): which integrator should be its default? Errors against RK4 at h = Ts/1000 = 1 µs
// (which agrees with h = Ts/200 to ~1e-10), max over the 5001 samples, q and q̇ apart.

ClosedLoopSystem default_loop() {
  const study::Study s = study::default_study();
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  return make_closed_loop(plant, s.controller, s.scenarios.front(), s.integrator, s.plant.torque_limit);
}

const SimulationResult& default_reference() {
  static const SimulationResult ref = [] { return simulate_closed_loop(on_rk4(default_loop(), 1000)); }();
  return ref;
}

void report_default(benchmark::State& state, const ClosedLoopSystem& loop, const SimulationResult& last) {
  const auto [eq, eqd] = errors(last, default_reference());
  report_cost(state, loop, last);
  state.counters["err_q"] = eq;
  state.counters["err_qd"] = eqd;
}

// The CVODE variants tried for the sampled-data mode (rtol 1e-8, atol 1e-10 of the study).
CvodeOptions cvode_variant(int v) {
  CvodeOptions o;
  switch (v) {
    case 0: break;  // the study's: BDF, Newton on the AutoDiff Jacobian, restart at every sample
    case 1: o.adams = true; break;
    case 2: o.adams = o.fixed_point = true; break;
    case 3: o.max_order = 2; break;
    case 4: o.restart_each_sample = false; break;  // BDF history kept across the torque jumps
    case 5: o.adams = o.fixed_point = true, o.restart_each_sample = false; break;
    default: break;
  }
  return o;
}

// arg: 0 BDF (study default), 1 Adams + Newton, 2 Adams + fixed point, 3 BDF max order 2, 4 BDF without
// restarts, 5 Adams + fixed point without restarts.
void BM_DefaultStudyCvode(benchmark::State& state) {
  const ClosedLoopSystem loop = default_loop();
  const CvodeOptions options = cvode_variant(static_cast<int>(state.range(0)));
  report_default(state, loop, time_runs(state, loop, &options));
}
BENCHMARK(BM_DefaultStudyCvode)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

// RK4 at `arg` steps per sample on the default study.
void BM_DefaultStudyRk4(benchmark::State& state) {
  const ClosedLoopSystem loop = on_rk4(default_loop(), static_cast<int>(state.range(0)));
  report_default(state, loop, time_runs(state, loop));
}
BENCHMARK(BM_DefaultStudyRk4)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);

// ---------------------------------------------------------------------------------------------------------
// The band-limited noise disturbance of the default study's `uncertain` scenario and of its Monte Carlo
// campaign (16 sines per joint): arg 0 the plain libm loop that control::Disturbance ran before, arg 1
// control::SumOfSines (SLEEF's SSE2 sine, two per call). Rate: evaluations of all three joints.
void BM_NoiseDisturbance(benchmark::State& state) {
  control::DisturbanceConfig c;
  c.kind = control::DisturbanceKind::Noise;
  const control::Disturbance d(c);
  const bool sleef = state.range(0) == 1;
  const control::SumOfSines sums[3] = {control::SumOfSines(d.components(0)), control::SumOfSines(d.components(1)),
                                       control::SumOfSines(d.components(2))};
  double t = 0.0, sink = 0.0;
  for (auto _ : state) {
    for (int i = 0; i < 3; ++i) {
      if (sleef) {
        sink += sums[i].at(t);
      } else {
        double f = 0.0;
        for (const control::Sinusoid& s : d.components(i)) f += s.amplitude * std::sin(s.omega * t + s.phase);
        sink += f;
      }
    }
    t += 5e-4;
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_NoiseDisturbance)->Arg(0)->Arg(1);

// The campaign `afsmc simulate --scenario constant --monte-carlo 64` runs (the default study's draws,
// noise disturbance included), on every core; process CPU time, so the time per run is CPU / 64.
void BM_MonteCarloCampaign(benchmark::State& state) {
  const study::Study s = study::default_study();
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  MonteCarloConfig mc = s.monte_carlo;
  mc.runs = 64;
  mc.scenario = s.scenarios.front().name;
  for (auto _ : state) {
    const MonteCarloResult r =
        run_monte_carlo(plant, s.controller, s.scenarios.front(), s.integrator, mc, s.plant.torque_limit);
    benchmark::DoNotOptimize(r.runs.data());
  }
  state.counters["runs"] = 64;
}
BENCHMARK(BM_MonteCarloCampaign)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
