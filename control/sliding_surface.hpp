#pragma once
// The sliding variable, its rate and the Lyapunov candidate: the one implementation that the laws, the
// simulator, the proofs, the certificates and the properties all call.
#include "common/scalar.hpp"

namespace afsmc::control {

// s = ė + λ∘e (eq. 3; λ diagonal, stored as its diagonal).
template <class T>
Vec3<T> sliding_surface(const Vec3<T>& e, const Vec3<T>& ed, const Vec3<T>& lambda) {
  return ed + lambda.cwiseProduct(e);
}

// The identity on s: what the law does with s when no tighter enclosure of it is known.
struct KeepSlidingVariable {
  template <class V>
  V operator()(V s) const {
    return s;
  }
};

// ṡ = ë + λ̇∘e + λ∘ė (eq. 7, the right-hand side of the corrected "Mṡ = M(ë + λ̇e + λė)").
template <class T>
Vec3<T> sliding_surface_rate(const Vec3<T>& e, const Vec3<T>& ed, const Vec3<T>& edd, const Vec3<T>& lambda,
                             const Vec3<T>& lambda_rate) {
  return edd + lambda_rate.cwiseProduct(e) + lambda.cwiseProduct(ed);
}

// V = ½ sᵀ M s (eq. 5), summed entry by entry so that every scalar type evaluates the same expression.
template <class T>
T lyapunov_value(const Vec3<T>& s, const Mat3<T>& M) {
  T V(0.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) V += T(0.5 * (s[i] * M(i, j) * s[j]));
  return V;
}

}  // namespace afsmc::control
