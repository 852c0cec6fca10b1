// Fuzzy layer: the tuner of eq. (4) keeps its properties on the default and on any valid configuration, and
// each check fails where it must (unsorted singletons, a wrong slope bound, a jump, vanishing weights).
#include "test_properties_support.hpp"

#include "control/fuzzy_tuner.hpp"
#include "properties/fuzzy_properties.hpp"
#include "properties/generators.hpp"

using namespace afsmc;
using namespace afsmc::properties;

TEST_CASE("the default tuner keeps every fuzzy property", "[prop][fuzzy]") {
  for (const Property& p : fuzzy_properties(test::default_suite())) test::prop_holds(p);
}

TEST_CASE("the Gaussian tuner keeps every fuzzy property", "[prop][fuzzy]") {
  SuiteConfig c = test::default_suite();
  c.controller.fuzzy.membership = control::Membership::Gaussian;
  for (const Property& p : fuzzy_properties(c)) test::prop_holds(p);
}

TEST_CASE("every valid tuner configuration keeps the fuzzy properties (the suite's own claim)", "[prop][fuzzy]") {
  rc::prop("weight sum, range, Lipschitz and rate bounds for random valid configurations and inputs", [] {
    const control::FuzzyConfig f = *fuzzy_config();
    const FuzzyCase x = *fuzzy_case(f);
    for (auto eval : {&eval_fuzzy_weight_sum, &eval_fuzzy_lambda_range}) {
      const Observation o = eval(f, x);
      RC_ASSERT(o.outcome == Outcome::Holds);
    }
    RC_ASSERT(eval_fuzzy_lipschitz(f, x).outcome == Outcome::Holds);
    RC_ASSERT(eval_fuzzy_rate_bound(f, x).outcome == Outcome::Holds);
    RC_ASSERT(eval_fuzzy_continuity(f, *fuzzy_step_case(f)).outcome == Outcome::Holds);
  });
}

TEST_CASE("lambda_range fails when the singletons are not ordered S < ... < L", "[prop][fuzzy]") {
  SuiteConfig c = test::default_suite();
  c.controller.fuzzy.output = {12.0, 6.0, 8.0, 10.0, 4.0};  // S and L swapped: valid (all > 0) but not ordered
  const PropertyRun run = test::run_fixed(test::find(fuzzy_properties(c), "P.fuzzy.lambda_range"));
  CHECK(run.verdict == Verdict::Fail);
}

TEST_CASE("the Lipschitz and rate checks fail with half the slope bound O9 uses", "[prop][fuzzy]") {
  const control::FuzzyConfig f = test::default_suite().controller.fuzzy;
  auto halved = [&](auto eval) {
    Property p = make_property(meta("P.test.halved", "", {}, "", ""), fuzzy_case(f), [f, eval](const FuzzyCase& x) {
      return eval(f, x, 0.5 * control::fuzzy_slope_bound_e(f, x.joint),
                  0.5 * control::fuzzy_slope_bound_ed(f, x.joint));
    });
    return test::run_fixed(p, 200).verdict;
  };
  using Eval = Observation (*)(const control::FuzzyConfig&, const FuzzyCase&, double, double);
  CHECK(halved(static_cast<Eval>(eval_fuzzy_lipschitz)) == Verdict::Fail);
  CHECK(halved(static_cast<Eval>(eval_fuzzy_rate_bound)) == Verdict::Fail);
}

TEST_CASE("the continuity check fails on a lambda with a jump at a set centre", "[prop][fuzzy]") {
  const control::FuzzyConfig f = test::default_suite().controller.fuzzy;
  auto jump = [](double e, double) { return e < 0.5 ? 4.0 : 12.0; };  // jumps at the centre PS (e = 0.5 universe)
  Property p = make_property(meta("P.test.jump", "", {}, "", ""), fuzzy_step_case(f),
                             [jump](const FuzzyCase& x) { return continuity_of(jump, 8.0, 12.0, x); });
  CHECK(test::run_fixed(p, 200).verdict == Verdict::Fail);
}

TEST_CASE("a very narrow Gaussian width makes the weights of eq. (4) vanish: weight_sum fails", "[prop][fuzzy]") {
  // At sigma = 0.001 exp(-(1/4)^2 / (2 sigma^2)) underflows to 0 between the centres: the denominator of
  // eq. (4) is 0 and lambda is 0/0. control::validate now refuses widths below 0.02 (found by this property).
  SuiteConfig c = test::default_suite();
  c.controller.fuzzy.membership = control::Membership::Gaussian;
  c.controller.fuzzy.gaussian_width = 0.001;
  const std::vector<Property> ps = fuzzy_properties(c);
  CHECK(test::run_fixed(test::find(ps, "P.fuzzy.weight_sum")).verdict == Verdict::Fail);
  CHECK(test::run_fixed(test::find(ps, "P.fuzzy.lambda_range")).verdict != Verdict::Pass);
}
