// Numerics layer: CVODE against the fixed-step RK4 reference on random short closed loops.
#include "test_properties_support.hpp"

#include "properties/numerics_properties.hpp"

using namespace afsmc;
using namespace afsmc::properties;

TEST_CASE("CVODE at rtol 1e-10 agrees with RK4 to 1e4 rtol on random short closed loops", "[prop][numerics]") {
  study::Study s = study::default_study();
  s.integrator.rtol = 1e-10;
  s.integrator.atol = 1e-12;
  SuiteConfig c = suite_config(s);
  c.numerics_horizon = 0.3;
  REQUIRE(c.rk4_tolerance == Approx(1e-6));
  test::prop_holds(numerics_properties(c).front());
}

TEST_CASE("the agreement check fails when asked for more than the integrator delivers", "[prop][numerics]") {
  SuiteConfig c = test::default_suite();
  c.rk4_tolerance = 1e-10;  // CVODE at rtol 1e-8 is ~1e-7 off after 0.1 s
  CHECK(test::run_fixed(numerics_properties(c).front(), 20).verdict == Verdict::Fail);
}

TEST_CASE("at the default rtol 1e-8 CVODE agrees with RK4 to 1e-4 on random short closed loops", "[prop][numerics]") {
  test::prop_holds(numerics_properties(test::default_suite()).front());
}
