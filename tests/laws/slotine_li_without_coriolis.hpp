#pragma once
// A law registered from the test tree (tests/CMakeLists.txt), through the same one line as the product's: the
// Slotine–Li law with C(q, q̇)q̇_r dropped, a negative control. Its argument claims what Slotine–Li's does, but
// without C the term sᵀC q̇ that skew-symmetry removed is left over, and is not proportional to s: the own
// argument's identity and decrease must fail (tests/test_control_registry.cpp).
#include "control/laws/slotine_li.hpp"

namespace afsmc::tests {

struct SlotineLiWithoutCoriolis {
  static constexpr control::LawTraits traits{
      "slotine_li_without_coriolis", "negative control: Slotine–Li with C(q, q̇)q̇_r dropped",
      "τ = M q̈_r + F + G + K_D s + K sw(s)", "dV/dt = -s^T K_D s - sum K_i s_i sw(s_i)", false};

  template <class T>
  static Vec3<T> lambda(const control::ControllerConfig& c, const Vec3<T>& e, const Vec3<T>& ed) {
    return control::SlotineLi::lambda(c, e, ed);
  }

  template <class T>
  static control::ControlOutput<T> compute(const control::ControllerConfig& c, const model::Model<T>& nominal,
                                           const Vec3<T>& q, const Vec3<T>& qd, const control::Reference<T>& ref) {
    control::ControlOutput<T> out = control::SlotineLi::surface(c, q, qd, ref);
    Vec3<T> qdd_r, damping;
    for (int i = 0; i < 3; ++i) {
      qdd_r[i] = T(ref.qdd[i] + c.lambda[i] * out.ed[i]);
      damping[i] = T(c.damping[i] * out.s[i]);
    }
    out.tau = mat_vec(nominal.M(q), qdd_r) + nominal.F(qd) + nominal.G(q) + damping + out.tau_switching;
    return out;
  }

  template <class T>
  static T argued_vdot(const control::ControllerConfig& c, const Vec3<T>& s, const Vec3<T>& sw) {
    return control::SlotineLi::argued_vdot(c, s, sw);
  }

  static void validate(const control::ControllerConfig&, const std::string&) {}
};

}  // namespace afsmc::tests
