#pragma once
// Small scalar helpers the control code needs on every scalar it runs on, including Dual<T>
// (common/scalar.hpp's sabs has no Dual overload). Branches decide on value_of(); intervals and the
// other enclosure types get their enclosing operation.
#include "common/dual.hpp"
#include "common/scalar.hpp"

namespace afsmc::control {

// |x|: interval abs for intervals, otherwise the branch on the value (derivative sign(x), 0 picks +).
template <class T> T abs_any(const T& x) {
  if constexpr (is_interval_v<T>) {
    return boost::numeric::abs(x);
  } else if constexpr (is_enclosure_v<T>) {
    return enclosure_abs(x);
  } else {
    return value_of(x) >= 0 ? x : T(-x);
  }
}

// x²: boost's square keeps an interval that straddles 0 non-negative (x*x would not).
template <class T> T square_any(const T& x) {
  if constexpr (is_interval_v<T>) {
    return boost::numeric::square(x);
  } else {
    return T(x * x);
  }
}

// M·v by explicit loops: Eigen's operator* is ambiguous with Boost's templated interval operators.
template <class T> Vec3<T> mat_vec(const Mat3<T>& m, const Vec3<T>& v) {
  Vec3<T> r;
  for (int i = 0; i < 3; ++i) r[i] = T(m(i, 0) * v[0] + m(i, 1) * v[1] + m(i, 2) * v[2]);
  return r;
}

}  // namespace afsmc::control
