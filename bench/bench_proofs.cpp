// The searched proof obligations (proofs::prove_all, Ipopt + sampling) on the default study under two
// search settings: Ipopt's quasi-Newton KKT system (Sherman-Morrison, Ipopt's default, vs
// extended) and the worker processes for the cells (1 vs one per core). Counters: wall seconds, Ipopt
// evaluations summed over every search, solver runs, obligations that PASS, and ratio_to_baseline =
// seconds / seconds of the first row (Sherman-Morrison, 1 worker) in the same run. One iteration each: a
// run is deterministic (the evaluations are the reproducible figure; the seconds depend on the load).
// BM_search_clock: one search (max dV/dt over the default region's 56 cells, one start each, one process)
// with Ipopt's getrusage calls answered by the system call (baseline row) or by the monotonic clock
// (proofs/ipopt_clock.hpp); counters: seconds, getrusage calls answered by the clock, ratio_to_baseline.
// BM_search_linear_solver: the same search with Ipopt's KKT systems solved by MUMPS (baseline row) or by the
// dense Bunch–Kaufman factorisation (proofs/dense_ldlt.hpp); counters as above, with the worst value found.
//   build/bin/bench_proofs --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <chrono>

#include "proofs/ipopt_clock.hpp"
#include "proofs/objectives.hpp"
#include "proofs/prove.hpp"
#include "study/load.hpp"

using namespace afsmc;

namespace {

double baseline_seconds = 0.0;

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

void BM_prove(benchmark::State& state) {
  study::Study s = study::default_study();
  s.proof.extended_quasi_newton_system = state.range(0) != 0;
  const int workers = static_cast<int>(state.range(1));
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<Evidence> ev = proofs::prove_all(plant, s.controller, s.region, s.proof, {}, {}, workers);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(seconds);
    if (baseline_seconds == 0.0) baseline_seconds = seconds;
    double evaluations = 0, runs = 0, pass = 0;
    for (const Evidence& e : ev) {
      for (const auto& [name, value] : e.figures)
        if (ends_with(name, "ipopt_evaluations")) evaluations += value;
      runs += static_cast<double>(e.solver_runs);
      pass += e.verdict == Verdict::Pass ? 1 : 0;
    }
    state.counters["seconds"] = seconds;
    state.counters["ipopt_evaluations"] = evaluations;
    state.counters["solver_runs"] = runs;
    state.counters["pass"] = pass;
    state.counters["ratio_to_baseline"] = seconds / baseline_seconds;
  }
  state.SetLabel(std::string(state.range(0) ? "extended" : "sherman-morrison") + ", workers " +
                 (workers == 0 ? std::string("per core") : std::to_string(workers)));
}

// One search, max dV/dt over the default region's 56 cells with one start each in one process, timed under
// `solver` and recorded with its evaluations, worst value and ratio to the first row of its benchmark.
void time_one_search(benchmark::State& state, const proofs::SolverOptions& solver, double& baseline_seconds) {
  const study::Study s = study::default_study();
  const proofs::ProofSystem sys{model::Model<double>(s.plant.variant, s.plant.params), s.controller, s.region, s.proof};
  proofs::SearchSettings settings = proofs::search_settings(s.proof);
  settings.starts = 1;
  settings.workers = 1;
  settings.solver = solver;
  const proofs::Objective objective = proofs::vdot_objective(sys);
  for (auto _ : state) {
    const unsigned long long answers = proofs::ipopt_clock_answers();
    const auto t0 = std::chrono::steady_clock::now();
    const proofs::SearchOutcome out = proofs::worst_case_search(sys, objective, settings);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(seconds);
    if (baseline_seconds == 0.0) baseline_seconds = seconds;
    state.counters["seconds"] = seconds;
    state.counters["clock_answers"] = static_cast<double>(proofs::ipopt_clock_answers() - answers);
    state.counters["ipopt_evaluations"] = static_cast<double>(out.ipopt_evaluations);
    state.counters["worst"] = out.best();
    state.counters["ratio_to_baseline"] = seconds / baseline_seconds;
  }
}

double clock_baseline_seconds = 0.0;

void BM_search_clock(benchmark::State& state) {
  proofs::SolverOptions solver = proofs::search_settings(study::default_study().proof).solver;
  solver.substitute_clock = state.range(0) != 0;
  time_one_search(state, solver, clock_baseline_seconds);
  state.SetLabel(state.range(0) ? "getrusage from the clock" : "getrusage system call");
}

double solver_baseline_seconds = 0.0;

// The same search with Ipopt's KKT systems solved by MUMPS (the baseline row) or by the dense factorisation.
void BM_search_linear_solver(benchmark::State& state) {
  proofs::SolverOptions solver = proofs::search_settings(study::default_study().proof).solver;
  solver.linear_solver = state.range(0) ? proofs::LinearSolver::Dense : proofs::LinearSolver::Mumps;
  time_one_search(state, solver, solver_baseline_seconds);
  state.SetLabel(state.range(0) ? "dense LDLt" : "MUMPS");
}

}  // namespace

BENCHMARK(BM_search_linear_solver)->Arg(0)->Arg(1)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_search_clock)->Arg(0)->Arg(1)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

// The baseline row first: {extended?, workers (0 = one per core)}.
BENCHMARK(BM_prove)->Args({0, 1})->Args({1, 1})->Args({0, 0})->Args({1, 0})->UseManualTime()->Iterations(1)->Unit(
    benchmark::kSecond);

BENCHMARK_MAIN();
