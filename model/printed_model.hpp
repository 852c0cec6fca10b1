#pragma once
// eq. (2) exactly as printed, coefficient by coefficient. Nothing here is corrected: the checks judge it.
// Printed form: A q̈ + B [θ̇1², q̇2², q̇3²]ᵀ + C [θ̇1q̇2, θ̇1q̇3, q̇2q̇3]ᵀ + D = τ.
#include "model/parameters.hpp"

namespace afsmc::model::printed {

// sinθ1, cosθ1 and q3: all that eq. (2)'s coefficients take from q.
template <class T>
struct AngleTerms {
  T s, c, q3;
};
template <class T>
AngleTerms<T> angle_terms(const Vec3<T>& q) {
  using std::cos;
  using std::sin;
  return {T(sin(q[0])), T(cos(q[0])), q[2]};
}

// eq. (2), A. Asymmetric as printed: A13 = (m1+m2) sinθ1 cosθ1 q3 but A31 = m1 sinθ1 cosθ1.
template <class T>
Mat3<T> mass_matrix(const Parameters<T>& p, const Vec3<T>& q) {
  const auto [s, c, q3] = angle_terms(q);
  Mat3<T> A = Mat3<T>::Constant(T(0.0));                       // "A12 = A21 = A23 = A32 = 0"
  A(0, 0) = T((4.0 * p.m1 * s - 4.0 * p.m2 * c) * q3 + p.Iz);  // "A11 = (4m1 sinθ1 − 4m2 cosθ1)q3 + I3"
  A(0, 2) = T((p.m1 + p.m2) * (s * c) * q3);                   // "A13 = (m1 + m2)(sinθ1 cosθ1)q3"
  A(1, 1) = p.m3;                                              // "A22 = m3"
  A(2, 0) = T(p.m1 * s * c);                                   // "A31 = m1 sinθ1 cosθ1"
  A(2, 2) = T(2.0 * (p.m1 * s + p.m2 * c));                    // "A33 = 2(m1 sinθ1 + m2 cosθ1)"
  return A;
}

// eq. (2), B: multiplies [θ̇1², q̇2², q̇3²].
// "B13 = −m1 cosθ1 + m2 sinθ": the unindexed θ is read as θ1, the only angle of the arm.
// B33 is not listed among the coefficients nor among the zeros: taken as 0.
template <class T>
Mat3<T> b_matrix(const Parameters<T>& p, const Vec3<T>& q) {
  const auto [s, c, q3] = angle_terms(q);
  Mat3<T> B = Mat3<T>::Constant(T(0.0));          // "B12 = B21 = B22 = B23 = B32 = 0"
  B(0, 0) = T((p.m1 * s - 4.0 * p.m2 * c) * q3);  // "B11 = (m1 sinθ1 − 4m2 cosθ1)q3"
  B(0, 2) = T(-p.m1 * c + p.m2 * s);              // "B13 = −m1 cosθ1 + m2 sinθ"
  B(2, 0) = T(2.0 * q3 * (p.m1 * s - p.m2 * c));  // "B31 = 2q3(m1 sinθ1 − m2 cosθ1)"
  return B;
}

// eq. (2), C: multiplies [θ̇1q̇2, θ̇1q̇3, q̇2q̇3].
// The zeros are printed "C11 = C13 = B21 = C22 = C23 = C31 = 0": "B21" there is read as C21 (B21 is
// already zero in B's list). C33 is listed nowhere: taken as 0.
template <class T>
Mat3<T> c_matrix(const Parameters<T>& p, const Vec3<T>& q) {
  const auto [s, c, q3] = angle_terms(q);
  Mat3<T> C = Mat3<T>::Constant(T(0.0));
  C(0, 1) = T(-(p.m1 + p.m2) * (s * c) * q3);  // "C12 = −(m1 + m2)(sinθ1 cosθ1)q3"
  C(2, 1) = T(-(p.m1 + p.m2) * (s * c));       // "C32 = −(m1 + m2)(sinθ1 cosθ1)"
  return C;
}

// B [θ̇1², q̇2², q̇3²] + C [θ̇1q̇2, θ̇1q̇3, q̇2q̇3]: everything of eq. (2) that depends on velocity.
template <class T>
Vec3<T> velocity_terms(const Parameters<T>& p, const Vec3<T>& q, const Vec3<T>& qd) {
  Vec3<T> squares, products;
  squares << T(qd[0] * qd[0]), T(qd[1] * qd[1]), T(qd[2] * qd[2]);
  products << T(qd[0] * qd[1]), T(qd[0] * qd[2]), T(qd[1] * qd[2]);
  return b_matrix(p, q) * squares + c_matrix(p, q) * products;
}

// eq. (2), D: "D2 = g(m2 + m3); D1 = D3 = 0".
template <class T>
Vec3<T> gravity(const Parameters<T>& p, const Vec3<T>& /*q*/) {
  Vec3<T> D;
  D << T(0.0), T(p.g * (p.m2 + p.m3)), T(0.0);
  return D;
}

// Not printed: the potential whose gradient is D, U = g(m2 + m3) q2, needed for the energy check.
template <class T>
T potential_energy(const Parameters<T>& p, const Vec3<T>& q) {
  return T(p.g * (p.m2 + p.m3) * q[1]);
}

}  // namespace afsmc::model::printed
