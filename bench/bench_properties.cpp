// Property suite throughput on the default study: requested cases per wall second (each property runs
// `cases` cases, the study's [properties] cases = 100 by default), for the whole suite and for the
// closed-loop properties (P.loop.*, P.numerics.*: every one of their cases simulates). Wall time, not CPU
// time: the suite runs its properties on several threads.
//   build/bin/bench_properties --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <vector>

#include "properties/properties.hpp"
#include "study/load.hpp"

using namespace afsmc;

namespace {

bool simulates(const std::string& id) { return id.rfind("P.loop.", 0) == 0 || id.rfind("P.numerics.", 0) == 0; }

std::vector<std::string> closed_loop_ids(const properties::SuiteConfig& c) {
  std::vector<std::string> ids;
  for (const auto& id : properties::property_ids(properties::make_suite(c)))
    if (simulates(id)) ids.push_back(id);
  return ids;
}

void run(benchmark::State& state, bool closed_loop_only) {
  const study::Study s = study::default_study();
  const properties::SuiteConfig c = properties::suite_config(s);
  const std::vector<std::string> only = closed_loop_only ? closed_loop_ids(c) : std::vector<std::string>{};
  const int cases = static_cast<int>(state.range(0));
  double requested = 0.0, seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const properties::SuiteRun r = properties::run_suite(c, cases, s.properties.seed, only);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    requested += static_cast<double>(r.runs.size()) * cases;
    benchmark::DoNotOptimize(r.evidence.data());
  }
  state.counters["cases_per_s"] = requested / seconds;
  state.counters["properties"] = requested / cases / static_cast<double>(state.iterations());
}

void BM_PropertySuite(benchmark::State& state) { run(state, false); }
void BM_PropertySuiteClosedLoop(benchmark::State& state) { run(state, true); }

// What a part of a property's cases (campaign/campaign.hpp: property:<id>#<k>) costs beyond its own
// evaluations: the speculating properties' whole runs (Arg: cases, one thread) against a part that presumes
// every call (CaseWindow beyond the last call: rapidcheck's generation and passes only). Counter
// part_overhead: that part's time over the whole run's.
void BM_PropertyPartOverhead(benchmark::State& state) {
  const study::Study s = study::default_study();
  const int cases = static_cast<int>(state.range(0));
  std::vector<properties::Property> speculating;
  for (auto& p : properties::make_suite(properties::suite_config(s)))
    if (p.speculate) speculating.push_back(p);
  double whole = 0.0, presumed = 0.0;
  for (auto _ : state) {
    for (const auto& p : speculating) {
      const auto t0 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(properties::run_property(p, cases, s.properties.seed));
      const auto t1 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(properties::evaluate_property_part(p, cases, s.properties.seed, {1u << 30, 1u << 30}));
      const auto t2 = std::chrono::steady_clock::now();
      whole += std::chrono::duration<double>(t1 - t0).count();
      presumed += std::chrono::duration<double>(t2 - t1).count();
    }
  }
  state.counters["whole_s"] = whole;
  state.counters["presumed_part_s"] = presumed;
  state.counters["part_overhead"] = presumed / whole;
}

}  // namespace

BENCHMARK(BM_PropertyPartOverhead)->Arg(100)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_PropertySuite)->Arg(100)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_PropertySuiteClosedLoop)->Arg(100)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK_MAIN();
