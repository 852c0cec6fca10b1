#pragma once
// s and ṡ along the closed loop at one point of the region, on any scalar, for the trajectory
// certificates (certify/reaching.hpp). Two forms, the same function of the point:
//   structured (plant ≡ the controller's nominal model up to the deviated parameters, derived law):
//     ë = −λ∘ė − M⁻¹(K∘sw(s) − f)   (eq. (1) with the derived law (3); DERIVATION.md steps 3-4)
//     ṡ = ë + λ̇∘e + λ∘ė = −M⁻¹(K∘sw(s) − f) + λ̇∘e   (eq. 7), λ̇ from fuzzy_lambda_rate with this ë;
//     f = f_ext, + the mismatch force w of proofs/structured_loop.hpp for a deviated plant (M the plant's);
//   generic (any other case): proofs::closed_loop's sdot_true (dual numbers through the forward dynamics).
// Why the structured form: the generic one forms M⁻¹(M q̈_d + …) and λ∘ė − λ∘ė, whose cancellations an
// interval enclosure loses (proofs/README, "Certified enclosures"); here they are cancelled algebraically
// before enclosing. tests/test_certify_reaching.cpp checks that both forms agree in double.
#include "control/compute_control.hpp"
#include "control/switching.hpp"
#include "proofs/closed_loop.hpp"
#include "proofs/structured_loop.hpp"

namespace afsmc::certify {

template <class T>
struct SlidingRate {
  bool ok = false;  // M(q) could be inverted (structured) / the plant accepted M (generic)
  Vec3<T> s, sdot, lambda;
  Vec3<T> edd;  // ë along the motion
};

using proofs::inverse_mass;
using proofs::solve_mass;

// The plant is the controller's nominal model: the same variant and parameters, no deviation.
inline bool plant_is_nominal(const proofs::ProofSystem& sys) {
  return sys.plant.variant() == sys.controller.nominal_variant && sys.plant.parameters() == sys.controller.nominal &&
         sys.region.parameter_deviation == 0.0;
}

// Whether the structured form is the closed loop: a plant that is the nominal model up to the deviated
// parameters (proofs/structured_loop.hpp: their mismatch force joins f_ext), derived law, a sliding mode
// controller.
inline bool structured_rate_applies(const proofs::ProofSystem& sys) {
  const control::ControllerConfig& c = sys.controller;
  return control::is_eq3_law(c.kind) && c.law == control::Law::Derived && sys.config.lambda_rate_with_control &&
         proofs::structured_plant(sys.plant, control::nominal_model(c));
}

template <class T>
SlidingRate<T> sliding_rate(const proofs::ProofSystem& sys, const proofs::RegionPoint<T>& x) {
  SlidingRate<T> r;
  if (!structured_rate_applies(sys)) {
    const proofs::ClosedLoopPoint<T> c = proofs::closed_loop(sys, x);
    r.ok = c.ok;
    r.s = c.u.s;
    r.sdot = c.sdot_true;
    r.lambda = c.u.lambda;
    r.edd = c.edd;
    return r;
  }
  const control::ControllerConfig& cfg = sys.controller;
  r.lambda = control::controller_lambda(cfg, x.e, x.ed);
  r.s = control::sliding_surface(x.e, x.ed, r.lambda);
  const model::Model<double> nominal = control::nominal_model(cfg);
  // f_ext, + the mismatch force w of a deviated plant (a = λ∘ė: the derived law)
  const std::optional<Vec3<T>> force =
      proofs::structured_disturbance(sys.plant, nominal, x, 1.0, Vec3<T>(r.lambda.cwiseProduct(x.ed)));
  if (!force) return r;  // structured_rate_applies says it exists
  const model::Model<T> plant = proofs::plant_is_nominal(sys.plant, nominal, x.dev)
                                    ? sys.plant.template cast<T>()
                                    : proofs::deviated_plant(sys.plant, x.dev);
  const Mat3<T> M = plant.M(x.q);
  // M⁻¹(K∘sw(s) − (f_ext + w))
  const Vec3<T> accel = proofs::structured_accel(M, control::switching_term(cfg.switching, r.s), *force);
  Vec3<T>& edd = r.edd;
  for (int i = 0; i < 3; ++i) edd[i] = T(-(r.lambda[i] * x.ed[i]) - accel[i]);
  r.ok = true;
  if (cfg.kind != control::ControllerKind::Afsmc) {
    for (int i = 0; i < 3; ++i) r.sdot[i] = T(-accel[i]);
    return r;
  }
  if constexpr (is_enclosure_v<T>) {
    // The same ṡ with ë = −λ∘ė − a (a = M⁻¹(K∘sw(s) − f_ext)) substituted into λ̇ = ∂λ/∂e ė + ∂λ/∂ė ë:
    //   ṡ_i = e_i ė_i (∂λ_i/∂e_i − ∂λ_i/∂ė_i λ_i) − a_i (1 + e_i ∂λ_i/∂ė_i),
    // so a_i enters once; summed as λ̇_i e_i − a_i, interval arithmetic cannot cancel its two appearances
    // (measured on the Section 4 search of certify/gain_search.hpp: 837 000 boxes instead of 1 071 000,
    // the same gains found).
    const control::LambdaPartials<T> p = control::fuzzy_lambda_partials(cfg.fuzzy, x.e, x.ed);
    for (int i = 0; i < 3; ++i)
      r.sdot[i] = T(x.e[i] * x.ed[i] * (p.de[i] - p.ded[i] * r.lambda[i]) - accel[i] * (T(1.0) + x.e[i] * p.ded[i]));
  } else {
    const Vec3<T> rate = control::fuzzy_lambda_rate(cfg.fuzzy, x.e, x.ed, edd);
    for (int i = 0; i < 3; ++i) r.sdot[i] = T(rate[i] * x.e[i] - accel[i]);  // eq. (7) after the cancellation
  }
  return r;
}

}  // namespace afsmc::certify
