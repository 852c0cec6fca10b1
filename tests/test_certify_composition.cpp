// Eqs. (9) and (10) certified by composition (certify/composition.hpp): on the default study the premises
// hold and the composed bounds are above every sampled value of V̇ − RHS(9) and of V̇ on D; each premise,
// broken alone, is named and sends the certificate back to branch-and-bound; the paper's printed law is never
// certified by it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "campaign/study_systems.hpp"
#include "certify/certify.hpp"
#include "certify/composition.hpp"
#include "certify/problems.hpp"
#include "certify/region_enclosure.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::certify;

namespace {

// The default study's proven upper ends (proofs/README.md) and the constants × 1.01 the conditions use.
const proofs::Constants kProven{86.433868, 0.7127229, 315.75694, 0.0};
const proofs::Constants kUsed{86.433868 * 1.01, 0.7127229 * 1.01, 315.75694 * 1.01, 0.0};

bool names(const std::vector<std::string>& unmet, const std::string& what) {
  return std::any_of(unmet.begin(), unmet.end(),
                     [&](const std::string& u) { return u.find(what) != std::string::npos; });
}

const Evidence& find(const std::vector<Evidence>& ev, const std::string& id) {
  const auto it = std::find_if(ev.begin(), ev.end(), [&](const Evidence& e) { return e.id == id; });
  REQUIRE(it != ev.end());
  return *it;
}

double figure(const Evidence& e, const std::string& name) {
  const auto it = e.figures.find(name);
  return it == e.figures.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

}  // namespace

TEST_CASE("composition: the default study meets every premise and the bound is above all sampled values",
          "[certify][composition]") {
  const proofs::ProofSystem sys = campaign::proof_system(study::default_study());
  REQUIRE(bound_premises_unmet(sys, kUsed, kProven).empty());
  const double upper = composed_bound_upper(sys, kUsed, kProven);
  CHECK(upper < 0.0);
  CHECK(upper == Approx(-0.5 * 0.01 * 86.433868 * 0.05 * 0.05).epsilon(1e-6));
  // With the proven ends themselves (no slack) (9) holds with ≤ 0, nothing better.
  CHECK(composed_bound_upper(sys, kProven, kProven) == 0.0);
  CHECK(composed_bound_upper(sys, kUsed, kUsed) == 0.0);

  const Problem bound = bound_problem(sys, kUsed), vdot = decrease_problem(sys);
  std::vector<double> lo, hi;
  proofs::region_bounds(sys.region, lo, hi);
  std::mt19937 g(5);
  int in_d = 0;
  double worst_bound = -1e300, worst_vdot = -1e300;
  for (int n = 0; n < 3000; ++n) {
    std::vector<double> x(lo.size());
    for (std::size_t j = 0; j < lo.size(); ++j) x[j] = std::uniform_real_distribution<double>(lo[j], hi[j])(g);
    if (n % 3 == 0)  // q3 and q̇3 at their corner, e = 0: where (9) is tightest (proofs/README.md)
      for (int j : {2, 5}) x[j] = hi[j];
    if (n % 3 == 0)
      for (int j = 6; j < 9; ++j) x[j] = 0.0;
    const PointValue b = bound.point(x), v = vdot.point(x);
    REQUIRE(b.ok);
    REQUIRE(v.ok);
    if (!b.in_domain) continue;
    ++in_d;
    worst_bound = std::max(worst_bound, b.value);
    worst_vdot = std::max(worst_vdot, v.value);
  }
  CHECK(in_d > 500);
  CHECK(worst_bound <= upper);
  // The adequacy certificate's proven sup on the default study is −0.026 (proofs/README.md).
  CHECK(worst_vdot <= composed_decrease_upper(upper, -0.026));
}

TEST_CASE("composition: each premise broken alone is named", "[certify][composition]") {
  const study::Study base = study::default_study();
  {
    study::Study s = base;
    s.controller.law = control::Law::Printed;
    CHECK(names(bound_premises_unmet(campaign::proof_system(s), kUsed, kProven), "not the derived one"));
  }
  {
    study::Study s = base;
    s.region.fext_max = {1.0, 0.0, 0.0};
    CHECK(names(bound_premises_unmet(campaign::proof_system(s), kUsed, kProven), "f_ext"));
  }
  {
    study::Study s = base;
    s.region.parameter_deviation = 0.05;  // structured, but the mismatch force enters the drift as f_ext does
    const std::vector<std::string> unmet = bound_premises_unmet(campaign::proof_system(s), kUsed, kProven);
    CHECK(names(unmet, "mismatch force"));
    CHECK_FALSE(names(unmet, "structured form"));
  }
  {
    study::Study s = base;
    s.plant.params.g = 9.81;  // a plant that is not the nominal model up to the deviated parameters
    CHECK(names(bound_premises_unmet(campaign::proof_system(s), kUsed, kProven), "structured form"));
  }
  {
    study::Study s = base;
    s.proof.lambda_rate_with_control = false;
    CHECK(names(bound_premises_unmet(campaign::proof_system(s), kUsed, kProven), "lambda_rate_with_control"));
  }
  const proofs::ProofSystem sys = campaign::proof_system(base);
  for (int k = 0; k < 3; ++k) {
    proofs::Constants low = kUsed;
    (k == 0 ? low.mu : k == 1 ? low.beta1 : low.beta2) *= 0.98;  // below the proven end
    const std::vector<std::string> unmet = bound_premises_unmet(sys, low, kProven);
    REQUIRE(unmet.size() == 1);
    CHECK(names(unmet, k == 0 ? "mu =" : k == 1 ? "beta1 =" : "beta2 ="));
  }
}

TEST_CASE("composition: the default study's (9) and decrease are certified by it, the printed law's are not",
          "[certify][composition]") {
  CertifyConfig c;  // the default study's [certify] (β2 needs ~1500 boxes to its 5 % bracket)
  c.max_boxes = 4000;
  c.constant_slack = 0.01;
  c.threads = 2;
  {
    const proofs::ProofSystem sys = campaign::proof_system(study::default_study());
    const std::vector<Evidence> ev = certify_obligations(sys, c, {}, {}, {"C.O9.bound", "C.O10.decrease"});
    REQUIRE(ev.size() == 2);
    for (const Evidence& e : ev) {
      INFO(e.id);
      CHECK(e.verdict == Verdict::Pass);
      CHECK(e.strength == Strength::Certified);
      CHECK(figure(e, "composition") == 1.0);
      CHECK(figure(e, "attained") < figure(e, "proven_upper"));  // the cross-check's points lie below the bound
    }
    CHECK(figure(find(ev, "C.O10.decrease"), "proven_upper") < figure(find(ev, "C.O9.bound"), "proven_upper"));
  }
  {
    study::Study s = study::default_study();
    s.controller.law = control::Law::Printed;
    // A smaller budget: the composition's premises are decided on the root box (the printed law is not the
    // derived one), the constants need only finite upper ends for that, and (9)'s violation is found in 6
    // boxes. (C.O10.decrease may stop at the budget before it finds a point with dV/dt > 0: either way it is
    // not certified.)
    CertifyConfig small = c;
    small.max_boxes = 400;
    const std::vector<Evidence> ev =
        certify_obligations(campaign::proof_system(s), small, {}, {}, {"C.O9.bound", "C.O10.decrease"});
    for (const Evidence& e : ev) {
      INFO(e.id);
      CHECK(figure(e, "composition") == 0.0);
      CHECK_FALSE((e.strength == Strength::Certified && e.verdict == Verdict::Pass));
    }
    CHECK(find(ev, "C.O9.bound").verdict == Verdict::Fail);  // the 2 M λ∘ė term breaks (9) at a point
  }
}

TEST_CASE("composition: decrease falls back to branch-and-bound when (10) is not certified", "[certify][composition]") {
  study::Study s = study::default_study();
  s.controller.switching.K = {15.0, 300.0, 200.0};  // (10) fails at the largest s1 (test_certify_reduced)
  CertifyConfig c;
  c.max_boxes = 400;
  c.threads = 2;
  const std::vector<Evidence> ev =
      certify_obligations(campaign::proof_system(s), c, {}, {}, {"C.O10.adequacy", "C.O10.decrease"});
  const Evidence& d = find(ev, "C.O10.decrease");
  CHECK(find(ev, "C.O10.adequacy").verdict != Verdict::Pass);
  CHECK(figure(d, "composition") == 0.0);
  // At 400 boxes the constants do not close either, so C.O9.bound (resting on them) is not certified first.
  CHECK(d.notes.front().find("composition from (9) and (10) not applicable") != std::string::npos);
  CHECK(d.notes.front().find("is not certified") != std::string::npos);
  CHECK_FALSE((d.strength == Strength::Certified && d.verdict == Verdict::Pass));
}
