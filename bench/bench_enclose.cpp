// The validated enclosure of a scenario run (enclose/) against the simulation of the same run in the same
// process: counter ratio_to_simulation = enclosure time / RK4 simulation time (one step per sample, the
// study's default), and the largest state width at the run's end. One iteration each: a run is deterministic.
//   build/bin/bench_enclose --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <chrono>

#include "enclose/study_loop.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"

using namespace afsmc;

namespace {

double seconds_of(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void enclose_scenario(benchmark::State& state, const std::string& scenario, enclose::EnclosureOptions o) {
  const study::Study s = study::default_study();
  const enclose::LoopSpec loop = enclose::loop_spec(s, study::find_scenario(s, scenario));
  const double simulation = seconds_of([&] {
    benchmark::DoNotOptimize(
        sim::run_scenario(loop.plant, loop.controller, loop.scenario, s.integrator, loop.torque_limit));
  });
  enclose::EnclosureResult r;
  double enclosure = 0.0;
  for (auto _ : state) enclosure = seconds_of([&] { r = enclose::enclose_run(loop, o); });
  double width = 0.0;
  for (int i = 0; i < 6; ++i) width = std::max(width, boost::numeric::width(r.samples.back().x[i]));
  state.counters["complete"] = r.complete ? 1 : 0;
  state.counters["end_time"] = r.samples.back().t;
  state.counters["end_width"] = width;
  state.counters["ratio_to_simulation"] = enclosure / simulation;
}

void BM_constant_point(benchmark::State& state) { enclose_scenario(state, "constant", {}); }
void BM_uncertain_signal(benchmark::State& state) {
  enclose::EnclosureOptions o;
  o.force = enclose::EnclosureOptions::Force::Signal;
  enclose_scenario(state, "uncertain", o);
}
void BM_constant_box_1e5(benchmark::State& state) {
  enclose::EnclosureOptions o;
  o.x0_radius = 1e-5;
  enclose_scenario(state, "constant", o);
}

}  // namespace

BENCHMARK(BM_constant_point)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_uncertain_signal)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_constant_box_1e5)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_MAIN();
