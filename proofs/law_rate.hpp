#pragma once
// d/dt of the law's part without switching, τ_eq = eq. (3) at K = 0, along a motion of the region point x:
// by dual numbers, q with q̇, q̇ with q̈, the reference with zero jerk (q_d = q + e, q̇_d = q̇ + ė, q̈_d), λ with
// λ̇. Used by R.sampled's bound (certify/sampled_data.cpp) and by its checker (check/loop.hpp), each with its
// own q̈ and λ̇.
#include "common/dual.hpp"
#include "control/compute_control.hpp"
#include "control/fuzzy_tuner.hpp"
#include "control/sliding_mode_law.hpp"
#include "proofs/closed_loop.hpp"
#include "proofs/region_point.hpp"

namespace afsmc::proofs {

template <class T>
Vec3<T> equivalent_torque_rate(const ProofSystem& sys, const RegionPoint<T>& x, const Vec3<T>& qdd,
                               const Vec3<T>& lambda, const Vec3<T>& lambda_rate) {
  using D = Dual<T>;
  const control::ControllerConfig& cfg = sys.controller;
  control::SwitchingConfig no_switching = cfg.switching;
  no_switching.K = Vec3<double>::Zero();
  const model::Model<D> nominal = control::nominal_model(cfg).template cast<D>();
  control::Reference<D> ref;
  ref.q = make_dual(Vec3<T>(x.q + x.e), Vec3<T>(x.qd + x.ed));
  ref.qd = make_dual(Vec3<T>(x.qd + x.ed), x.qdd_des);
  const Vec3<T> zero = Vec3<T>::Constant(T(0.0));
  ref.qdd = make_dual(x.qdd_des, zero);
  const control::ControlOutput<D> eq = control::sliding_mode_law(
      cfg.law, no_switching, nominal, make_dual(x.q, x.qd), make_dual(x.qd, qdd), ref, make_dual(lambda, lambda_rate));
  return dual_part(eq.tau);
}

// ∂λ_i/∂ė_i of the fuzzy tuner (eq. 4) at x; 0 for a constant λ.
template <class T>
T lambda_slope(const control::ControllerConfig& cfg, int i, const RegionPoint<T>& x) {
  if (cfg.kind != control::ControllerKind::Afsmc) return T(0.0);
  return control::fuzzy_lambda(cfg.fuzzy, i, Dual<T>(x.e[i], T(0.0)), Dual<T>(x.ed[i], T(1.0))).d;
}

}  // namespace afsmc::proofs
