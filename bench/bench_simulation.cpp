// Simulation throughput: simulated seconds per wall second of the constant scenario (Section 4, 5 s,
// 1 kHz sampled-data, default AFSMC on the lagrangian plant), and CVODE against fixed-step RK4 at equal
// accuracy. Each benchmark reports its accuracy as a counter: max over the 5001 samples of |Δq|, |Δq̇|
// against a converged reference of the same mode (RK4 at h = 2 µs; its own error is ~1e-11, the
// floor of max_err), plus the right-hand-side evaluations and steps of one run.
//   build-X/bin/bench_simulation --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "bench/straight_line_reference.hpp"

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

// ---------------------------------------------------------------------------------------------------------
// What the tool's structure costs: the default study's run (BM_DefaultStudyRk4/1) against a straight-line
// reference of the same arithmetic on plain doubles (bench/straight_line_reference.hpp). The reference must
// reproduce the tool's q, q̇ at every sample (kMatchTolerance), or every benchmark below fails and the binary
// exits 1. exp per sample: the tool 30 (the Gaussian memberships, 5 per input), the reference 30; the reduced
// reference, the memberships' common factor cancelled in eq. (4)'s weighted average, 6.

constexpr double kMatchTolerance = 1e-9;    // q, q̇ at every sample against the tool's run (trace_difference)
constexpr double kReducedTolerance = 1e-6;  // the reduced reference: the same λ up to rounding
bool straight_line_failed = false;

bench::StraightLineModel straight_line_model(const model::Parameters<double>& m) {
  bench::StraightLineModel r;
  r.m2 = m.m2, r.m3 = m.m3, r.g = m.g, r.Iz = m.Iz, r.c3 = m.c3, r.coulomb_smoothing = m.coulomb_smoothing;
  for (int i = 0; i < 3; ++i) r.viscous[i] = m.viscous[i], r.coulomb[i] = m.coulomb[i];
  return r;
}

// Empty when the study's first scenario is the loop the reference implements, else what is not.
std::string straight_line_unsupported(const study::Study& s) {
  const control::ControllerConfig& c = s.controller;
  const Scenario& sc = s.scenarios.front();
  const std::pair<bool, const char*> needs[] = {
      {s.plant.variant == model::Variant::Lagrangian, "plant variant lagrangian"},
      {c.nominal_variant == model::Variant::Lagrangian, "nominal variant lagrangian"},
      {c.kind == control::ControllerKind::Afsmc, "controller afsmc"},
      {c.law == control::Law::Derived, "law derived"},
      {c.switching.kind == control::Switching::Sat, "switching sat"},
      {c.fuzzy.membership == control::Membership::Gaussian, "gaussian memberships"},
      {sc.trajectory.kind == control::TrajectoryKind::Constant, "constant trajectory"},
      {sc.disturbance.kind == control::DisturbanceKind::None, "no disturbance"},
      {!std::isfinite(s.plant.torque_limit.maxCoeff()) && !std::isfinite(s.plant.torque_limit.minCoeff()),
       "no torque limit"},
      {s.integrator.method == Method::Rk4 && s.integrator.rk4_substeps == 1, "rk4 at one step per sample"},
      {s.integrator.mode == Mode::SampledData, "sampled-data"},
  };
  for (const auto& [ok, what] : needs)
    if (!ok) return std::string("the default study's first scenario is not the reference's loop: needs ") + what;
  return {};
}

bench::StraightLineParams straight_line_params(const study::Study& s) {
  const control::ControllerConfig& c = s.controller;
  const Scenario& sc = s.scenarios.front();
  bench::StraightLineParams p;
  p.plant = straight_line_model(s.plant.params);
  p.nominal = straight_line_model(c.nominal);
  p.sigma = c.fuzzy.gaussian_width;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) p.rule_output[a][b] = c.fuzzy.output[c.fuzzy.rules[a][b]];
  for (int i = 0; i < 3; ++i) {
    p.e_universe[i] = c.fuzzy.e_universe[i], p.ed_universe[i] = c.fuzzy.ed_universe[i];
    p.K[i] = c.switching.K[i], p.phi[i] = c.switching.phi[i];
    p.target[i] = sc.trajectory.target[i];
    p.q0[i] = sc.q0[i], p.qd0[i] = sc.qd0[i];
  }
  p.sample_time = s.integrator.sample_time;
  p.duration = sc.duration;
  return p;
}

// Largest |a − b| / max(|b|, 1) over q and q̇ at every sample (trace of run_straight_line against the tool's
// series): relative for q (≈ 0.01–3), absolute where |q̇| < 1 (it is ≈ 1e-10 at the end, converged). Every
// sample, not the final state alone: the loop converges to the target, which would hide a wrong step.
double trace_difference(const std::vector<double>& trace, const SimulationResult& b) {
  if (trace.size() != 6 * b.series.size()) return std::numeric_limits<double>::infinity();
  double d = 0.0;
  for (std::size_t k = 0; k < b.series.size(); ++k) {
    for (int i = 0; i < 3; ++i) {
      const double q = b.series[k].q[i], qd = b.series[k].qd[i];
      d = std::max(d, std::abs(trace[6 * k + i] - q) / std::max(std::abs(q), 1.0));
      d = std::max(d, std::abs(trace[6 * k + 3 + i] - qd) / std::max(std::abs(qd), 1.0));
    }
  }
  return d;
}

// The same for a run of the reference (cancel_common_factor as run_straight_line's).
double reference_difference(const bench::StraightLineParams& p, bool cancel_common_factor,
                            const SimulationResult& tool) {
  std::vector<double> trace(6 * static_cast<std::size_t>(bench::straight_line_intervals(p) + 1));
  const bench::StraightLineState end = bench::run_straight_line(p, cancel_common_factor, trace.data());
  for (int i = 0; i < 3; ++i)  // the returned state is the trace's last
    if (end.q[i] != trace[trace.size() - 6 + i] || end.qd[i] != trace[trace.size() - 3 + i])
      return std::numeric_limits<double>::infinity();
  return trace_difference(trace, tool);
}

struct StraightLineCheck {
  std::string failure;  // empty: both references reproduce the tool's run
  double reference_difference = -1.0, reduced_difference = -1.0;
};

const StraightLineCheck& straight_line_check() {
  static const StraightLineCheck check = [] {
    StraightLineCheck c;
    const study::Study s = study::default_study();
    c.failure = straight_line_unsupported(s);
    if (!c.failure.empty()) return c;
    const SimulationResult tool = simulate_closed_loop(default_loop());
    if (!tool.ok()) {
      c.failure = "the tool's run failed: " + tool.message;
      return c;
    }
    const bench::StraightLineParams p = straight_line_params(s);
    c.reference_difference = reference_difference(p, false, tool);
    c.reduced_difference = reference_difference(p, true, tool);
    char buf[200];
    if (!(c.reference_difference <= kMatchTolerance)) {
      std::snprintf(buf, sizeof buf, "straight-line reference differs from the tool's run: q, q̇ by up to %.3g",
                    c.reference_difference);
      c.failure = buf;
    } else if (!(c.reduced_difference <= kReducedTolerance)) {
      std::snprintf(buf, sizeof buf, "reduced reference differs from the tool's run: q, q̇ by up to %.3g",
                    c.reduced_difference);
      c.failure = buf;
    }
    if (!c.failure.empty()) std::fprintf(stderr, "bench_simulation: %s\n", c.failure.c_str());
    return c;
  }();
  return check;
}

// False (the benchmark skipped with the discrepancy, the binary's exit status 1) when the check failed.
bool straight_line_usable(benchmark::State& state) {
  const StraightLineCheck& c = straight_line_check();
  if (c.failure.empty()) return true;
  straight_line_failed = true;
  state.SkipWithError(c.failure.c_str());
  return false;
}

// One run of variant v: 0 the tool, 1 the straight-line reference, 2 it with the common factor cancelled.
void run_variant(int v, const ClosedLoopSystem& loop, const bench::StraightLineParams& p) {
  if (v == 0) {
    const SimulationResult r = simulate_closed_loop(loop);
    benchmark::DoNotOptimize(r.end_q.data());
  } else {
    bench::StraightLineState s = bench::run_straight_line(p, v == 2);
    benchmark::DoNotOptimize(s);
  }
}

void BM_StraightLine(benchmark::State& state) {
  if (!straight_line_usable(state)) return;
  const int v = static_cast<int>(state.range(0));
  const ClosedLoopSystem loop = default_loop();
  const bench::StraightLineParams p = straight_line_params(study::default_study());
  for (auto _ : state) run_variant(v, loop, p);
  state.counters["exp_per_sample"] = v == 0 ? 30 : bench::straight_line_exp_per_sample(v == 2);
}
BENCHMARK(BM_StraightLine)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The three in turn within each iteration, so that the host's drift falls on all of them alike; CPU ms per run
// and the ratios tool / reference, tool / reduced.
void BM_StraightLineRatio(benchmark::State& state) {
  if (!straight_line_usable(state)) return;
  const ClosedLoopSystem loop = default_loop();
  const bench::StraightLineParams p = straight_line_params(study::default_study());
  double spent[3] = {0.0, 0.0, 0.0};
  for (auto _ : state) {
    for (int v = 0; v < 3; ++v) {
      const double t0 = thread_cpu_seconds();
      run_variant(v, loop, p);
      spent[v] += thread_cpu_seconds() - t0;
    }
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["tool_ms"] = 1e3 * spent[0] / runs;
  state.counters["ref_ms"] = 1e3 * spent[1] / runs;
  state.counters["reduced_ms"] = 1e3 * spent[2] / runs;
  state.counters["tool_per_ref"] = spent[0] / spent[1];
  state.counters["tool_per_reduced"] = spent[0] / spent[2];
  state.counters["ref_diff"] = straight_line_check().reference_difference;
  state.counters["reduced_diff"] = straight_line_check().reduced_difference;
}
BENCHMARK(BM_StraightLineRatio)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return straight_line_failed ? 1 : 0;
}
