// R.gain_search (certify/gain_search.hpp): the set B* contains the Section 4 initial state, the search finds
// gains whose B* is certified invariant, and the certificate fails below them; the enclosure changes it rests
// on (λ's partials through the saturation, the factored ṡ, the kink cuts, r² ≥ 0) enclose the double values.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <cmath>

#include "campaign/study_systems.hpp"
#include "certify/gain_search.hpp"
#include "certify/problems_reaching.hpp"
#include "certify/region_enclosure.hpp"
#include "certify/sliding_rate.hpp"
#include "control/compute_control.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::certify;

namespace {

CertifyConfig gain_budget(long boxes = 20000) {
  CertifyConfig c;
  c.max_boxes = boxes;
  c.threads = 2;
  return c;
}
const sim::Scenario& constant_scenario(const study::Study& s) { return study::find_scenario(s, "constant"); }

}  // namespace

TEST_CASE("B* contains the Section 4 initial state and its e-faces have the margin sigma < lambda_lo eps",
          "[certify][gain_search]") {
  const study::Study s = study::default_study();
  const sim::Scenario& sc = constant_scenario(s);
  const Vec3<double> e0 = sc.trajectory.target - sc.q0;
  const TrajectorySet b = containing_set(s.controller, e0, -sc.qd0, 1.05);
  const Vec3<double> s0 = control::sliding_surface(e0, Vec3<double>(-sc.qd0),
                                                   control::controller_lambda(s.controller, e0, Vec3<double>(-sc.qd0)));
  CHECK(b.contains(e0, s0));
  CHECK_FALSE(b.contains(e0, 1.1 * s0));  // sigma's margin is 5 %, not more
  const LambdaRange lr = lambda_range(s.controller);
  for (int i = 0; i < 3; ++i) CHECK(b.sigma[i] < lr.lo[i] * b.epsilon[i]);
}

namespace {
// The search, then the checks that it cannot pass vacuously: at the study's K the faces fail, below each K_i
// found B* is not certified, at the K found it is.
void check_search(const proofs::ProofSystem& sys, const Vec3<double>& target, const Vec3<double>& q0,
                  const GainSearchOptions& o) {
  const GainSearch g = search_gains(sys, gain_budget(), target, q0, Vec3<double>::Zero(), Vec3<double>::Zero(), o);
  REQUIRE(g.found);
  CHECK(g.evidence.verdict == Verdict::Pass);
  CHECK(g.evidence.strength == Strength::Certified);
  CHECK(g.uniform_found);
  CHECK(std::isfinite(g.settling.bound));
  CHECK(g.settling.bound > 0);
  CertifyConfig c = gain_budget();
  c.max_boxes = o.max_boxes;
  proofs::ProofSystem at = sys;
  at.region = g.region;
  const Evidence study_k = invariance_certificate(at, c, g.set);
  CHECK(study_k.verdict == Verdict::Fail);
  int joints_below = 0;  // joints with a K below the one found whose B* is not certified
  for (int i = 0; i < 3; ++i) {
    const double below = g.evidence.figures.at("K_not_certified.joint" + std::to_string(i + 1));
    if (below <= 0) continue;
    ++joints_below;
    INFO("joint " << i + 1 << " K below " << below);
    Vec3<double> K = g.gains;
    K[i] = below;
    at.controller.switching.K = K;
    const Evidence e = invariance_certificate(at, c, g.set);
    CHECK_FALSE((e.verdict == Verdict::Pass && e.strength == Strength::Certified));
  }
  CHECK(joints_below > 0);
  at.controller.switching.K = g.gains;
  const Evidence found = invariance_certificate(at, c, g.set);
  CHECK(found.verdict == Verdict::Pass);
  CHECK(found.strength == Strength::Certified);
}
}  // namespace

TEST_CASE("the gain search certifies B* at the K it finds and not below it (initial error 0.035)",
          "[certify][gain_search]") {
  const study::Study s = study::default_study();
  const Vec3<double> target = constant_scenario(s).trajectory.target;
  GainSearchOptions o;
  o.bisection_steps = 2;
  o.max_boxes = 20000;
  check_search(campaign::proof_system(s), target, target - Vec3<double>::Constant(0.035), o);
}

// The Section 4 initial state: about 80 s on 2 cores (certify/REACHING.md has the figures).
TEST_CASE("the gain search reaches the Section 4 initial state", "[certify][gain_search][long]") {
  const study::Study s = study::default_study();
  const sim::Scenario& sc = constant_scenario(s);
  check_search(campaign::proof_system(s), sc.trajectory.target, sc.q0, GainSearchOptions{});
}

TEST_CASE("a cap below the needed gains leaves R.gain_search INCONCLUSIVE with the blocking term named",
          "[certify][gain_search]") {
  const study::Study s = study::default_study();
  const sim::Scenario& sc = constant_scenario(s);
  GainSearchOptions o;
  o.cap = 2;
  o.bisection_steps = 0;
  const GainSearch g = search_gains(campaign::proof_system(s), gain_budget(4000), sc.trajectory.target, sc.q0, sc.qd0,
                                    Vec3<double>::Zero(), o);
  CHECK_FALSE(g.found);
  CHECK(g.evidence.verdict == Verdict::Inconclusive);
  bool named = false;
  for (const auto& n : g.evidence.notes) named = named || n.find("not certified up to K_") != std::string::npos;
  CHECK(named);
  CHECK(g.evidence.figures.count("largest_fraction_at_cap.joint1") == 1);
}

TEST_CASE("lambda's partials through the saturation equal the seeded derivative in double", "[certify][gain_search]") {
  const study::Study s = study::default_study();
  const control::FuzzyConfig& f = s.controller.fuzzy;
  rc::prop("partials", [&] {
    const auto draw = [] { return *rc::gen::inRange(-4000, 4000) / 1000.0; };
    const Vec3<double> e{draw(), draw(), draw()}, ed{draw(), draw(), draw()}, edd{draw(), draw(), draw()};
    const control::LambdaPartials<double> p = control::fuzzy_lambda_partials(f, e, ed);
    const Vec3<double> rate = control::fuzzy_lambda_rate(f, e, ed, edd);
    for (int i = 0; i < 3; ++i)
      RC_ASSERT(std::abs(p.de[i] * ed[i] + p.ded[i] * edd[i] - rate[i]) <= 1e-12 * (1 + std::abs(rate[i])));
  });
}

TEST_CASE("the sliding rate's enclosure contains its double values on boxes of B*, across lambda's kinks",
          "[certify][gain_search]") {
  const study::Study s = study::default_study();
  const sim::Scenario& sc = constant_scenario(s);
  proofs::ProofSystem sys = campaign::proof_system(s);
  const Vec3<double> e0 = sc.trajectory.target - sc.q0;
  const TrajectorySet b = containing_set(s.controller, e0, Vec3<double>::Zero(), 1.05);
  sys.region.q_lo = sc.trajectory.target - b.epsilon;
  sys.region.q_hi = sc.trajectory.target + b.epsilon;
  sys.region.qd_max = error_rate_bound(s.controller, b);
  sys.region.qdd_des_max.setZero();
  sys.controller.switching.K = 100.0 * s.controller.switching.K;
  const Box whole = set_box(sys.controller, sys.region, b);
  rc::prop("containment", [&] {
    const int joint = *rc::gen::inRange(0, 3);
    Box box = whole;
    std::vector<double> x = whole.centre();
    for (int k : {2, 6 + joint, 9 + joint}) {  // q3, e_joint, ė_joint
      const double u = *rc::gen::inRange(0, 1000001) / 1e6, w = *rc::gen::inRange(1, 1001) / 1e4;
      const double c = whole.lo[k] + u * (whole.hi[k] - whole.lo[k]);
      box.lo[k] = std::max(whole.lo[k], c - w);
      box.hi[k] = std::min(whole.hi[k], c + w);
      x[k] = box.lo[k] + (*rc::gen::inRange(0, 1001) / 1000.0) * (box.hi[k] - box.lo[k]);
    }
    if (*rc::gen::inRange(0, 4) == 0) {  // a box that reaches a saturation edge of ė_joint (|ė| = 2)
      const int k = 9 + joint;
      const double edge = (*rc::gen::inRange(0, 2) == 0 ? -1.0 : 1.0) * s.controller.fuzzy.ed_universe[joint];
      box.lo[k] = edge - 0.01;
      box.hi[k] = edge + 0.01;
      x[k] = edge + (*rc::gen::inRange(-100, 101) / 10000.0);
    }
    const Problem p = sliding_rate_problem(sys, joint, box, b.sigma[joint], false);
    const BoxEnclosure en = p.enclose(box);
    RC_PRE(en.ok);
    const SlidingRate<double> r = sliding_rate(sys, proofs::unpack_point(x));
    const double v = (r.s[joint] > 0 ? 1.0 : (r.s[joint] < 0 ? -1.0 : 0.0)) * r.sdot[joint];
    RC_PRE(r.s[joint] != 0.0);
    RC_ASSERT(en.value.lower() <= v + 1e-9 * (1 + std::abs(v)));
    RC_ASSERT(v - 1e-9 * (1 + std::abs(v)) <= en.value.upper());
  });
}

TEST_CASE("the Lagrangian M11 enclosure stays positive where q3 + c3 straddles 0", "[certify][gain_search]") {
  const study::Study s = study::default_study();
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  const Mat3<Interval> M = plant.cast<Interval>().M(Vec3<Interval>(Interval(0.0), Interval(0.0), Interval(-5.0, 11.0)));
  CHECK(M(0, 0).lower() >= s.plant.params.Iz * (1 - 1e-12));  // outward rounding may take an ulp
  CHECK(M(0, 0).upper() >= s.plant.params.Iz + s.plant.params.m3 * 121.0);
  proofs::Region r = s.region;
  r.q_lo[2] = -5.0;
  r.q_hi[2] = 11.0;
  const Enclosures<1> e = enclose_outputs<1>(region_box(r), [&](const auto& x, auto& o) {
    using T = std::decay_t<decltype(x[0])>;
    o[0] = plant.cast<T>().M(proofs::unpack_point(x).q)(0, 0);
    return true;
  });
  REQUIRE(e.ok);
  CHECK(e.value[0].lower() > 0);
  CHECK(e.value[0].upper() >= s.plant.params.Iz + s.plant.params.m3 * 121.0);
}

TEST_CASE("R.gain_search is not attempted without a boundary-layer sliding mode controller", "[certify][gain_search]") {
  for (const bool ctc : {true, false}) {
    study::Study s = study::default_study();
    if (ctc) s.controller.kind = control::ControllerKind::Ctc;
    else s.controller.switching.kind = control::Switching::Sign;
    const sim::Scenario& sc = constant_scenario(s);
    const GainSearch g = search_gains(campaign::proof_system(s), gain_budget(), sc.trajectory.target, sc.q0, sc.qd0,
                                      Vec3<double>::Zero());
    CHECK_FALSE(g.found);
    CHECK(g.evidence.verdict == Verdict::Inconclusive);
    CHECK(g.evidence.worst_label == "not applicable");
    CHECK(g.evidence.figures.count("K.joint1") == 0);
  }
}
