// Running properties: verdicts (fail closed), determinism, seeds, shrink budget, Evidence, the suite's inputs.
#include "test_properties_support.hpp"

#include "common/errors.hpp"
#include "properties/case_classes.hpp"
#include "properties/generators.hpp"
#include "properties/model_properties.hpp"

using namespace afsmc;
using namespace afsmc::properties;

namespace {

Property with_eval(std::function<Observation(const ModelCase&)> eval, int shrink_budget = 2000) {
  Property p = meta("P.test.custom", "eq. (t)", {}, "a test claim", "value", true, 10, shrink_budget);
  return make_property(p, model_case(test::workspace_suite()), std::move(eval));
}

}  // namespace

TEST_CASE("verdicts: holds -> PASS, violated -> FAIL, not evaluable -> INCONCLUSIVE, never applicable -> INCONCLUSIVE",
          "[prop][runner]") {
  CHECK(run_property(with_eval([](const ModelCase&) { return at_most(0.0, 1.0, "v"); }), 50, 1).verdict ==
        Verdict::Pass);
  CHECK(run_property(with_eval([](const ModelCase& x) { return at_most(x.x.q[2], 1.0, "q3"); }), 50, 1).verdict ==
        Verdict::Fail);
  const PropertyRun ne = run_property(with_eval([](const ModelCase&) { return not_evaluable("NaN"); }), 50, 1);
  CHECK(ne.verdict == Verdict::Inconclusive);
  CHECK(ne.passed == 0);
  // A few unevaluable cases among passing ones are still not a pass.
  const PropertyRun some = run_property(
      with_eval([](const ModelCase& x) { return x.x.q[2] > 3.0 ? not_evaluable("refused") : holds("ok"); }), 100, 1);
  CHECK(some.verdict == Verdict::Inconclusive);
  CHECK(some.not_evaluable > 0);
  CHECK(run_property(with_eval([](const ModelCase&) { return not_applicable("never"); }), 50, 1).verdict ==
        Verdict::Inconclusive);
  // A NaN measurement is not evaluable, whatever the comparison.
  CHECK(at_most(std::nan(""), 1.0, "x").outcome == Outcome::NotEvaluable);
  CHECK(below(HUGE_VAL, 0.0, "x").outcome == Outcome::NotEvaluable);
}

TEST_CASE("same seed, same result, the seed of a property depends on its id only", "[prop][runner]") {
  const Property p = with_eval([](const ModelCase& x) { return at_most(x.x.qd.norm(), 1.0, "|qd|"); });
  const PropertyRun a = run_property(p, 100, 7), b = run_property(p, 100, 7), c = run_property(p, 100, 8);
  REQUIRE(a.verdict == Verdict::Fail);
  CHECK(a.counterexample == b.counterexample);
  CHECK(a.passed == b.passed);
  CHECK(a.worst.value == b.worst.value);
  CHECK(a.seed == seed_for(7, "P.test.custom"));
  CHECK(c.seed != a.seed);
  CHECK(seed_for(7, "P.a") != seed_for(7, "P.b"));
}

TEST_CASE("the shrink budget bounds the evaluations spent shrinking and keeps the failure", "[prop][runner]") {
  int calls = 0;
  auto eval = [&calls](const ModelCase& x) {
    ++calls;
    return at_most(std::abs(x.x.q[0]) + std::abs(x.x.q[2]) + x.x.qd.norm(), 0.5, "sum");
  };
  const PropertyRun full = run_property(with_eval(eval), 100, 3);
  const int full_calls = calls;
  calls = 0;
  const PropertyRun cut = run_property(with_eval(eval, 5), 100, 3);
  REQUIRE(full.verdict == Verdict::Fail);
  REQUIRE(cut.verdict == Verdict::Fail);
  CHECK(calls <= cut.passed + 1 + 5);
  CHECK(calls < full_calls);
  CHECK(cut.message == cut.worst.detail);  // rapidcheck saw the reported case fail again
  CHECK(cut.worst.outcome == Outcome::Violated);
}

TEST_CASE("a run becomes Evidence with id, verdict, seed, samples, counterexample and notes", "[prop][runner]") {
  const Property p = with_eval([](const ModelCase& x) { return at_most(x.x.q[2], 1.0, "q3"); });
  const PropertyRun run = run_property(p, 100, 5);
  const Evidence e = to_evidence(p, run, "region text");
  CHECK(e.id == "P.test.custom");
  CHECK(e.verdict == Verdict::Fail);
  CHECK(e.seed == run.seed);
  CHECK(e.samples == static_cast<std::size_t>(run.passed) + 1);
  CHECK(e.region == "region text");
  CHECK(e.counterexample.at("q")[2] > 1.0);
  CHECK(e.worst > e.tolerance);
  CHECK_FALSE(e.notes.empty());
}

TEST_CASE("run_suite: bad --cases and unknown --only are input errors naming the option", "[prop][runner]") {
  const SuiteConfig c = test::default_suite();
  try {
    run_suite(c, 0, 1);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.field() == "--cases");
  }
  try {
    run_suite(c, 10, 1, {"P.no.such"});
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.field() == "--only");
  }
  const SuiteRun one = run_suite(c, 10, 1, {"P.model.symmetry"});
  REQUIRE(one.runs.size() == 1);
  CHECK(one.evidence.front().id == "P.model.symmetry");
  CHECK(one.evidence.front().verdict == Verdict::Pass);
}

TEST_CASE("suite_config: the disturbance bound is the larger of the region's and the scenarios'", "[prop][runner]") {
  study::Study s = study::default_study();
  CHECK(suite_config(s).fext_max.isApprox(Vec3<double>(5.0, 10.0, 5.0)));
  s.region.fext_max = Vec3<double>(20.0, 0.0, 0.0);
  CHECK(suite_config(s).fext_max.isApprox(Vec3<double>(20.0, 10.0, 5.0)));
  CHECK(suite_config(s).rk4_tolerance == Approx(1e4 * s.integrator.rtol));
}

TEST_CASE("a passing run counts its cases per RC_CLASSIFY class, and sign_cell names the orthant", "[prop][runner]") {
  const Property p = make_property(
      meta("P.test.classes", "eq. (t)", {}, "a test claim", "value"), model_case(test::workspace_suite()),
      [](const ModelCase&) { return holds("ok"); },
      [](const ModelCase& x) {
        RC_CLASSIFY(x.x.qd[0] > 0.0, "qd1 > 0");
        RC_CLASSIFY(x.x.qd[0] <= 0.0, "qd1 <= 0");
      });
  const PropertyRun run = run_property(p, 100, 1);
  REQUIRE(run.verdict == Verdict::Pass);
  CHECK(run.classes.at("qd1 > 0") > 0);
  CHECK(run.classes.at("qd1 <= 0") > 0);
  CHECK(run.classes.at("qd1 > 0") + run.classes.at("qd1 <= 0") == run.passed);
  CHECK(sign_cell(Vec3<double>(1.0, -2.0, 0.0)) == "(+, -, 0)");
}
