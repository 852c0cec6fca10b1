#pragma once
// The physically consistent RPP model of shared/notes/consistent-model.md (Euler–Lagrange from
// T = ½ Iz θ̇1² + ½ m2 q̇2² + ½ m3 (q̇2² + q̇3² + (q3+c3)² θ̇1²), U = (m2+m3) g q2).
#include "model/parameters.hpp"

namespace afsmc::model::lagrangian {

template <class T>
Mat3<T> mass_matrix(const Parameters<T>& p, const Vec3<T>& q) {
  const T r = T(q[2] + p.c3);
  Mat3<T> M = Mat3<T>::Constant(T(0.0));
  M(0, 0) = T(p.Iz + p.m3 * ssquare(r));  // ssquare: an enclosure of r² stays ≥ 0 where r straddles 0
  M(1, 1) = T(p.m2 + p.m3);
  M(2, 2) = p.m3;
  return M;
}

// Christoffel-symbol C(q, q̇): C11 = m3 r q̇3, C13 = m3 r θ̇1, C31 = −m3 r θ̇1 (r = q3 + c3).
template <class T>
Mat3<T> coriolis_matrix(const Parameters<T>& p, const Vec3<T>& q, const Vec3<T>& qd) {
  const T r = T(q[2] + p.c3);
  Mat3<T> C = Mat3<T>::Constant(T(0.0));
  C(0, 0) = T(p.m3 * r * qd[2]);
  C(0, 2) = T(p.m3 * r * qd[0]);
  C(2, 0) = T(-p.m3 * r * qd[0]);
  return C;
}

template <class T>
Vec3<T> velocity_terms(const Parameters<T>& p, const Vec3<T>& q, const Vec3<T>& qd) {
  return eigen_mat_vec(coriolis_matrix(p, q, qd), qd);  // C q̇, its bits (common/scalar.hpp)
}

template <class T>
Vec3<T> gravity(const Parameters<T>& p, const Vec3<T>& /*q*/) {
  Vec3<T> G;
  G << T(0.0), T((p.m2 + p.m3) * p.g), T(0.0);
  return G;
}

template <class T>
T potential_energy(const Parameters<T>& p, const Vec3<T>& q) {
  return T((p.m2 + p.m3) * p.g * q[1]);
}

}  // namespace afsmc::model::lagrangian
