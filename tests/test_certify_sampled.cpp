// R.sampled (certify/sampled_data.hpp): the default study's sliding condition over B survives the 1 kHz hold
// with a positive margin and a largest Ts above 1 ms; a Ts past the largest is not certified; without a
// certified B nothing is attempted; with no hold the margin is η^B itself. The torque rate it bounds is the
// law's derivative along the motion: checked against a finite difference of the law in double.
#include <catch2/catch.hpp>

#include <random>

#include "campaign/study_systems.hpp"
#include "certify/sampled_data.hpp"
#include "proofs/closed_loop.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::certify;

namespace {

// The default study's certified set and its proven η over B (certify/REACHING.md).
TrajectorySets default_sets(const study::Study& s) {
  TrajectorySets t;
  t.set_certified = true;
  t.set = scaled_set(s.controller, largest_scale(s.controller, s.region));
  t.settling.eta = Vec3<double>(0.0789644, 7.83671, 8.00506);
  t.settling.phi = s.controller.switching.phi;
  return t;
}

}  // namespace

double figure(const Evidence& e, const std::string& name) {
  const auto it = e.figures.find(name);
  return it == e.figures.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

CertifyConfig config() {
  CertifyConfig c;
  c.threads = 2;
  return c;
}

// For the Ts the certificate must refuse: 100 boxes per rate bracket instead of 500. At the full budget it
// refuses them by far (5 ms: T / T_guess 1.03 after the second guess, margin.joint1 -0.48 against eta1 0.079;
// 10 ms: T / T_guess 1.86) and takes the same path at 100 boxes, whose bounds are a few % looser (1.06, -0.93;
// 1.92): these tests guard that path (the self-consistency check, the margins' sign, the verdict and its note);
// the bounds' tightness is the 1 kHz test's, at the full budget.
CertifyConfig refusal_config() {
  CertifyConfig c = config();
  c.max_boxes = 100;
  return c;
}

// R.sampled of the default study at a hold it must refuse: INCONCLUSIVE, never certified.
Evidence refused_hold(double hold) {
  const study::Study s = study::default_study();
  Evidence e = sampled_data_certificate(campaign::proof_system(s), refusal_config(), default_sets(s), hold, false);
  CHECK(e.verdict == Verdict::Inconclusive);
  CHECK_FALSE(e.strength == Strength::Certified);
  return e;
}

TEST_CASE("R.sampled: the default study survives the 1 kHz hold, and its bounds hold at points of B",
          "[certify][sampled]") {
  const study::Study s = study::default_study();
  const proofs::ProofSystem sys = campaign::proof_system(s);
  const TrajectorySets sets = default_sets(s);
  const Evidence e = sampled_data_certificate(sys, config(), sets, 1e-3, false);
  CHECK(e.verdict == Verdict::Pass);
  CHECK(e.strength == Strength::Certified);
  for (int i = 1; i <= 3; ++i) CHECK(figure(e, "margin.joint" + std::to_string(i)) > 0.0);
  CHECK(figure(e, "ts_max_checked") >= 1e-3);
  CHECK(figure(e, "ts_max_checked") <= figure(e, "ts_max_estimate"));

  // Independent of the enclosures: finite differences of the law (proofs::law_at) along the continuous motion
  // at random points of B's box stay below the proven sups of |τ̇| and |ṡ|.
  const Box box = set_box(s.controller, s.region, sets.set);
  std::mt19937 g(3);
  Vec3<double> taudot = Vec3<double>::Zero(), sdot = Vec3<double>::Zero();
  for (int n = 0; n < 4000; ++n) {
    std::vector<double> x(box.lo.size());
    for (std::size_t j = 0; j < x.size(); ++j) x[j] = std::uniform_real_distribution<double>(box.lo[j], box.hi[j])(g);
    const proofs::RegionPoint<double> p = proofs::unpack_point(x);
    const proofs::ClosedLoopPoint<double> c = proofs::closed_loop(sys, p);
    REQUIRE(c.ok);
    const double h = 1e-7;
    proofs::RegionPoint<double> p2 = p;
    p2.q = p.q + h * p.qd;
    p2.qd = p.qd + h * c.qdd;
    p2.e = p.e + h * p.ed;
    p2.ed = p.ed + h * c.edd;  // q_d = q + e moves with q̇ + ė, q̇_d with q̈_d (held: zero jerk)
    const control::ControlOutput<double> u1 = proofs::law_at(sys, p), u2 = proofs::law_at(sys, p2);
    taudot = taudot.cwiseMax(((u2.tau - u1.tau) / h).cwiseAbs());
    sdot = sdot.cwiseMax(((u2.s - u1.s) / h).cwiseAbs());
  }
  for (int i = 0; i < 3; ++i) {
    INFO("joint " << i + 1);
    CHECK(taudot[i] <= figure(e, "taudot_max.joint" + std::to_string(i + 1)));
    CHECK(sdot[i] <= figure(e, "sdot_max.joint" + std::to_string(i + 1)));
    CHECK(taudot[i] > 0.2 * figure(e, "taudot_max.joint" + std::to_string(i + 1)));  // and the bound is not vacuous
  }
}

TEST_CASE("R.sampled: a sample time past the largest is not certified", "[certify][sampled]") {
  const Evidence e = refused_hold(5e-3);
  CHECK(figure(e, "margin.joint1") < 0.0);  // joint 1: the smallest eta (K1 / M11) meets the largest hold term
}

TEST_CASE("R.sampled: nothing without a certified B, the margin is eta itself without a hold", "[certify][sampled]") {
  const study::Study s = study::default_study();
  TrajectorySets none = default_sets(s);
  none.set_certified = false;
  const Evidence e = sampled_data_certificate(campaign::proof_system(s), config(), none, 1e-3, false);
  CHECK(e.verdict == Verdict::Inconclusive);
  CHECK_THAT(e.notes.front(), Catch::Contains("not attempted"));
  const Evidence c = sampled_data_certificate(campaign::proof_system(s), config(), default_sets(s), 1e-3, true);
  CHECK(c.verdict == Verdict::Pass);
  CHECK(c.strength == Strength::Certified);
  CHECK(c.worst == Approx(0.0789644));
  study::Study printed = s;
  printed.controller.law = control::Law::Printed;
  CHECK(sampled_data_certificate(campaign::proof_system(printed), config(), default_sets(s), 1e-3, false).verdict ==
        Verdict::Inconclusive);
}

TEST_CASE("R.sampled: a hold too large for its own bound is INCONCLUSIVE and says by how much", "[certify][sampled]") {
  const Evidence e = refused_hold(1e-2);
  CHECK(e.worst > 1.0);  // proven sup |taudot| over the hold size it assumed
  bool said = false;
  for (const std::string& n : e.notes) said = said || n.find("not self-consistent") != std::string::npos;
  CHECK(said);
}
