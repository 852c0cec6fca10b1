#pragma once
// The Slotine–Li adaptive-robot law without adaptation (Slotine & Li, 1987), in this project's convention
// e = q_d − q, s = ė + λ∘e, with the reference velocity q̇_r = q̇_d + λ∘e (so s = q̇_r − q̇):
//   τ = M(q) q̈_r + C(q, q̇) q̇_r + F(q̇) + G(q) + K_D∘s + K∘sw(s),   q̈_r = q̈_d + λ∘ė.
// With the exact model, M ṡ = −(C + K_D) s − K∘sw(s), and since Ṁ − 2C is skew (C from the Christoffel
// symbols), V = ½ sᵀMs has V̇ = −sᵀK_D s − Σ K_i s_i sw(s_i) < 0 for every s ≠ 0: a global argument, with no
// ½ sᵀṀs term to dominate (the paper's eq. 10 is only local for that reason). K_D is the study's
// controller.damping, λ its controller.lambda (constant), K and sw its controller.switching.
#include "common/errors.hpp"
#include "control/law.hpp"
#include "control/sliding_surface.hpp"
#include "control/switching.hpp"
#include "model/model.hpp"

namespace afsmc::control {

struct SlotineLi {
  static constexpr LawTraits traits{"slotine_li", "the Slotine–Li law (passivity-based sliding control)",
                                    "τ = M q̈_r + C q̇_r + F + G + K_D s + K sw(s), q̇_r = q̇_d + λe",
                                    "dV/dt = -s^T K_D s - sum K_i s_i sw(s_i)", true};

  template <class T>
  static Vec3<T> lambda(const ControllerConfig& c, const Vec3<T>&, const Vec3<T>&) {
    Vec3<T> l;
    for (int i = 0; i < 3; ++i) l[i] = T(c.lambda[i]);
    return l;
  }

  // q̈_r and q̇_r from (e, ė) and the reference; the one place both Slotine–Li headers take them from.
  template <class T>
  static ControlOutput<T> surface(const ControllerConfig& c, const Vec3<T>& q, const Vec3<T>& qd,
                                  const Reference<T>& ref) {
    ControlOutput<T> out;
    out.e = ref.q - q;
    out.ed = ref.qd - qd;
    out.lambda = lambda(c, out.e, out.ed);
    out.s = sliding_surface(out.e, out.ed, out.lambda);
    out.tau_switching = switching_term(c.switching, out.s);
    return out;
  }

  // Computed as τ = M(q̈_d + λ∘ė) + C q̇ + F + G + τ_sw + C s + K_D∘s (C q̇_r = C q̇ + C s, since s = q̇_r − q̇): the
  // form of eq. (3) with a = λ∘ė and more feedback, which the structured enclosures use
  // (proofs/structured_loop.hpp); h = C q̇ for the lagrangian model (tests/test_control_registry.cpp).
  template <class T>
  static ControlOutput<T> compute(const ControllerConfig& c, const model::Model<T>& nominal, const Vec3<T>& q,
                                  const Vec3<T>& qd, const Reference<T>& ref) {
    ControlOutput<T> out = surface(c, q, qd, ref);
    const Mat3<T> C = christoffel(nominal, q, qd);
    out.offset_sign = 1.0;
    out.accel_offset = out.lambda.cwiseProduct(out.ed);
    out.has_feedback = true;
    out.coupling = C;
    out.damping = c.damping;
    const Vec3<T> qdd_r = ref.qdd + out.accel_offset;
    out.tau = mat_vec(nominal.M(q), qdd_r) + mat_vec(C, qd) + nominal.F(qd) + nominal.G(q) +
              control::torque_beyond_command(out);
    return out;
  }

  // V̇ = −sᵀK_D s − Σ K_i s_i sw(s_i); `sw` is sw(s) without K.
  template <class T>
  static T argued_vdot(const ControllerConfig& c, const Vec3<T>& s, const Vec3<T>& sw) {
    T v(0.0);
    for (int i = 0; i < 3; ++i) v = T(v - c.damping[i] * s[i] * s[i] - c.switching.K[i] * s[i] * sw[i]);
    return v;
  }

  static void validate(const ControllerConfig& c, const std::string& path) {
    if (c.nominal_variant != model::Variant::Lagrangian)
      throw InputError(path + ".nominal.variant",
                       "slotine_li needs the Christoffel C(q, q̇) of its nominal model: 'lagrangian' (the printed "
                       "eq. (2) defines none)");
  }

  template <class T>
  static Mat3<T> christoffel(const model::Model<T>& nominal, const Vec3<T>& q, const Vec3<T>& qd) {
    std::optional<Mat3<T>> C = nominal.C(q, qd);
    if (!C) throw InputError("controller.nominal.variant", "slotine_li: the nominal model defines no C(q, q̇)");
    return *C;
  }
};

}  // namespace afsmc::control
