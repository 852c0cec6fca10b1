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

// M proven diagonal on the box: every off-diagonal entry exactly 0 (as the Lagrangian model's are).
template <class T>
bool proven_diagonal(const Mat3<T>& M) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j && !proofs::exactly_zero(M(i, j))) return false;
  return true;
}

// M⁻¹v. Where M is proven diagonal, dividing by M_ii keeps each joint's own inertia only: the cofactor
// inverse would carry M11(q3) into joints 2 and 3 through det M (measured: η2, η3 proven 4.3 of 8.2 attained).
template <class T>
Vec3<T> solve_mass(const Mat3<T>& M, const Vec3<T>& v) {
  if (!proven_diagonal(M)) return M.inverse() * v;
  Vec3<T> r;
  for (int i = 0; i < 3; ++i) r[i] = T(v[i] / M(i, i));
  return r;
}

// M⁻¹, diagonal-aware as solve_mass.
template <class T>
Mat3<T> inverse_mass(const Mat3<T>& M) {
  if (!proven_diagonal(M)) return M.inverse();
  Mat3<T> r = Mat3<T>::Constant(T(0.0));
  for (int i = 0; i < 3; ++i) r(i, i) = T(T(1.0) / M(i, i));
  return r;
}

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
  return control::is_eq3_law(c.kind) && c.law == control::Law::Derived && sys.plant.variant() == c.nominal_variant &&
         model::differs_only_in_deviated(sys.plant.parameters(), c.nominal) && sys.config.lambda_rate_with_control;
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
  const bool nominal = plant_is_nominal(sys);
  const model::Model<T> plant = nominal ? sys.plant.template cast<T>() : proofs::deviated_plant(sys.plant, x.dev);
  const Mat3<T> M = plant.M(x.q);
  Vec3<T> force = x.fext;  // f_ext, + the mismatch force w of a deviated plant (a = λ∘ė: the derived law)
  if (!nominal) {
    const std::optional<model::Model<T>> delta = proofs::mismatch_model(sys.plant, control::nominal_model(cfg), x.dev);
    if (!delta) return r;  // structured_rate_applies says it exists
    const Vec3<T> a = r.lambda.cwiseProduct(x.ed);
    force = Vec3<T>(x.fext + proofs::mismatch_force(*delta, x, a));
  }
  const Vec3<T> push = control::switching_term(cfg.switching, r.s) - force;  // K∘sw(s) − (f_ext + w)
  const Vec3<T> accel = solve_mass(M, push);                                 // M⁻¹(K∘sw(s) − (f_ext + w))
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
