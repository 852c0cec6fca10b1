#pragma once
// What every controller computes, on any scalar. The law functions themselves are in
// sliding_mode_law.hpp (AFSMC, SMC) and computed_torque.hpp (CTC); compute_control() dispatches.
#include "common/scalar.hpp"

namespace afsmc::control {

// The desired trajectory at one instant.
template <class T>
struct Reference {
  Vec3<T> q = Vec3<T>::Constant(T(0.0));
  Vec3<T> qd = Vec3<T>::Constant(T(0.0));
  Vec3<T> qdd = Vec3<T>::Constant(T(0.0));
};

template <class T>
struct ControlOutput {
  Vec3<T> tau;     // joint torques/forces
  Vec3<T> e;       // e = q_d − q
  Vec3<T> ed;      // ė = q̇_d − q̇
  Vec3<T> s;       // s = ė + λe (CTC: the same with λ = kp/kd, for comparison only)
  Vec3<T> lambda;  // the λ in force (fuzzy for AFSMC, constant for SMC)
  // The structure of the sliding mode laws (eq. 3), τ = M̂(q)(q̈_d + a) + ĥ + F̂ + Ĝ + τ_sw with the
  // acceleration offset a = σ λ∘ė: what the proofs' enclosures cancel exactly (proofs/structured_loop.hpp).
  // σ = +1 (derived), −1 (printed); 0: the law is not of this form (CTC), a and τ_sw unset.
  double offset_sign = 0.0;
  Vec3<T> accel_offset = Vec3<T>::Constant(T(0.0));   // a = v − q̈_d
  Vec3<T> tau_switching = Vec3<T>::Constant(T(0.0));  // τ_sw = K∘sw(s)
  // A registered law of the same form with more feedback, τ = M(q̈_d + a) + h + F + G + τ_sw + C_c s + K_D∘s
  // (Slotine–Li: C_c = C): the structured forms take τ_sw + C_c s + K_D∘s where the sliding mode laws have τ_sw
  // (proofs/structured_loop.hpp).
  bool has_feedback = false;
  Mat3<T> coupling = Mat3<T>::Constant(T(0.0));  // C_c
  Vec3<double> damping = Vec3<double>::Zero();   // K_D
};

// The law's torque beyond its acceleration command, τ − M(q̈_d + a) − h − F − G: τ_sw (+ τ_fb). No + 0 for the
// laws without τ_fb: outward rounding would widen their enclosures.
template <class T>
Vec3<T> torque_beyond_command(const ControlOutput<T>& u) {
  if (!u.has_feedback) return u.tau_switching;
  Vec3<T> t;
  const Vec3<T> cs = mat_vec(u.coupling, u.s);
  for (int i = 0; i < 3; ++i) t[i] = T(u.tau_switching[i] + cs[i] + u.damping[i] * u.s[i]);
  return t;
}

}  // namespace afsmc::control
