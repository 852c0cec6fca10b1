#pragma once
// The switching term K·sw(s) of eq. (3), per joint: sign(s) as printed, or the boundary-layer
// variants sat(s/φ) and tanh(s/φ) that trade exact sliding for no chattering.
#include "control/controller_config.hpp"

namespace afsmc::control {

// sw(s) for one joint: sign(s) (sign(0) = 0, φ unused), sat(s/φ) = clamp(s/φ, −1, 1), tanh(s/φ).
template <class T>
T switching_function(Switching kind, const T& s, double phi) {
  using std::tanh;
  switch (kind) {
    case Switching::Sign: return sign_of(s);
    case Switching::Sat: return sclamp(T(s / phi), -1.0, 1.0);
    case Switching::Tanh: return tanh(T(s / phi));
  }
  return sign_of(s);
}

// K ∘ sw(s): the switching torque of eq. (3).
template <class T>
Vec3<T> switching_term(const SwitchingConfig& c, const Vec3<T>& s) {
  Vec3<T> k;
  for (int i = 0; i < 3; ++i) k[i] = T(c.K[i] * switching_function(c.kind, s[i], c.phi[i]));
  return k;
}

}  // namespace afsmc::control
