#include "properties/property.hpp"

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "common/rng.hpp"

namespace afsmc::properties {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::Holds: return "holds";
    case Outcome::Violated: return "violated";
    case Outcome::NotApplicable: return "not applicable";
    case Outcome::NotEvaluable: return "not evaluable";
  }
  return "?";
}

namespace {

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

Observation compare(bool holds, double value, double limit, std::string detail, const char* op) {
  Observation o;
  o.value = value;
  o.limit = limit;
  if (!std::isfinite(value) || std::isnan(limit)) {
    o.outcome = Outcome::NotEvaluable;
    o.detail = detail + ": not a finite number (" + num(value) + ")";
    return o;
  }
  o.outcome = holds ? Outcome::Holds : Outcome::Violated;
  o.detail = detail + " = " + num(value) + (holds ? " " : " NOT ") + op + " " + num(limit);
  return o;
}

}  // namespace

Observation at_most(double value, double limit, std::string detail) {
  return compare(value <= limit, value, limit, std::move(detail), "<=");
}
Observation below(double value, double limit, std::string detail) {
  return compare(value < limit, value, limit, std::move(detail), "<");
}
Observation above(double value, double limit, std::string detail) {
  return compare(value > limit, value, limit, std::move(detail), ">");
}
namespace {

Observation with_outcome(Outcome outcome, std::string why) {
  Observation o;
  o.outcome = outcome;
  o.detail = std::move(why);
  return o;
}

}  // namespace

Observation violated(std::string why) { return with_outcome(Outcome::Violated, std::move(why)); }
Observation holds(std::string why) { return with_outcome(Outcome::Holds, std::move(why)); }
Observation not_applicable(std::string why) { return with_outcome(Outcome::NotApplicable, std::move(why)); }
Observation not_evaluable(std::string why) { return with_outcome(Outcome::NotEvaluable, std::move(why)); }

void ObservationSink::offer(const Observation& o) {
  // Discards are counted for the campaign proper, not while shrinking a failure.
  switch (o.outcome) {
    case Outcome::NotApplicable:
      if (violated == 0) ++not_applicable;
      return;
    case Outcome::NotEvaluable:
      if (violated == 0 && not_evaluable++ == 0) first_not_evaluable = o;
      return;
    case Outcome::Violated:
      if (violated++ == 0) first_violation = o;
      last_violation = o;
      break;
    case Outcome::Holds: break;
  }
  const bool first = evaluated++ == 0;
  // Higher rank = worse. A violation without a number (e.g. a run that ended early) is the worst there is;
  // a pass without a number the least informative.
  auto rank = [this](const Observation& x) {
    if (std::isnan(x.value)) return x.outcome == Outcome::Violated ? HUGE_VAL : -HUGE_VAL;
    return larger_is_worse ? x.value : -x.value;
  };
  if (first || rank(o) > rank(worst)) worst = o;
}

Property meta(std::string id, std::string equation, PaperItems paper_items, std::string claim, std::string worst_label,
              bool larger_is_worse, int max_discard_ratio, int shrink_budget) {
  Property p;
  p.id = std::move(id);
  p.equation = std::move(equation);
  p.paper_items = std::move(paper_items);
  p.claim = std::move(claim);
  p.worst_label = std::move(worst_label);
  p.larger_is_worse = larger_is_worse;
  p.max_discard_ratio = max_discard_ratio;
  p.shrink_budget = shrink_budget;
  return p;
}

std::string Property::layer() const {
  const auto a = id.find('.');
  const auto b = id.find('.', a + 1);
  return a == std::string::npos ? id : id.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1);
}

std::optional<std::string> failure_of(const Observation& o, const ObservationSink* sink) {
  if (o.outcome == Outcome::Violated) return o.detail;
  if (o.outcome == Outcome::NotEvaluable && !sink) return "not evaluable (fail closed): " + o.detail;
  return std::nullopt;
}

void fail_case(const std::string& description) {
  throw rc::detail::CaseResult(rc::detail::CaseResult::Type::Failure, description);
}

void report(Observation o, const Counterexample& state, ObservationSink* sink) {
  using rc::detail::CaseResult;
  o.state = state;
  if (sink) sink->offer(o);
  if (o.outcome == Outcome::Holds) return;
  if (const auto failure = failure_of(o, sink)) fail_case(*failure);
  // Discarded: not applicable, or not evaluable and counted by the sink.
  throw CaseResult(CaseResult::Type::Discard,
                   o.outcome == Outcome::NotApplicable ? o.detail : "not evaluable: " + o.detail);
}

std::uint64_t seed_for(std::uint64_t seed, const std::string& id) {
  std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a of the id: stable across runs and platforms
  for (unsigned char c : id) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return derive_seed(seed, h);
}

namespace {

// rapidcheck prints progress through a listener; the suite reports through PropertyRun instead.
struct SilentListener : rc::detail::TestListener {
  void onTestCaseFinished(const rc::detail::CaseDescription&) override {}
  void onShrinkTried(const rc::detail::CaseDescription&, bool) override {}
  void onTestFinished(const rc::detail::TestMetadata&, const rc::detail::TestResult&) override {}
};

// RC_CLASSIFY's tags are shown values: a string tag comes quoted.
std::string class_name(const std::string& tag) {
  if (tag.size() >= 2 && tag.front() == '"' && tag.back() == '"') return tag.substr(1, tag.size() - 2);
  return tag;
}

std::string show_example(const rc::detail::Example& ex) {
  std::string out;
  for (const auto& [type, value] : ex) out += (out.empty() ? "" : "\n") + value;
  return out;
}

// One rapidcheck run of `p` (under rapidcheck_lock: rapidcheck's state is process-wide).
rc::detail::TestResult check_once(const Property& p, int cases, std::uint64_t seed, ObservationSink& sink,
                                  CaseOracle* oracle) {
  using namespace rc::detail;
  TestParams params;
  params.seed = seed;
  params.maxSuccess = cases;
  params.maxDiscardRatio = p.max_discard_ratio;
  TestMetadata meta;
  meta.id = p.id;
  meta.description = p.claim;
  SilentListener listener;
  const std::lock_guard<std::mutex> lock(rapidcheck_lock());
  return checkProperty(toProperty(p.make_testable(&sink, p.shrink_budget, oracle)), meta, params, listener, {});
}

// The passes of run_property (case_oracle.hpp) until one assumed nothing; its result and sink.
rc::detail::TestResult run_passes(const Property& p, int cases, std::uint64_t seed, ObservationSink& sink,
                                  CaseOracle* oracle) {
  for (;;) {
    sink = ObservationSink{};
    sink.larger_is_worse = p.larger_is_worse;
    if (oracle) oracle->begin_pass();
    rc::detail::TestResult result = check_once(p, cases, seed, sink, oracle);
    if (!oracle || oracle->complete()) return result;
    oracle->evaluate_queued();
  }
}

}  // namespace

std::vector<CaseWindow> case_parts(const Property& p, int cases) {
  if (!p.speculate) return {CaseWindow{}};
  const std::size_t n = static_cast<std::size_t>(std::max(cases, 1));
  const std::size_t size = std::max<std::size_t>(kCasesPerPart, (n + kMaxCaseParts - 1) / kMaxCaseParts);
  std::vector<CaseWindow> parts;
  for (std::size_t lo = 0; lo < n; lo += size) parts.push_back({lo, lo + size < n ? lo + size : CaseWindow{}.hi});
  return parts;
}

std::vector<RecordedCase> evaluate_property_part(const Property& p, int cases, std::uint64_t seed,
                                                 const CaseWindow& window) {
  if (!p.speculate) throw std::invalid_argument(p.id + " evaluates inline: its cases do not split into parts");
  CaseOracle oracle(window);
  ObservationSink sink;
  run_passes(p, cases, seed_for(seed, p.id), sink, &oracle);
  return oracle.recorded();
}

std::vector<RecordedCase> merge_case_parts(const std::vector<CaseWindow>& parts,
                                           const std::vector<std::vector<RecordedCase>>& records) {
  if (parts.size() != records.size()) throw std::invalid_argument("merge_case_parts: one record list per part");
  std::vector<RecordedCase> out;
  for (const auto& part : records) {
    bool broken = false;  // an evaluation of the part's own did not hold (it recorded the rest of the run)
    for (const RecordedCase& r : part) {
      if (!out.empty() && r.call <= out.back().call)
        throw std::invalid_argument("merge_case_parts: the records' calls do not increase");
      broken = broken || r.observation.outcome != Outcome::Holds;
      out.push_back(r);
    }
    if (broken) break;
  }
  return out;
}

PropertyRun run_property(const Property& p, int cases, std::uint64_t seed, const std::vector<RecordedCase>& known,
                         std::size_t* evaluations) {
  using namespace rc::detail;
  PropertyRun run;
  run.id = p.id;
  run.cases = cases;
  run.seed = seed_for(seed, p.id);
  // Speculating properties evaluate outside the lock, in passes (case_oracle.hpp); the others inline, in
  // one pass.
  if (!known.empty() && !p.speculate) throw std::invalid_argument(p.id + " evaluates inline: nothing to preload");
  CaseOracle oracle;
  oracle.preload(known);
  ObservationSink sink;
  const TestResult result = run_passes(p, cases, run.seed, sink, p.speculate ? &oracle : nullptr);
  if (evaluations) *evaluations = oracle.evaluations();

  if (result.is<SuccessResult>()) {
    const auto& success = result.get<SuccessResult>();
    run.passed = success.numSuccess;
    for (const auto& [tags, count] : success.distribution)
      for (const auto& tag : tags) run.classes[class_name(tag)] += count;
    if (sink.not_evaluable > 0) {
      run.verdict = Verdict::Inconclusive;
      run.message = std::to_string(sink.not_evaluable) + " case(s) could not be evaluated, e.g. " +
                    sink.first_not_evaluable.detail;
    } else {
      run.verdict = Verdict::Pass;
    }
    run.worst = sink.worst;
  } else if (result.is<FailureResult>()) {
    const auto& f = result.get<FailureResult>();
    run.verdict = Verdict::Fail;
    run.passed = f.numSuccess;
    run.message = f.description;
    run.counterexample = show_example(f.counterExample);
    run.worst = sink.last_violation;
    run.first_failure = sink.first_violation;
  } else if (result.is<GaveUpResult>()) {
    const auto& g = result.get<GaveUpResult>();
    run.verdict = Verdict::Inconclusive;
    run.passed = g.numSuccess;
    run.message = "gave up after " + std::to_string(g.numSuccess) +
                  " passing case(s): " + std::to_string(sink.not_applicable) + " not applicable, " +
                  std::to_string(sink.not_evaluable) + " not evaluable" +
                  (sink.not_evaluable ? " (e.g. " + sink.first_not_evaluable.detail + ")" : "");
    run.worst = sink.worst;
  } else {
    run.verdict = Verdict::Inconclusive;
    run.message = "rapidcheck error: " + result.get<Error>().description;
  }
  run.not_applicable = sink.not_applicable;
  run.not_evaluable = sink.not_evaluable;
  return run;
}

Evidence to_evidence(const Property& p, const PropertyRun& run, const std::string& region) {
  Evidence e = make_evidence(p.id, p.equation, p.paper_items, p.claim);
  e.verdict = run.verdict;
  e.region = region;
  e.samples = static_cast<std::size_t>(run.passed) + run.not_evaluable + (run.verdict == Verdict::Fail ? 1 : 0);
  e.seed = run.seed;
  e.worst_label = p.worst_label;
  e.worst = run.worst.value;
  e.tolerance = run.worst.limit;
  e.counterexample = run.worst.state;  // the shrunk counterexample, or where a passing property came closest
  e.figures["cases_requested"] = run.cases;
  e.figures["cases_passed"] = run.passed;
  e.figures["cases_not_applicable"] = static_cast<double>(run.not_applicable);
  e.figures["cases_not_evaluable"] = static_cast<double>(run.not_evaluable);
  if (!run.worst.detail.empty())
    e.notes.push_back((run.verdict == Verdict::Fail ? "counterexample: " : "worst case: ") + run.worst.detail);
  if (run.verdict == Verdict::Fail && !run.first_failure.detail.empty()) {
    e.notes.push_back("as first found, before shrinking: " + run.first_failure.detail);
    e.figures["first_failure_value"] = run.first_failure.value;
  }
  if (!run.message.empty() && run.message != run.worst.detail) e.notes.push_back(run.message);
  if (!run.counterexample.empty()) e.notes.push_back("shrunk counterexample: " + run.counterexample);
  return e;
}

}  // namespace afsmc::properties
