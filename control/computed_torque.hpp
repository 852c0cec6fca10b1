#pragma once
// Baseline: computed-torque PD on the nominal model, same interface as the sliding mode laws.
//   τ = M(q)(q̈_d + kd∘ė + kp∘e) + h(q, q̇) + F(q̇) + G(q)
// Closed loop with an exact model: ë + kd ė + kp e = 0 per joint. For comparison with the SMC, the
// output reports s = ė + λe and λ with λ = kp/kd (the PD error combination kd·s = kd ė + kp e).
#include "control/controller.hpp"
#include "control/controller_config.hpp"
#include "control/sliding_surface.hpp"
#include "model/model.hpp"

namespace afsmc::control {

template <class T>
ControlOutput<T> computed_torque_law(const ControllerConfig& c, const model::Model<T>& nominal, const Vec3<T>& q,
                                     const Vec3<T>& qd, const Reference<T>& ref) {
  ControlOutput<T> out;
  out.e = ref.q - q;
  out.ed = ref.qd - qd;
  Vec3<T> v;
  for (int i = 0; i < 3; ++i) {
    v[i] = T(ref.qdd[i] + c.kd[i] * out.ed[i] + c.kp[i] * out.e[i]);
    out.lambda[i] = T(c.kp[i] / c.kd[i]);
  }
  out.s = sliding_surface(out.e, out.ed, out.lambda);
  out.tau = mat_vec(nominal.M(q), v) + nominal.h(q, qd) + nominal.F(qd) + nominal.G(q);
  return out;
}

}  // namespace afsmc::control
