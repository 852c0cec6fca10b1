// Robust certificates: the sliding rate proven over configs/robust.toml's region, whose plant ranges
// over ×(1 ± 0.1) of the nominal m1, m2, m3, Iz and whose f_ext over ±[5, 10, 5], holds at sampled points of that
// region evaluated by the direct closed loop (forward dynamics of the deviated plant, dual numbers: none of the
// structured forms or the mismatch force); the same sampling with the deviation tripled (outside the certified
// scope) finds the bound exceeded, so the sampling can see a bound that does not hold. The corrected theorem
// (9'), (10') likewise: the force bound F, the sups of (9'), (10') and the composed decrease hold at sampled
// points of the direct loop; F is exceeded at 3 delta, and (9) without the force term at the certified scope.
#include <catch2/catch.hpp>

#include <cmath>

#include "campaign/study_systems.hpp"
#include "certify/certify.hpp"
#include "certify/evidence_names.hpp"
#include "certify/problems_reaching.hpp"
#include "certify/region_enclosure.hpp"
#include "certify/sliding_rate.hpp"
#include "common/rng.hpp"
#include "common/special_values.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::certify;

namespace {

study::Study robust_study() { return study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/robust.toml"); }

// The largest sign(s_i) ṡ_i over `points` random points of sys's region where |s_i| >= φ_i, per joint, by the
// direct closed loop in double.
Vec3<double> sampled_sup(const proofs::ProofSystem& sys, int points, std::uint64_t seed) {
  std::vector<double> lo, hi;
  proofs::region_bounds(sys.region, lo, hi);
  Rng rng(seed);
  Vec3<double> sup = Vec3<double>::Constant(-kInf);
  for (int k = 0; k < points; ++k) {
    std::vector<double> x(lo.size());
    for (std::size_t j = 0; j < x.size(); ++j) {
      // the extra corners: half the draws put f_ext and the deviations at their bounds, where the worst lies
      const bool corner = j >= static_cast<std::size_t>(proofs::block::fext.offset) && rng.uniform() < 0.5;
      x[j] = corner ? (rng.uniform() < 0.5 ? lo[j] : hi[j]) : rng.uniform(lo[j], hi[j]);
    }
    const proofs::ClosedLoopPoint<double> c = proofs::closed_loop(sys, proofs::unpack_point(x));
    REQUIRE(c.ok);
    for (int i = 0; i < 3; ++i)
      if (std::abs(c.u.s[i]) >= sys.controller.switching.phi[i])
        sup[i] = std::max(sup[i], (c.u.s[i] > 0 ? 1.0 : -1.0) * c.sdot_true[i]);
  }
  return sup;
}

// A random point of the region; half the draws put f_ext and the deviations at their bounds.
std::vector<double> robust_draw(const std::vector<double>& lo, const std::vector<double>& hi, Rng& rng) {
  std::vector<double> x(lo.size());
  for (std::size_t j = 0; j < x.size(); ++j) {
    const bool corner = j >= static_cast<std::size_t>(proofs::block::fext.offset) && rng.uniform() < 0.5;
    x[j] = corner ? (rng.uniform() < 0.5 ? lo[j] : hi[j]) : rng.uniform(lo[j], hi[j]);
  }
  return x;
}

// The force the switching term meets, from the direct loop alone (the deviated plant's forward dynamics): by
// eq. (1) with eq. (3), f_ext + w = M_p (q̈_d + a − q̈) + τ_sw, with no use of the mismatch lemma.
Vec3<double> robust_direct_force(const proofs::ClosedLoopPoint<double>& c) {
  const Vec3<double> acc = c.x.qdd_des + c.u.accel_offset - c.qdd;
  return Vec3<double>(c.M * acc + c.u.tau_switching);
}

const Evidence& robust_evidence(const std::vector<Evidence>& ev, const std::string& id) {
  for (const Evidence& e : ev)
    if (e.id == id) return e;
  FAIL("no evidence " << id);
  return ev.front();
}

}  // namespace

TEST_CASE("robust certificates: (9') and (10') on configs/robust.toml certify the decrease and hold where sampled",
          "[certify][robust]") {
  const study::Study st = robust_study();
  const proofs::ProofSystem sys = campaign::proof_system(st);
  CertifyConfig cfg = st.certify;
  cfg.threads = 2;
  // These ask for their premises too (the constants, (9), (10)); only they are returned.
  const std::vector<Evidence> ev =
      certify_obligations(sys, cfg, SearchedConstants{}, {},
                          {"C.O9.force", "C.O9.bound.robust", "C.O10.adequacy.robust", "C.O10.decrease"});
  REQUIRE(ev.size() == 4);
  const Evidence& dec = robust_evidence(ev, "C.O10.decrease");
  INFO(dec.notes.back());
  REQUIRE(dec.verdict == Verdict::Pass);
  REQUIRE(dec.strength == Strength::Certified);
  CHECK(dec.figures.at("composition.robust") == 1.0);
  const Evidence& force = robust_evidence(ev, "C.O9.force");
  const Evidence& bound = robust_evidence(ev, "C.O9.bound.robust");
  const Evidence& adequacy = robust_evidence(ev, "C.O10.adequacy.robust");
  for (const Evidence* e : {&force, &bound, &adequacy}) {
    INFO(e->id);
    CHECK(e->verdict == Verdict::Pass);
    CHECK(e->strength == Strength::Certified);
  }
  CHECK(bound.worst + adequacy.worst <= dec.worst);
  Vec3<double> F_proven, F_used;
  for (int i = 0; i < 3; ++i) {
    F_proven[i] = force.figures.at(joint_key("proven_upper", i));
    F_used[i] = bound.figures.at(joint_key("force", i));
    CHECK(F_used[i] >= F_proven[i]);
    CHECK(F_used[i] == adequacy.figures.at(joint_key("force", i)));
  }
  const proofs::Constants k{bound.figures.at("beta1"), bound.figures.at("beta2"), bound.figures.at("mu"), 0.0};

  // Sampled: the direct loop's force within F, (9') and (10') within their proven sups, dV/dt below the
  // decrease's, at points of D.
  std::vector<double> lo, hi;
  proofs::region_bounds(sys.region, lo, hi);
  const Vec3<double> phi = sys.controller.switching.phi;
  auto sample = [&](const proofs::ProofSystem& s, int points, std::uint64_t seed) {
    struct Worst {
      Vec3<double> force = Vec3<double>::Zero();
      double bound = -kInf, bound_without_force = -kInf, adequacy = -kInf, vdot = -kInf;
      int in_d = 0;
    } w;
    Rng rng(seed);
    for (int n = 0; n < points; ++n) {
      const proofs::ClosedLoopPoint<double> c = proofs::closed_loop(s, proofs::unpack_point(robust_draw(lo, hi, rng)));
      REQUIRE(c.ok);
      REQUIRE_FALSE(c.structured_vdot);  // double: the direct forward dynamics and dual numbers
      w.force = w.force.cwiseMax(robust_direct_force(c).cwiseAbs());
      if (!(c.u.s.cwiseAbs().array() >= phi.array()).any()) continue;
      ++w.in_d;
      w.bound = std::max(w.bound, proofs::vdot_minus_rhs_eq9_robust(s, k, F_used, c));
      w.bound_without_force = std::max(w.bound_without_force, proofs::vdot_minus_rhs_eq9(s, k, c));
      w.adequacy = std::max(w.adequacy, proofs::eq10_robust_gap(s, k, F_used, c));
      w.vdot = std::max(w.vdot, c.Vdot);
    }
    return w;
  };
  const auto in = sample(sys, 20000, 3501);
  REQUIRE(in.in_d > 1000);
  for (int i = 0; i < 3; ++i) {
    INFO("joint " << i + 1 << ": sampled |f| " << in.force[i] << " <= proven F " << F_proven[i]);
    CHECK(in.force[i] <= F_proven[i]);
    CHECK(in.force[i] >= 0.85 * F_proven[i]);  // and F is not loose: random points come within 15 %
  }
  CHECK(in.bound <= bound.worst);
  CHECK(in.adequacy <= adequacy.worst);
  CHECK(in.vdot <= dec.worst);
  // Negative controls: (9) without the force term is exceeded where (9') holds (C.O9.bound's certified FAIL),
  // and a plant 30 % off (3 delta) has a force beyond F on joint 1.
  CHECK(in.bound_without_force > 0.0);
  proofs::ProofSystem beyond = sys;
  beyond.region.parameter_deviation = 3.0 * sys.region.parameter_deviation;
  proofs::region_bounds(beyond.region, lo, hi);
  const auto out = sample(beyond, 20000, 3501);
  INFO("joint 1 at 3 delta: sampled |f| " << out.force[0] << " against the proven F " << F_proven[0]);
  CHECK(out.force[0] > F_proven[0]);
}

TEST_CASE("robust certificates: the proven sliding rate of a deviated, disturbed plant holds where sampled",
          "[certify][robust]") {
  const study::Study st = robust_study();
  const proofs::ProofSystem sys = campaign::proof_system(st);
  REQUIRE(structured_rate_applies(sys));
  REQUIRE_FALSE(plant_is_nominal(sys));
  REQUIRE(sys.region.parameter_deviation >= 0.1);
  REQUIRE(sys.region.fext_max.minCoeff() > 0);
  const Box box = region_box(sys.region);
  Budget b;
  b.max_boxes = 20000;
  b.threads = 2;
  Vec3<double> proven;
  for (int i = 0; i < 3; ++i) {
    const Result r = bracket_sup(sliding_rate_problem(sys, i, box, sys.controller.switching.phi[i], false), 0.05, b);
    INFO("joint " << i + 1 << ": proven " << r.upper << ", attained " << r.attained);
    REQUIRE(std::isfinite(r.upper));
    CHECK(r.upper < 0);  // R.reaching: η_i = −upper > 0 under the deviation and the disturbance
    proven[i] = r.upper;
  }
  const Vec3<double> sampled = sampled_sup(sys, 20000, 35);
  for (int i = 0; i < 3; ++i) {
    INFO("joint " << i + 1 << ": sampled " << sampled[i] << " <= proven " << proven[i]);
    CHECK(sampled[i] <= proven[i]);
  }
  // The negative control: a plant 30 % off (three times the certified deviation) breaks joint 1's bound.
  proofs::ProofSystem beyond = sys;
  beyond.region.parameter_deviation = 3.0 * sys.region.parameter_deviation;
  const Vec3<double> outside = sampled_sup(beyond, 20000, 35);
  INFO("joint 1 at 3 delta: sampled " << outside[0] << " against the proven " << proven[0]);
  CHECK(outside[0] > proven[0]);
}

TEST_CASE("C.O10.decrease FAILs at the search's counterexample where its branch-and-bound does not close",
          "[certify][robust]") {
  // The default study with a 30 % model error: dV/dt > 0 somewhere in the domain (joint 1's mismatch beats K1).
  study::Study st = study::default_study();
  st.region.parameter_deviation = 0.3;
  const proofs::ProofSystem sys = campaign::proof_system(st);
  std::vector<double> lo, hi, bad, good;
  proofs::region_bounds(sys.region, lo, hi);
  Rng rng(7);
  const Vec3<double> phi = sys.controller.switching.phi;
  for (int k = 0; k < 20000 && (bad.empty() || good.empty()); ++k) {
    std::vector<double> x(lo.size());
    for (std::size_t j = 0; j < x.size(); ++j) x[j] = rng.uniform(lo[j], hi[j]);
    const proofs::ClosedLoopPoint<double> c = proofs::closed_loop(sys, proofs::unpack_point(x));
    const bool in_d = (c.u.s.cwiseAbs().array() >= phi.array()).any();
    if (!c.ok || !in_d) continue;
    (c.Vdot >= 0 ? bad : good) = x;
  }
  REQUIRE_FALSE(bad.empty());
  REQUIRE_FALSE(good.empty());
  CertifyConfig small;
  small.max_boxes = 200;  // nothing closes: the decrease is INCONCLUSIVE by branch-and-bound alone
  small.threads = 2;
  auto decrease = [&](const std::vector<double>& point) {
    SearchedConstants searched;
    searched.decrease_point = point;
    const std::vector<Evidence> ev = certify_obligations(sys, small, searched, {}, {"C.O10.decrease"});
    REQUIRE(ev.size() == 1);
    return ev[0];
  };
  const Evidence none = decrease({});
  CHECK(none.verdict == Verdict::Inconclusive);
  const Evidence at_good = decrease(good);  // dV/dt < 0 there: decides nothing
  CHECK(at_good.verdict == Verdict::Inconclusive);
  const Evidence at_bad = decrease(bad);
  CHECK(at_bad.verdict == Verdict::Fail);
  CHECK(at_bad.strength == Strength::Searched);
  CHECK(at_bad.worst >= 0.0);
  CHECK(proofs::point_of_description(at_bad.counterexample) == bad);
}
