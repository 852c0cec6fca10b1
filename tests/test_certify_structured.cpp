// The structured closed loop of the enclosures (proofs/structured_loop.hpp): in double, at random points of
// the region, its ë, q̈ and V̇ agree with the direct closed loop (forward dynamics, dual numbers) to 1e-10
// relative; the cross-check catches a wrong structure (the printed law forced through the derived form, a
// deviated plant without its mismatch force or with its sign flipped); and the enclosure path takes the structured
// form exactly where the data allow it. Slotine-Li (a registered law with feedback beyond eq. 3) likewise.
#include <catch2/catch.hpp>

#include <random>

#include "campaign/study_systems.hpp"
#include "certify/region_enclosure.hpp"
#include "control/laws/slotine_li.hpp"
#include "proofs/paper_terms.hpp"
#include "study/load.hpp"

using namespace afsmc;

namespace {

std::vector<std::vector<double>> random_points(const proofs::Region& r, int n, unsigned seed) {
  std::vector<double> lo, hi;
  proofs::region_bounds(r, lo, hi);
  std::mt19937 g(seed);
  std::vector<std::vector<double>> pts;
  for (int k = 0; k < n; ++k) {
    std::vector<double> x(lo.size());
    for (std::size_t j = 0; j < lo.size(); ++j) x[j] = std::uniform_real_distribution<double>(lo[j], hi[j])(g);
    pts.push_back(x);
  }
  return pts;
}

// The structured ë and V̇ at a point of the direct closed loop c, for the law output u (normally c.u).
struct Structured {
  Vec3<double> edd;
  double vdot = 0.0;
};
Structured structured_at(const proofs::ProofSystem& sys, const proofs::ClosedLoopPoint<double>& c,
                         const control::ControlOutput<double>& u, double mismatch_sign = 1.0) {
  Structured r;
  // f_ext, + the mismatch force of a deviated plant (mismatch_sign -1: the negative control's flipped sign)
  const std::optional<Vec3<double>> f = proofs::structured_disturbance(
      sys.plant, control::nominal_model(sys.controller), c.x, u.offset_sign, u.accel_offset);
  REQUIRE(f);
  const Vec3<double> force = c.x.fext + mismatch_sign * (*f - c.x.fext);
  r.edd = proofs::structured_edd(u, c.M, force);
  const bool fuzzy = sys.controller.kind == control::ControllerKind::Afsmc;
  const Vec3<double> rate = fuzzy ? control::fuzzy_lambda_rate(sys.controller.fuzzy, c.x.e, c.x.ed, r.edd)
                                  : Vec3<double>(Vec3<double>::Zero());
  r.vdot = proofs::structured_drift(u, c.M, c.Mdot, rate, force) -
           proofs::switching_power_of(sys.controller.switching, u.s, c.sw);
  return r;
}

// The largest relative disagreement over the points: |ë − ë_s| and |V̇ − V̇_s| against the sizes of the
// terms the direct computation cancels (M q̈_d, M λ∘ė, τ), which bound its own rounding.
double disagreement(const proofs::ProofSystem& sys, const std::vector<std::vector<double>>& pts,
                    const std::function<void(control::ControlOutput<double>&)>& tamper = {},
                    double mismatch_sign = 1.0) {
  double worst = 0.0;
  for (const auto& x : pts) {
    const proofs::ClosedLoopPoint<double> c = proofs::closed_loop(sys, proofs::unpack_point(x));
    REQUIRE(c.ok);
    control::ControlOutput<double> u = c.u;
    if (tamper) tamper(u);
    const Structured s = structured_at(sys, c, u, mismatch_sign);
    const double acc = 1.0 + c.qdd.cwiseAbs().maxCoeff() + c.x.qdd_des.cwiseAbs().maxCoeff() +
                       c.u.lambda.cwiseProduct(c.x.ed).cwiseAbs().maxCoeff();
    const double pow = 1.0 + c.u.s.norm() * c.M.cwiseAbs().maxCoeff() * acc + c.u.tau.cwiseAbs().maxCoeff();
    worst = std::max(worst, (c.edd - s.edd).cwiseAbs().maxCoeff() / acc);
    worst = std::max(worst, std::abs(c.Vdot - s.vdot) / pow);
    const Vec3<double> qdd_s = c.x.qdd_des - s.edd;
    worst = std::max(worst, (c.qdd - qdd_s).cwiseAbs().maxCoeff() / acc);
  }
  return worst;
}

study::Study structured_study() { return study::default_study(); }

}  // namespace

TEST_CASE("structured closed loop: agrees with the direct one in double at random points", "[certify][closed_loop]") {
  study::Study st = structured_study();
  st.region.fext_max = Vec3<double>(5.0, 10.0, 5.0);  // f enters both forms
  SECTION("derived law, sat") {
    CHECK(disagreement(campaign::proof_system(st), random_points(st.region, 200, 1)) < 1e-10);
  }
  SECTION("printed law (sigma = -1): the same structure with the other sign") {
    st.controller.law = control::Law::Printed;
    CHECK(disagreement(campaign::proof_system(st), random_points(st.region, 200, 2)) < 1e-10);
  }
  SECTION("a plant 20 % off the nominal in m1, m2, m3, Iz: the mismatch force joins f_ext") {
    st.region.parameter_deviation = 0.2;
    CHECK(disagreement(campaign::proof_system(st), random_points(st.region, 200, 8)) < 1e-10);
    st.plant.params.m3 *= 1.05;  // and a plant whose own m3 differs from the nominal's
    st.plant.params.Iz *= 0.9;
    CHECK(disagreement(campaign::proof_system(st), random_points(st.region, 200, 9)) < 1e-10);
    st.controller.law = control::Law::Printed;
    CHECK(disagreement(campaign::proof_system(st), random_points(st.region, 100, 10)) < 1e-10);
  }
  SECTION("a law with more feedback (Slotine-Li: C s + K_D s beyond K sw(s)), nominal and deviated plants") {
    st.controller.kind = control::kind_of<control::SlotineLi>();
    CHECK(disagreement(campaign::proof_system(st), random_points(st.region, 200, 12)) < 1e-10);
    st.region.parameter_deviation = 0.2;
    CHECK(disagreement(campaign::proof_system(st), random_points(st.region, 200, 13)) < 1e-10);
  }
  SECTION("sign and tanh switching, constant lambda") {
    st.controller.switching.kind = control::Switching::Tanh;
    CHECK(disagreement(campaign::proof_system(st), random_points(st.region, 100, 3)) < 1e-10);
    st.controller.kind = control::ControllerKind::Smc;
    st.controller.switching.kind = control::Switching::Sign;
    CHECK(disagreement(campaign::proof_system(st), random_points(st.region, 100, 4)) < 1e-10);
  }
}

TEST_CASE("structured closed loop: the cross-check fails when the structure is wrong", "[certify][closed_loop]") {
  study::Study st = structured_study();
  SECTION("the printed law forced through the derived law's form (a = +lambda ed)") {
    st.controller.law = control::Law::Printed;
    const double d = disagreement(campaign::proof_system(st), random_points(st.region, 50, 5),
                                  [](control::ControlOutput<double>& u) {
                                    u.offset_sign = 1.0;
                                    u.accel_offset = u.lambda.cwiseProduct(u.ed);
                                  });
    CHECK(d > 1e-3);
  }
  SECTION("Slotine-Li with its coupling C s or its damping K_D s left out of the structure") {
    st.controller.kind = control::kind_of<control::SlotineLi>();
    const proofs::ProofSystem sys = campaign::proof_system(st);
    const std::vector<std::vector<double>> pts = random_points(st.region, 50, 14);
    CHECK(disagreement(sys, pts, [](control::ControlOutput<double>& u) { u.coupling.setZero(); }) > 1e-3);
    CHECK(disagreement(sys, pts, [](control::ControlOutput<double>& u) { u.damping.setZero(); }) > 1e-3);
    CHECK(disagreement(sys, pts) < 1e-10);
  }
  SECTION("a deviated plant taken as the nominal one, or its mismatch force with the sign flipped") {
    st.region.parameter_deviation = 0.2;
    const proofs::ProofSystem sys = campaign::proof_system(st);
    std::vector<std::vector<double>> pts = random_points(st.region, 50, 6);
    CHECK(disagreement(sys, pts, {}, 0.0) > 1e-3);   // w left out
    CHECK(disagreement(sys, pts, {}, -1.0) > 1e-3);  // f_ext − w for f_ext + w
    CHECK(disagreement(sys, pts) < 1e-10);           // the control: w itself
    const auto x = proofs::unpack_point(pts.front());
    CHECK_FALSE(proofs::plant_is_nominal(sys.plant, control::nominal_model(sys.controller), x.dev));
  }
  SECTION("a plant that differs from the nominal beyond the deviated parameters has no structured form") {
    for (int k = 0; k < 2; ++k) {
      study::Study d = st;
      if (k == 0) d.plant.params.g = 9.81;
      else d.plant.params.viscous[1] = 0.5;
      const proofs::ProofSystem sys = campaign::proof_system(d);
      const auto x = proofs::unpack_point(random_points(d.region, 1, 11).front());
      const control::ControlOutput<double> u = proofs::law_at(sys, x);
      CHECK_FALSE(proofs::structured_disturbance(sys.plant, control::nominal_model(sys.controller), x, u.offset_sign,
                                                 u.accel_offset));
    }
  }
}

namespace {

// The flags of the enclosure path at the root box.
proofs::ClosedLoopPoint<certify::Grad> enclosed(const proofs::ProofSystem& sys) {
  const certify::Box box = certify::region_box(sys.region);
  proofs::ClosedLoopPoint<certify::Grad> out;
  certify::enclose_outputs<1>(box, [&](const auto& x, auto& o) {
    out = proofs::closed_loop(sys, proofs::unpack_point(x));
    o[0] = out.Vdot;
    return true;
  });
  return out;
}

}  // namespace

TEST_CASE("structured closed loop: the enclosure path takes it exactly where the data allow",
          "[certify][closed_loop]") {
  study::Study st = structured_study();
  {
    const auto c = enclosed(campaign::proof_system(st));
    CHECK(c.structured_qdd);
    CHECK(c.structured_vdot);  // the consistent M is diagonal: M − Mᵀ = 0 exactly
  }
  {
    study::Study d = st;  // a deviated plant: the mismatch force joins f_ext
    d.region.parameter_deviation = 0.1;
    const auto c = enclosed(campaign::proof_system(d));
    CHECK(c.structured_qdd);
    CHECK(c.structured_vdot);
    CHECK_FALSE(proofs::exactly_zero(c.disturbance[0]));  // f_ext = 0, w is not
  }
  {
    study::Study d = st;
    d.plant.params.m3 *= 1.0 + 1e-12;  // a deviated parameter's double differs: structured, w ≠ 0
    const auto c = enclosed(campaign::proof_system(d));
    CHECK(c.structured_qdd);
    CHECK_FALSE(proofs::exactly_zero(c.disturbance[2]));
    d.plant.params.g *= 1.0 + 1e-12;  // g differs: not
    CHECK_FALSE(enclosed(campaign::proof_system(d)).structured_qdd);
  }
  {
    const auto c = enclosed(campaign::proof_system(st));  // the nominal plant without f_ext: exactly no disturbance
    for (int i = 0; i < 3; ++i) CHECK(proofs::exactly_zero(c.disturbance[i]));
  }
  {
    study::Study d = st;
    d.controller.kind = control::ControllerKind::Ctc;
    CHECK_FALSE(enclosed(campaign::proof_system(d)).structured_qdd);
  }
  {
    study::Study d = st;  // Slotine-Li declares the same structure with more feedback
    d.controller.kind = control::kind_of<control::SlotineLi>();
    const auto c = enclosed(campaign::proof_system(d));
    CHECK(c.structured_qdd);
    CHECK(c.structured_vdot);
  }
  {
    study::Study d = st;  // the printed eq. (2) as plant and nominal: the form holds, M is not symmetric
    d.plant.variant = model::Variant::Printed;
    d.controller.nominal_variant = model::Variant::Printed;
    const auto c = enclosed(campaign::proof_system(d));
    CHECK(c.structured_qdd);
    CHECK_FALSE(c.structured_vdot);
  }
  {
    // double never takes it
    const proofs::ProofSystem sys = campaign::proof_system(st);
    const auto c = proofs::closed_loop(sys, proofs::unpack_point(random_points(st.region, 1, 7).front()));
    CHECK_FALSE(c.structured_qdd);
  }
}
