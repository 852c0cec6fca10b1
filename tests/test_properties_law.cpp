// Control-law layer: identity (8), its decomposition with mismatch and disturbance, O10 soundness, the
// adequacy of K and the effect of a bounded disturbance, through the proofs' true V-dot; and each failing
// where it must (printed law, printed model, K too small, a disturbance beyond its bound).
#include "test_properties_support.hpp"

#include "properties/generators.hpp"
#include "properties/law_properties.hpp"

using namespace afsmc;
using namespace afsmc::properties;

namespace {

// A small region around rest where a large K dominates Ṁ and the mismatch terms: constant-λ SMC.
SuiteConfig small_region_smc(double K) {
  SuiteConfig c = test::default_suite();
  c.controller.kind = control::ControllerKind::Smc;
  c.controller.switching.K = Vec3<double>::Constant(K);
  c.region.qd_max = Vec3<double>::Constant(0.2);
  c.region.e_max = Vec3<double>::Constant(0.05);
  c.region.ed_max = Vec3<double>::Constant(0.2);
  c.region.qdd_des_max = Vec3<double>::Constant(0.5);
  return c;
}

int cases_in(const PropertyRun& run, const std::string& class_name) {
  const auto it = run.classes.find(class_name);
  return it == run.classes.end() ? 0 : it->second;
}

}  // namespace

TEST_CASE(
    "the derived law on the consistent model keeps (8), the decomposition, O10 soundness and the disturbance bound",
    "[prop][law]") {
  const std::vector<Property> ps = law_properties(test::default_suite());
  for (const char* id : {"P.law.identity8", "P.law.decomposition", "P.law.decrease_where_eq10", "P.law.disturbance"}) {
    test::prop_holds(test::find(ps, id));
  }
}

TEST_CASE("the printed law of eq. (3) breaks identity (8), its decomposition still holds", "[prop][law]") {
  SuiteConfig c = test::default_suite();
  c.controller.law = control::Law::Printed;
  const std::vector<Property> ps = law_properties(c);
  CHECK(test::run_fixed(test::find(ps, "P.law.identity8")).verdict == Verdict::Fail);
  // The missing 2 M lambda e_dot is exactly the law residual w: V-dot = eq. (8) + s^T w + s^T f stays exact.
  test::prop_holds(test::find(ps, "P.law.decomposition"));
  // And where (10) holds V-dot is not always negative any more.
  CHECK(test::run_fixed(test::find(ps, "P.law.decrease_where_eq10")).verdict == Verdict::Fail);
}

TEST_CASE("the printed model breaks identity (8) and its decomposition", "[prop][law]") {
  const std::vector<Property> ps = law_properties(test::printed_suite());
  CHECK(test::run_fixed(test::find(ps, "P.law.identity8")).verdict == Verdict::Fail);
  CHECK(test::run_fixed(test::find(ps, "P.law.decomposition")).verdict == Verdict::Fail);
}

TEST_CASE("K adequacy: fails over the workspace, holds for a large K on a small region, fails for a small K",
          "[prop][law]") {
  // K = [30, 60, 40] does not make V-dot negative everywhere outside the layer of the workspace
  // region (the 1/2 s^T Mdot s and s^T M lambda_dot e terms win; pinned in test_properties_regressions.cpp).
  CHECK(test::run_fixed(test::find(law_properties(test::workspace_suite()), "P.law.K_adequate")).verdict ==
        Verdict::Fail);
  test::prop_holds(test::find(law_properties(small_region_smc(200.0)), "P.law.K_adequate"));
  CHECK(test::run_fixed(test::find(law_properties(small_region_smc(0.5)), "P.law.K_adequate")).verdict ==
        Verdict::Fail);
}

TEST_CASE("a disturbance beyond its bound breaks the disturbance property", "[prop][law]") {
  const SuiteConfig c = test::default_suite();
  REQUIRE((c.fext_max.array() > 0.0).all());  // the scenarios' bound [5, 10, 5]
  test::prop_holds(test::find(law_properties(c, 1.0), "P.law.disturbance"));
  // Up to 40 d_i: beyond the switching gains K_i (K/d = [6, 30, 40]), which the condition credits with d only.
  const PropertyRun beyond = test::run_fixed(test::find(law_properties(c, 40.0), "P.law.disturbance"), 200);
  CHECK(beyond.verdict == Verdict::Fail);
}

TEST_CASE("identity (8) holds for every valid derived-law sliding controller (the suite's own claim)", "[prop][law]") {
  rc::prop("random valid AFSMC/SMC configurations with the derived law, exact nominal model", [] {
    SuiteConfig c = test::default_suite();
    c.controller = *controller_config();
    c.controller.law = control::Law::Derived;
    if (c.controller.kind == control::ControllerKind::Ctc) c.controller.kind = control::ControllerKind::Afsmc;
    const LawCase x = *law_case(c.region, Vec3<double>::Zero());
    const Observation o = eval_law_identity8(c, x);
    RC_LOG() << o.detail << "\n";
    RC_ASSERT(o.outcome == Outcome::Holds);
  });
}

TEST_CASE(
    "the law cases are classified by the sign cell of s and the boundary layer, and K_adequate passes only outside",
    "[prop][law][classes]") {
  const std::vector<Property> ps = law_properties(test::default_suite());
  const PropertyRun identity = test::run_fixed(test::find(ps, "P.law.identity8"));
  REQUIRE(identity.verdict == Verdict::Pass);
  const int inside = cases_in(identity, "s inside the boundary layer");
  const int outside = cases_in(identity, "s outside the boundary layer");
  CHECK(inside > 0);
  CHECK(outside > 0);
  CHECK(inside + outside == identity.passed);  // every passing case is in exactly one of them
  int cells = 0, in_cells = 0;
  for (const auto& [name, n] : identity.classes)
    if (name.rfind("s in (", 0) == 0) {
      ++cells;
      in_cells += n;
    }
  CHECK(cells >= 8);  // the eight orthants, at least
  CHECK(in_cells == identity.passed);
  // K_adequate discards the cases inside the layer: its passing cases are all outside.
  const PropertyRun k = test::run_fixed(test::find(ps, "P.law.K_adequate"));
  REQUIRE(k.verdict == Verdict::Pass);
  CHECK(cases_in(k, "s outside the boundary layer") == k.passed);
  CHECK(cases_in(k, "s inside the boundary layer") == 0);
}
