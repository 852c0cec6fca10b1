#pragma once
// One entry point for every controller under test: AFSMC (fuzzy λ, eq. 4, in the law of eq. 3),
// conventional SMC (constant λ, same law options), computed-torque PD and the registered laws
// (control/law_registry.hpp, e.g. Slotine–Li). The caller passes the
// controller's nominal model (nominal_model(config), cast to T): the plant is never seen here.
#include "control/computed_torque.hpp"
#include "control/controller.hpp"
#include "control/controller_config.hpp"
#include "control/fuzzy_tuner.hpp"
#include "control/law_registry.hpp"
#include "control/sliding_mode_law.hpp"
#include "model/model.hpp"

namespace afsmc::control {

// The model the controller believes in (ControllerConfig::nominal_variant / nominal).
inline model::Model<double> nominal_model(const ControllerConfig& c) {
  return model::Model<double>(c.nominal_variant, c.nominal);
}

// The λ a controller uses at (e, ė): fuzzy for AFSMC, constant for SMC, kp/kd for CTC, the law's own for a
// registered law.
template <class T>
Vec3<T> controller_lambda(const ControllerConfig& c, const Vec3<T>& e, const Vec3<T>& ed) {
  if (c.kind == ControllerKind::Afsmc) return fuzzy_lambda(c.fuzzy, e, ed);
  if (is_registered(c.kind))
    return visit_law(c.kind, [&]<class L>() { return Vec3<T>(L::template lambda<T>(c, e, ed)); });
  Vec3<T> l;
  for (int i = 0; i < 3; ++i) l[i] = T(c.kind == ControllerKind::Smc ? c.lambda[i] : c.kp[i] / c.kd[i]);
  return l;
}

// What a registered law's Lyapunov argument states V̇ is (control/law.hpp), at s with sw = sw(s) (without K).
template <class T>
T argued_vdot(const ControllerConfig& c, const Vec3<T>& s, const Vec3<T>& sw) {
  return visit_law(c.kind, [&]<class L>() { return T(L::template argued_vdot<T>(c, s, sw)); });
}

// `narrow` reaches eq. (3)'s s only (sliding_mode_law); the other laws compute without it.
template <class T, class NarrowS = KeepSlidingVariable>
ControlOutput<T> compute_control(const ControllerConfig& c, const model::Model<T>& nominal, const Vec3<T>& q,
                                 const Vec3<T>& qd, const Reference<T>& ref, const NarrowS& narrow = {}) {
  if (c.kind == ControllerKind::Ctc) return computed_torque_law(c, nominal, q, qd, ref);
  if (is_registered(c.kind))
    return visit_law(c.kind, [&]<class L>() { return L::template compute<T>(c, nominal, q, qd, ref); });
  const Vec3<T> e = ref.q - q, ed = ref.qd - qd;
  return sliding_mode_law(c.law, c.switching, nominal, q, qd, ref, controller_lambda(c, e, ed), narrow);
}

}  // namespace afsmc::control
