// Model layer: the structural identities hold at random states of the consistent model (with parameter
// deviations) and fail on the printed eq. (2).
#include "test_properties_support.hpp"

#include "properties/model_properties.hpp"

using namespace afsmc;
using namespace afsmc::properties;

TEST_CASE("the lagrangian model keeps every structural identity at random states", "[prop][model]") {
  SuiteConfig c = test::default_suite();
  for (const Property& p : model_properties(c)) test::prop_holds(p);
}

TEST_CASE("the lagrangian model keeps them with plant parameters within x(1 +- 0.5)", "[prop][model]") {
  SuiteConfig c = test::default_suite();
  c.region.parameter_deviation = 0.5;
  for (const Property& p : model_properties(c)) test::prop_holds(p);
}

TEST_CASE("the printed model of eq. (2) fails every structural identity it can be evaluated on", "[prop][model]") {
  const std::vector<Property> ps = model_properties(test::printed_workspace_suite());
  for (const char* id : {"P.model.symmetry", "P.model.positive_definite", "P.model.skew_symmetry",
                         "P.model.christoffel", "P.model.energy_balance"}) {
    const PropertyRun run = test::run_fixed(test::find(ps, id));
    INFO(id << ": " << run.message);
    CHECK(run.verdict == Verdict::Fail);
    CHECK_FALSE(run.counterexample.empty());
  }
  // The round trip is algebra (M⁻¹ M = 1) and holds where forward dynamics accepts M; where the printed M
  // is indefinite it refuses, so the property is not a pass: INCONCLUSIVE (fail closed).
  const PropertyRun rt = test::run_fixed(test::find(ps, "P.model.round_trip"));
  CHECK(rt.verdict == Verdict::Inconclusive);
  CHECK(rt.not_evaluable > 0);
}

TEST_CASE("under Catch2 a case that cannot be evaluated fails the property (fail closed)", "[prop][model]") {
  const std::vector<Property> ps = model_properties(test::printed_workspace_suite());
  const Property& p = test::find(ps, "P.model.round_trip");
  rc::detail::TestParams params;
  params.seed = 42;
  const auto result =
      rc::detail::checkProperty(rc::detail::toProperty(p.testable()), rc::detail::TestMetadata{}, params);
  REQUIRE(result.is<rc::detail::FailureResult>());
  CHECK(result.get<rc::detail::FailureResult>().description.find("not evaluable") != std::string::npos);
}
