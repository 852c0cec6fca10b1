#pragma once
// A forward-mode dual number over any scalar T (double, AutoDiff, Interval): x = v + d·ε, ε² = 0.
// Used for time derivatives along the motion (Ṁ = d/dt M(q(t))) and partial derivatives ∂M/∂q_k,
// so that such derivatives come from the one implementation of M rather than being typed again.
#include "common/scalar.hpp"

namespace afsmc {

template <class T>
struct Dual {
  T v{0.0};
  T d{0.0};
  Dual() = default;
  Dual(double x) : v(x), d(0.0) {}  // NOLINT: constants promote implicitly, as for any scalar
  Dual(const T& value, const T& deriv) : v(value), d(deriv) {}
  // Not from Eigen expressions: Boost's interval converts from anything, and Eigen would then take a matrix
  // for a scalar operand (`matrix * vector` ambiguous).
  template <class U, class = std::enable_if_t<!std::is_same_v<U, double> && std::is_convertible_v<U, T> &&
                                              !std::is_base_of_v<Eigen::EigenBase<U>, U>>>
  Dual(const U& x) : v(T(x)), d(0.0) {}  // NOLINT

  Dual& operator+=(const Dual& o) {
    v += o.v;
    d += o.d;
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    d -= o.d;
    return *this;
  }
  Dual& operator*=(const Dual& o) {
    d = T(d * o.v + v * o.d);
    v *= o.v;
    return *this;
  }
  Dual& operator/=(const Dual& o) {
    d = T((d * o.v - v * o.d) / (o.v * o.v));
    v /= o.v;
    return *this;
  }
};

template <class T>
Dual<T> operator+(Dual<T> a, const Dual<T>& b) {
  a += b;
  return a;  // moved: `return a += b` would copy the reference
}
template <class T>
Dual<T> operator-(Dual<T> a, const Dual<T>& b) {
  a -= b;
  return a;  // moved: `return a -= b` would copy the reference
}
template <class T>
Dual<T> operator*(Dual<T> a, const Dual<T>& b) {
  a *= b;
  return a;  // moved: `return a *= b` would copy the reference
}
template <class T>
Dual<T> operator/(Dual<T> a, const Dual<T>& b) {
  a /= b;
  return a;  // moved: `return a /= b` would copy the reference
}
template <class T>
Dual<T> operator-(const Dual<T>& a) {
  return {T(-a.v), T(-a.d)};
}
template <class T>
Dual<T> operator+(const Dual<T>& a) {
  return a;
}
template <class T>
Dual<T> operator+(Dual<T> a, double b) {
  a.v += T(b);
  return a;
}
template <class T>
Dual<T> operator+(double b, Dual<T> a) {
  a.v += T(b);
  return a;
}
template <class T>
Dual<T> operator-(Dual<T> a, double b) {
  a.v -= T(b);
  return a;
}
template <class T>
Dual<T> operator-(double b, const Dual<T>& a) {
  return {T(T(b) - a.v), T(-a.d)};
}
template <class T>
Dual<T> operator*(Dual<T> a, double b) {
  a.v *= T(b);
  a.d *= T(b);
  return a;
}
template <class T>
Dual<T> operator*(double b, Dual<T> a) {
  return a * b;
}
template <class T>
Dual<T> operator/(Dual<T> a, double b) {
  a.v /= T(b);
  a.d /= T(b);
  return a;
}

template <class T>
Dual<T> sin(const Dual<T>& a) {
  using std::cos;
  using std::sin;
  return {T(sin(a.v)), T(cos(a.v) * a.d)};
}
template <class T>
Dual<T> cos(const Dual<T>& a) {
  using std::cos;
  using std::sin;
  return {T(cos(a.v)), T(-sin(a.v) * a.d)};
}
template <class T>
Dual<T> exp(const Dual<T>& a) {
  using std::exp;
  T e = exp(a.v);
  return {e, T(e * a.d)};
}
template <class T>
Dual<T> tanh(const Dual<T>& a) {
  using std::tanh;
  T t = tanh(a.v);
  return {t, T((T(1.0) - t * t) * a.d)};
}
template <class T>
Dual<T> sqrt(const Dual<T>& a) {
  using std::sqrt;
  T r = sqrt(a.v);
  return {r, T(a.d / (T(2.0) * r))};
}

template <class T>
double value_of(const Dual<T>& x) {
  return value_of(x.v);
}

// Seed a vector of values with a direction: x + ε·dx.
template <class T>
Vec3<Dual<T>> make_dual(const Vec3<T>& x, const Vec3<T>& dx) {
  Vec3<Dual<T>> r;
  for (int i = 0; i < 3; ++i) r[i] = Dual<T>(x[i], dx[i]);
  return r;
}
// The ε parts and the real parts of a vector or matrix of duals.
template <class T, int R, int C>
Eigen::Matrix<T, R, C> dual_part(const Eigen::Matrix<Dual<T>, R, C>& m) {
  return m.unaryExpr([](const Dual<T>& x) { return x.d; });
}
template <class T, int R, int C>
Eigen::Matrix<T, R, C> real_part(const Eigen::Matrix<Dual<T>, R, C>& m) {
  return m.unaryExpr([](const Dual<T>& x) { return x.v; });
}

template <class T>
struct is_interval<Dual<T>> : std::false_type {};

// Dual numbers over an enclosure type are enclosures too: the branch helpers take the branch the whole set
// agrees on, else the hull of both. Where the two branches meet, the value is continuous but the
// derivative part jumps, hence kink_hull for it. The tie rules follow the double code (smax picks a on
// a == b, smin picks a on a == b, abs picks +x at 0) so that the enclosure contains what it computes.
template <class T>
struct is_enclosure<Dual<T>> : is_enclosure<T> {};
template <class T>
Interval value_range(const Dual<T>& x) {
  return value_range(x.v);
}
template <class T>
Dual<T> jump_hull(const Dual<T>& a, const Dual<T>& b) {
  return {jump_hull(a.v, b.v), jump_hull(a.d, b.d)};
}
// The derivative part over a set that straddles a kink (the value continuous, the derivative jumping): the
// hull of both sides' derivatives. A derivative part that is itself a dual carries a second derivative
// (Dual<Dual<Interval>>: x.d.d the mixed one), which the jumping first derivative leaves unbounded (a Dirac):
// the whole line, so that a centred form of the first derivative built on it says nothing instead of
// something false.
template <class T>
T kink_hull(const T& a, const T& b) {
  return jump_hull(a, b);
}
inline Dual<Interval> kink_hull(const Dual<Interval>& a, const Dual<Interval>& b) {
  return {jump_hull(a.v, b.v), Interval::whole()};
}
template <class T>
Dual<T> enclosure_max(const Dual<T>& a, const Dual<T>& b) {
  const Interval ra = value_range(a), rb = value_range(b);
  if (ra.lower() >= rb.upper()) return a;
  if (rb.lower() > ra.upper()) return b;
  return {smax(a.v, b.v), kink_hull(a.d, b.d)};
}
template <class T>
Dual<T> enclosure_min(const Dual<T>& a, const Dual<T>& b) {
  const Interval ra = value_range(a), rb = value_range(b);
  if (ra.upper() <= rb.lower()) return a;
  if (rb.upper() < ra.lower()) return b;
  return {smin(a.v, b.v), kink_hull(a.d, b.d)};
}
template <class T>
Dual<T> enclosure_square(const Dual<T>& a) {
  return {ssquare(a.v), T(T(a.v * a.d) * 2.0)};
}
template <class T>
Dual<T> enclosure_abs(const Dual<T>& a) {
  const Interval r = value_range(a);
  if (r.lower() >= 0) return a;
  if (r.upper() < 0) return -a;
  return {sabs(a.v), kink_hull(a.d, T(-a.d))};
}
// A value known to lie in h: the value part narrowed, the derivative part unchanged.
template <class T>
Dual<T> enclosure_within(Dual<T> a, const Interval& h) {
  a.v = enclosure_within(a.v, h);
  return a;
}
// sign has derivative 0 wherever it is differentiable; the double code returns 0 for it everywhere.
template <class T>
Dual<T> enclosure_sign(const Dual<T>& a) {
  return {sign_of(a.v), T(0.0)};
}

}  // namespace afsmc

namespace Eigen {
template <class T>
struct NumTraits<afsmc::Dual<T>> : afsmc::detail::DoubleBasedNumTraits<afsmc::Dual<T>> {};
}  // namespace Eigen
