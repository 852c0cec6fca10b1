// The certificates on the default study (configs/default.toml): wall time, boxes and the figure each reaches
// (relative bracket width for a constant, proven volume fraction for a condition), against the searched
// `afsmc prove` (proofs::prove_all, Ipopt + sampling) timed once in the same run: counter
// ratio_to_searched = certificate time / searched time. One iteration each: a run is deterministic.
//   build/bin/bench_certify --benchmark_counters_tabular=true [--benchmark_filter=beta2]
// Budget: [certify] of the default study unless AFSMC_CERTIFY_BOXES is set (AFSMC_CERTIFY_SLACK: the
// constant_slack); threads: all cores. BM_conditions: the three conditions in one certify_obligations call
// (the constants once), as the composition needs them.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <random>
#include <string>
#include <utility>

#include "campaign/study_systems.hpp"
#include "certify/certify.hpp"
#include "certify/problems.hpp"
#include "certify/reaching.hpp"
#include "proofs/prove.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::certify;

namespace {

const study::Study& study_of() {
  static const study::Study s = study::default_study();
  return s;
}
proofs::ProofSystem system_of() {
  const study::Study& s = study_of();
  return proofs::ProofSystem{model::Model<double>(s.plant.variant, s.plant.params), s.controller, s.region, s.proof};
}
CertifyConfig config_of() {
  CertifyConfig c = study_of().certify;
  if (const char* b = std::getenv("AFSMC_CERTIFY_BOXES")) c.max_boxes = std::atol(b);
  if (const char* k = std::getenv("AFSMC_CERTIFY_SLACK")) c.constant_slack = std::atof(k);
  return c;
}

struct Searched {
  std::vector<Evidence> evidence;
  double seconds = 0.0;
};
const Searched& searched() {
  static const Searched s = [] {
    const study::Study& st = study_of();
    const auto t0 = std::chrono::steady_clock::now();
    Searched r;
    r.evidence =
        proofs::prove_all(model::Model<double>(st.plant.variant, st.plant.params), st.controller, st.region, st.proof);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }();
  return s;
}

double figure(const Evidence& e, const std::string& name) {
  const auto it = e.figures.find(name);
  return it == e.figures.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

void report(benchmark::State& state, const Evidence& e, double seconds) {
  state.counters["seconds"] = seconds;
  state.counters["boxes"] = static_cast<double>(e.samples);
  state.counters["pass"] = e.verdict == Verdict::Pass ? 1 : 0;
  state.counters["certified"] = e.strength == Strength::Certified ? 1 : 0;
  state.counters["ratio_to_searched"] = seconds / searched().seconds;
  for (const char* f : {"relative_width", "proven_upper", "proven_lower", "attained", "searched", "proven_fraction"})
    if (e.figures.count(f)) state.counters[f] = figure(e, f);
  state.SetLabel(e.id + " " + to_string(e.verdict) + " (" + to_string(e.strength) + ")");
}

double run_seconds(const std::vector<std::string>& ids, std::vector<Evidence>* out = nullptr) {
  const SearchedConstants k = searched_constants(searched().evidence);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Evidence> ev = certify_obligations(system_of(), config_of(), k, {}, ids);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (out) *out = std::move(ev);
  return seconds;
}
// The three constants together: what C.O9.bound and C.O10.adequacy rest on and compute first.
double constants_seconds() {
  static const double s = run_seconds({"C.O5.mu", "C.O9.beta1", "C.O9.beta2"});
  return s;
}

// One certificate of certify_obligations. For the conditions the time includes their constants (and, for
// C.O10.decrease, C.O9.bound and C.O10.adequacy, which it is composed from); condition_seconds is without
// the constants.
void BM_certificate(benchmark::State& state, const std::string& id) {
  const bool needs_constants = id == "C.O9.bound" || id == "C.O10.adequacy" || id == "C.O10.decrease";
  for (auto _ : state) {
    std::vector<Evidence> ev;
    const double seconds = run_seconds({id}, &ev);
    state.SetIterationTime(seconds);
    report(state, ev.back(), seconds);
    if (needs_constants) state.counters["condition_seconds"] = seconds - constants_seconds();
  }
}

void BM_conditions(benchmark::State& state) {
  for (auto _ : state) {
    std::vector<Evidence> ev;
    const double seconds = run_seconds({"C.O9.bound", "C.O10.adequacy", "C.O10.decrease"}, &ev);
    state.SetIterationTime(seconds);
    state.counters["seconds"] = seconds;
    state.counters["ratio_to_searched"] = seconds / searched().seconds;
    double certified = 0, boxes = 0;
    std::string label;
    for (const Evidence& e : ev) {
      certified += e.strength == Strength::Certified && e.verdict == Verdict::Pass ? 1 : 0;
      boxes += static_cast<double>(e.samples);
      label += e.id + " " + to_string(e.verdict) + " (" + to_string(e.strength) + ") ";
    }
    state.counters["certified"] = certified;
    state.counters["boxes"] = boxes;
    state.SetLabel(label);
  }
}

void BM_searched_prove(benchmark::State& state) {
  for (auto _ : state) {
    state.SetIterationTime(searched().seconds);
    state.counters["seconds"] = searched().seconds;
    state.counters["obligations"] = static_cast<double>(searched().evidence.size());
  }
}

// The interval product the enclosures spend a third of their time in: Boost's operator* (Arg 0, the
// baseline) against the branch-free one of common/scalar.hpp (Arg 1, the same bounds bit for bit), on 4096
// random intervals of [-2, 2] (every sign case), 4096 x 256 products per iteration.
void BM_interval_product(benchmark::State& state) {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::vector<Interval> xs;
  for (int i = 0; i < 4096; ++i) {
    double a = u(rng), b = u(rng);
    if (a > b) std::swap(a, b);
    xs.emplace_back(a, b);
  }
  const bool ours = state.range(0) != 0;
  for (auto _ : state) {
    double sink = 0.0;
    for (std::size_t i = 0; i < xs.size(); ++i)
      for (std::size_t j = 0; j < 256; ++j) {
        const Interval& y = xs[(i * 7 + j) % xs.size()];
        sink += (ours ? xs[i] * y : boost::numeric::operator*(xs[i], y)).upper();
      }
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(xs.size()) * 256);
  state.SetLabel(ours ? "branch-free (common/scalar.hpp)" : "Boost's operator*");
}

// The trajectory sets R.* (certify/reaching.hpp) on the default study: the longest unit of the full gate,
// all in GradInterval<22> arithmetic (the sparse derivatives of certify/grad_interval.hpp).
void BM_trajectory_sets(benchmark::State& state) {
  const study::Study& st = study_of();
  const TrajectoryOptions options = campaign::trajectory_options(st);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const TrajectorySets sets = certify_trajectory_sets(system_of(), config_of(), {}, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(seconds);
    state.counters["seconds"] = seconds;
    double boxes = 0, certified = 0;
    for (const Evidence& e : sets.evidence) {
      boxes += static_cast<double>(e.samples);
      certified += e.strength == Strength::Certified && e.verdict == Verdict::Pass ? 1 : 0;
    }
    state.counters["boxes"] = boxes;
    state.counters["certified"] = certified;
  }
}

}  // namespace

BENCHMARK(BM_interval_product)->Arg(0)->Arg(1);
BENCHMARK(BM_searched_prove)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

// One row per certificate, named as BENCHMARK_CAPTURE(BM_certificate, <name>, <id>) would name it.
[[maybe_unused]] const bool kCertificateRows = [] {
  const std::pair<const char*, const char*> rows[] = {
      {"lambda_min", "C.O5.lambda_min"}, {"mu", "C.O5.mu"},          {"beta1", "C.O9.beta1"},
      {"beta2", "C.O9.beta2"},           {"o9_bound", "C.O9.bound"}, {"o10_adequacy", "C.O10.adequacy"},
      {"o10_decrease", "C.O10.decrease"}};
  for (const auto& [name, id] : rows)
    benchmark::RegisterBenchmark((std::string("BM_certificate/") + name).c_str(), BM_certificate, std::string(id))
        ->UseManualTime()
        ->Iterations(1)
        ->Unit(benchmark::kSecond);
  return true;
}();

BENCHMARK(BM_conditions)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_trajectory_sets)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
