#pragma once
// The sliding mode law of eq. (3), on any scalar, in two variants (derivation: control/DERIVATION.md).
//
//   e = q_d − q,  ė = q̇_d − q̇,  s = ė + λ∘e     (λ diagonal, stored as its diagonal)
//   Law::Printed  (eq. 3 VERBATIM):  τ = M(q)[q̈_d − λ∘ė] + C(q,q̇)q̇ + F + G + K∘sw(s)
//   Law::Derived  (from V = ½ sᵀMs): τ = M(q)[q̈_d + λ∘ė] + C(q,q̇)q̇ + F + G + K∘sw(s)
//
// M, C q̇ (= the model's h(q, q̇)), F(q̇) and G(q) are the controller's NOMINAL model, never the plant.
// Neither variant contains a λ̇ term: the print has none, and eq. (8) keeps sᵀMλ̇e as a residual that
// K must dominate (eq. 10). τ_derived − τ_printed = 2 M(q) λ∘ė.
#include "control/controller.hpp"
#include "control/controller_config.hpp"
#include "control/sliding_surface.hpp"
#include "control/switching.hpp"
#include "model/model.hpp"

namespace afsmc::control {

// The law for a given λ (fuzzy for the AFSMC, constant for the conventional SMC). `narrow` may replace s by
// a tighter enclosure of the same values before sw(s) sees it (an enclosure over a set whose range of s is
// known better than its box's, enclose/): for a number it must return s unchanged.
template <class T, class NarrowS = KeepSlidingVariable>
ControlOutput<T> sliding_mode_law(Law law, const SwitchingConfig& sw, const model::Model<T>& nominal, const Vec3<T>& q,
                                  const Vec3<T>& qd, const Reference<T>& ref, const Vec3<T>& lambda,
                                  const NarrowS& narrow = {}) {
  ControlOutput<T> out;
  out.e = ref.q - q;
  out.ed = ref.qd - qd;
  out.lambda = lambda;
  out.s = narrow(sliding_surface(out.e, out.ed, lambda));
  const Vec3<T> lambda_ed = lambda.cwiseProduct(out.ed);
  // eq. (3) prints "q̈_d − λė"; the Lyapunov derivation needs "+λė" (DERIVATION.md, step 4). The offset is
  // ±λ∘ė exactly (a negation), so q̈_d + a is the same number as q̈_d ∓ λ∘ė.
  out.offset_sign = law == Law::Printed ? -1.0 : 1.0;
  out.accel_offset = law == Law::Printed ? Vec3<T>(-lambda_ed) : lambda_ed;
  const Vec3<T> v = ref.qdd + out.accel_offset;
  out.tau_switching = switching_term(sw, out.s);
  out.tau = mat_vec(nominal.M(q), v) + nominal.h(q, qd) + nominal.F(qd) + nominal.G(q) + out.tau_switching;  // eq. (3)
  return out;
}

}  // namespace afsmc::control
