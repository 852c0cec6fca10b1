// Closed-loop layer (simulation, 0.5 s horizons here to stay fast): what holds for the default AFSMC, and
// each property failing where it must (printed model, printed law, K too small, a disturbance beyond bound).
#include "test_properties_support.hpp"

#include "properties/loop_properties.hpp"

using namespace afsmc;
using namespace afsmc::properties;

namespace {

SuiteConfig fast(SuiteConfig c) {
  c.horizon = 0.5;
  return c;
}

}  // namespace

TEST_CASE("the default AFSMC: bounded, reaches within |s(0)|/eta, keeps the ultimate error bound", "[prop][loop]") {
  const std::vector<Property> ps = loop_properties(fast(test::default_suite()));
  for (const char* id : {"P.loop.bounded", "P.loop.reaching_time", "P.loop.ultimate_error"}) {
    test::prop_holds(test::find(ps, id));
  }
}

TEST_CASE("over the workspace with K = [30, 60, 40]: V increases outside the layer under a bounded disturbance",
          "[prop][loop]") {
  // The first session's default (counterexamples pinned in test_properties_regressions.cpp).
  const std::vector<Property> ps = loop_properties(test::workspace_suite());
  CHECK(test::run_fixed(test::find(ps, "P.loop.lyapunov_decrease")).verdict == Verdict::Fail);
}

TEST_CASE("the default AFSMC: V decreases outside the layer, CTC tracks better (a claim, not gated)", "[prop][loop]") {
  const std::vector<Property> ps = loop_properties(test::default_suite());
  CHECK(test::run_fixed(test::find(ps, "P.loop.lyapunov_decrease"), 30).verdict == Verdict::Pass);
  const Property& versus = test::find(ps, "P.loop.afsmc_vs_ctc");
  CHECK_FALSE(versus.gating);
  CHECK(test::run_fixed(versus).verdict == Verdict::Fail);
  CHECK(test::find(ps, "P.loop.lyapunov_decrease").gating);
}

TEST_CASE("the printed configuration fails the closed-loop properties: its plant M is indefinite", "[prop][loop]") {
  const std::vector<Property> ps = loop_properties(fast(test::printed_workspace_suite()));
  for (const char* id : {"P.loop.bounded", "P.loop.reaching_time", "P.loop.ultimate_error"}) {
    const PropertyRun run = test::run_fixed(test::find(ps, id), 20);
    INFO(id << ": " << run.worst.detail);
    CHECK(run.verdict == Verdict::Fail);
    CHECK(run.worst.detail.find("mass_matrix") != std::string::npos);
  }
  // V = 1/2 s^T M s with an indefinite M is no Lyapunov function: it rises from the first sample.
  CHECK(test::run_fixed(test::find(ps, "P.loop.lyapunov_decrease"), 20).verdict == Verdict::Fail);
}

TEST_CASE("the printed law on the consistent plant misses the predicted reaching times", "[prop][loop]") {
  SuiteConfig c = fast(test::default_suite());
  c.controller.law = control::Law::Printed;
  c.controller.kind = control::ControllerKind::Smc;  // constant lambda: eta is positive for most cases
  CHECK(test::run_fixed(test::find(loop_properties(c), "P.loop.reaching_time"), 50).verdict == Verdict::Fail);
}

TEST_CASE("K too small: V no longer decreases outside the layer", "[prop][loop]") {
  SuiteConfig c = fast(test::default_suite());
  c.controller.switching.K = Vec3<double>::Constant(1.0);
  CHECK(test::run_fixed(test::find(loop_properties(c), "P.loop.lyapunov_decrease"), 50).verdict == Verdict::Fail);
}

TEST_CASE("a disturbance beyond the bound the analysis assumes breaks the reaching-time bound", "[prop][loop]") {
  SuiteConfig c = fast(test::workspace_suite());
  c.controller.kind = control::ControllerKind::Smc;
  // eta assumes |f_i| <= d_i = [5, 10, 5]; the generated disturbances reach 5 d_i.
  CHECK(test::run_fixed(test::find(loop_properties(c, 5.0), "P.loop.reaching_time"), 50).verdict == Verdict::Fail);
}

TEST_CASE("for a computed-torque configuration the s-based closed-loop properties are not part of the suite",
          "[prop][loop]") {
  SuiteConfig c = test::default_suite();
  c.controller.kind = control::ControllerKind::Ctc;
  const std::vector<std::string> ids = property_ids(loop_properties(c));
  CHECK(std::find(ids.begin(), ids.end(), "P.loop.bounded") != ids.end());
  CHECK(std::find(ids.begin(), ids.end(), "P.loop.reaching_time") == ids.end());
  CHECK(std::find(ids.begin(), ids.end(), "P.loop.lyapunov_decrease") == ids.end());
}
