#pragma once
// One property = a generator of cases + a pure evaluation of a case into an Observation. The same
// Property runs three ways:
//   - in Catch2:  rc::prop(p.id, p.testable())           (case count and seed from RC_PARAMS);
//   - from code:  run_property(p, cases, seed)           (afsmc check: explicit count and seed, silent);
//   - pinned:     the evaluation function itself on one case (regression tests of found counterexamples).
// Fail closed: a case that cannot be evaluated (NaN, refused mass matrix, failed run) is never a pass:
// in Catch2 it fails the property; run_property reports INCONCLUSIVE unless a case FAILs.
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rapidcheck.h>

#include "common/evidence.hpp"
#include "properties/case_oracle.hpp"
#include "properties/cases.hpp"
#include "properties/observation.hpp"

namespace afsmc::properties {

// value ≤ limit holds (residuals, bounds); NaN in either is NotEvaluable.
Observation at_most(double value, double limit, std::string detail);
// value < limit holds strictly (e.g. V̇ < 0).
Observation below(double value, double limit, std::string detail);
// value > limit holds strictly (e.g. a positive weight sum).
Observation above(double value, double limit, std::string detail);
// A verdict that is not a comparison of numbers (e.g. a run that ended early breaks a promise).
Observation violated(std::string why);
Observation holds(std::string why);
Observation not_applicable(std::string why);
Observation not_evaluable(std::string why);

// Receives every observation of one run_property (including those made while shrinking).
struct ObservationSink {
  bool larger_is_worse = true;
  std::size_t evaluated = 0, not_applicable = 0, not_evaluable = 0, violated = 0;
  Observation worst;            // the worst evaluated observation (by value, in the property's direction)
  Observation first_violation;  // the failing case as first found, before shrinking
  Observation last_violation;   // the last violated one: rapidcheck accepts every failing shrink, so this is
                                // the shrunk counterexample
  Observation first_not_evaluable;
  void offer(const Observation& o);
};

struct Property {
  std::string id;           // "P.<layer>.<name>", e.g. "P.model.symmetry"
  std::string equation;     // what it checks, e.g. "eq. (8)"
  PaperItems paper_items;   // the same as data (common/paper_item.hpp)
  std::string claim;        // one sentence
  std::string worst_label;  // what Observation::value measures
  bool larger_is_worse = true;
  // false: a claim of the paper about performance (Section 5: better than SMC, CTC), not a promise of the
  // stability argument. It runs and reports its verdict but stays out of the suite's verdict and the gate.
  bool gating = true;
  int max_discard_ratio = 10;  // rapidcheck's limit on NotApplicable cases per passing case
  // Evaluations allowed while shrinking a failure; beyond, further shrink candidates are rejected unevaluated
  // and the smallest failure found so far is reported. Bounds the time expensive properties (simulations)
  // spend shrinking; counts, not clocks, so it stays deterministic.
  int shrink_budget = 2000;
  // true: every case simulates (ms each); run_suite starts these first.
  bool simulates = false;
  // true: run_property evaluates the cases outside rapidcheck's lock (case_oracle.hpp), so that properties
  // run in parallel; each observation that is not Holds costs a replay of the cases before it, so this is
  // for properties whose cases mostly hold (or are screened). Results are the same either way.
  bool speculate = false;
  // A nullary rapidcheck testable. With a sink, NotEvaluable cases are discarded and counted there;
  // without one they fail the case (fail closed for Catch2). With an oracle, evaluations are asked of it
  // (case_oracle.hpp: run_property evaluates them outside rapidcheck); without one they run inline.
  std::function<std::function<void()>(ObservationSink*, int shrink_budget, CaseOracle*)> make_testable;

  std::function<void()> testable() const { return make_testable(nullptr, shrink_budget, nullptr); }
  std::string layer() const;  // "model" for "P.model.symmetry"
};

// A property's description; make_property() adds the testable.
Property meta(std::string id, std::string equation, PaperItems paper_items, std::string claim, std::string worst_label,
              bool larger_is_worse = true, int max_discard_ratio = 10, int shrink_budget = 2000);

// The description rapidcheck fails the case with, or nothing when the case does not fail: Violated, and
// NotEvaluable without a sink (fail closed under Catch2).
std::optional<std::string> failure_of(const Observation& o, const ObservationSink* sink);

// Turns an observation into rapidcheck's verdict for the case (throws rapidcheck's case result on
// anything but Holds) after recording it in `sink`.
void report(Observation o, const Counterexample& state, ObservationSink* sink);

// Fails the current case with exactly `description` (RC_FAIL would prefix the source file and line).
[[noreturn]] void fail_case(const std::string& description);

// The shrink budget of one testable (shared by its copies).
struct ShrinkBudget {
  int budget = 0;
  bool shrinking = false;  // a case has failed: every later call is a shrink candidate
  int used = 0;
  std::string failing_case;  // rc::toString of the last failing case, and its failure
  std::string failing_detail;
  bool exhausted() const { return shrinking && used >= budget; }
};

// `classify(case)` tags a passing case with RC_CLASSIFY (what part of the input space it covers); the
// counts per class end in PropertyRun::classes and, under Catch2, in the test output.
// `screen(case)`: the observation when a cheap test decides it without the expensive evaluation (e.g. a
// precondition that is false: not applicable), else nothing. It runs inline, so a case it decides costs
// run_property no pass (case_oracle.hpp); `eval` must decide such a case the same way.
template <class Input, class Screen, class Eval, class Classify>
Property make_screened_property(Property meta, rc::Gen<Input> gen, Screen screen, Eval eval, Classify classify) {
  meta.make_testable = [gen, screen, eval, classify](ObservationSink* sink, int budget,
                                                     CaseOracle* oracle) -> std::function<void()> {
    auto state = std::make_shared<ShrinkBudget>();
    state->budget = budget;
    return [gen, screen, eval, classify, sink, state, oracle] {
      const Input in = *gen;
      if (state->exhausted()) {
        // Reject every new candidate unevaluated; the last failure stands (rapidcheck re-runs it to
        // describe it, and must see it fail again).
        if (rc::toString(in) == state->failing_case) fail_case(state->failing_detail);
        return;
      }
      if (state->shrinking) ++state->used;
      Observation o;
      if (oracle) {
        o = oracle->observe(
            rc::toString(in), [&] { return screen(in); }, [eval, in] { return eval(in); });
      } else {
        std::optional<Observation> screened = screen(in);
        o = screened ? std::move(*screened) : eval(in);
      }
      // rapidcheck counts the tags of passing cases only; discarded cases and shrink candidates can be many
      // and cheap to reject, and classifying them would cost as much as rejecting them.
      if (o.outcome == Outcome::Holds && !state->shrinking && !(oracle && oracle->last_assumed())) classify(in);
      if (const auto failure = failure_of(o, sink)) {
        state->shrinking = true;
        state->failing_case = rc::toString(in);
        state->failing_detail = *failure;
      }
      report(std::move(o), describe(in), sink);
    };
  };
  return meta;
}

template <class Input, class Eval, class Classify>
Property make_property(Property meta, rc::Gen<Input> gen, Eval eval, Classify classify) {
  return make_screened_property(
      std::move(meta), std::move(gen), [](const Input&) { return std::optional<Observation>(); }, std::move(eval),
      std::move(classify));
}

template <class Input, class Eval>
Property make_property(Property meta, rc::Gen<Input> gen, Eval eval) {
  return make_property(std::move(meta), std::move(gen), std::move(eval), [](const Input&) {});
}

struct PropertyRun {
  std::string id;
  Verdict verdict = Verdict::Inconclusive;
  std::uint64_t seed = 0;  // the rapidcheck seed of this property (seed_for(base, id))
  int cases = 0;           // cases asked for
  int passed = 0;          // cases that held
  std::size_t not_applicable = 0, not_evaluable = 0;
  std::string message;                 // rapidcheck's description of the failure, or why it is inconclusive
  std::string counterexample;          // the shrunk counterexample as rapidcheck shows it
  Observation worst;                   // the shrunk violation when failed, else the worst evaluated case
  Observation first_failure;           // when failed: the failing case as first found (before shrinking)
  std::map<std::string, int> classes;  // passing cases per RC_CLASSIFY class (a case may be in several)
};

// The seed of property `id` in a campaign with base seed `seed`: independent of which other properties
// run, so `--only` replays a property exactly.
std::uint64_t seed_for(std::uint64_t seed, const std::string& id);

// Runs `cases` cases from the seed seed_for(seed, p.id), shrinking a failure. Silent; deterministic.
// `known`: observations of a speculating property's cases found by evaluate_property_part, merged in part
// order; they are not evaluated again (`evaluations`, when given, counts those that were), and the run is
// the one without them.
PropertyRun run_property(const Property& p, int cases, std::uint64_t seed, const std::vector<RecordedCase>& known = {},
                         std::size_t* evaluations = nullptr);

// The parts a campaign splits a property's cases into (case_oracle.hpp, CaseWindow): one part (the whole
// run) for a property that evaluates inline, else parts of max(kCasesPerPart, ⌈cases/kMaxCaseParts⌉) evaluations,
// the last open-ended. They depend on the property and the case count only.
inline constexpr std::size_t kCasesPerPart = 25, kMaxCaseParts = 64;
std::vector<CaseWindow> case_parts(const Property& p, int cases);
// What one part of a speculating property's run observes (std::invalid_argument for one that evaluates
// inline). merge_case_parts joins the parts' records (`records[k]` of `parts[k]`) into run_property's `known`.
std::vector<RecordedCase> evaluate_property_part(const Property& p, int cases, std::uint64_t seed,
                                                 const CaseWindow& window);
// The parts' records in part order up to and including the first part one of whose own evaluations did not
// hold: the later parts' presumption (every earlier evaluation held) is false. std::invalid_argument when
// the calls do not increase (parts out of order or overlapping).
std::vector<RecordedCase> merge_case_parts(const std::vector<CaseWindow>& parts,
                                           const std::vector<std::vector<RecordedCase>>& records);

// The run as Evidence (id, equation, claim, verdict, samples, seed, worst, counterexample, notes).
Evidence to_evidence(const Property& p, const PropertyRun& run, const std::string& region);

}  // namespace afsmc::properties
