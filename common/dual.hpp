#pragma once
// A forward-mode dual number over any scalar T (double, AutoDiff, Interval): x = v + d·ε, ε² = 0.
// Used for time derivatives along the motion (Ṁ = d/dt M(q(t))) and partial derivatives ∂M/∂q_k,
// so that such derivatives come from the one implementation of M rather than being typed again.
#include "common/scalar.hpp"

namespace afsmc {

template <class T> struct Dual {
  T v{0.0};
  T d{0.0};
  Dual() = default;
  Dual(double x) : v(x), d(0.0) {}  // NOLINT: constants promote implicitly, as for any scalar
  Dual(const T& value, const T& deriv) : v(value), d(deriv) {}
  template <class U, class = std::enable_if_t<!std::is_same_v<U, double> && std::is_convertible_v<U, T>>>
  Dual(const U& x) : v(T(x)), d(0.0) {}  // NOLINT

  Dual& operator+=(const Dual& o) { v += o.v; d += o.d; return *this; }
  Dual& operator-=(const Dual& o) { v -= o.v; d -= o.d; return *this; }
  Dual& operator*=(const Dual& o) { d = T(d * o.v + v * o.d); v *= o.v; return *this; }
  Dual& operator/=(const Dual& o) { d = T((d * o.v - v * o.d) / (o.v * o.v)); v /= o.v; return *this; }
};

template <class T> Dual<T> operator+(Dual<T> a, const Dual<T>& b) { return a += b; }
template <class T> Dual<T> operator-(Dual<T> a, const Dual<T>& b) { return a -= b; }
template <class T> Dual<T> operator*(Dual<T> a, const Dual<T>& b) { return a *= b; }
template <class T> Dual<T> operator/(Dual<T> a, const Dual<T>& b) { return a /= b; }
template <class T> Dual<T> operator-(const Dual<T>& a) { return {T(-a.v), T(-a.d)}; }
template <class T> Dual<T> operator+(const Dual<T>& a) { return a; }
template <class T> Dual<T> operator+(Dual<T> a, double b) { a.v += T(b); return a; }
template <class T> Dual<T> operator+(double b, Dual<T> a) { a.v += T(b); return a; }
template <class T> Dual<T> operator-(Dual<T> a, double b) { a.v -= T(b); return a; }
template <class T> Dual<T> operator-(double b, const Dual<T>& a) { return {T(T(b) - a.v), T(-a.d)}; }
template <class T> Dual<T> operator*(Dual<T> a, double b) { a.v *= T(b); a.d *= T(b); return a; }
template <class T> Dual<T> operator*(double b, Dual<T> a) { return a * b; }
template <class T> Dual<T> operator/(Dual<T> a, double b) { a.v /= T(b); a.d /= T(b); return a; }

template <class T> Dual<T> sin(const Dual<T>& a) { using std::sin; using std::cos; return {T(sin(a.v)), T(cos(a.v) * a.d)}; }
template <class T> Dual<T> cos(const Dual<T>& a) { using std::sin; using std::cos; return {T(cos(a.v)), T(-sin(a.v) * a.d)}; }
template <class T> Dual<T> exp(const Dual<T>& a) { using std::exp; T e = exp(a.v); return {e, T(e * a.d)}; }
template <class T> Dual<T> tanh(const Dual<T>& a) {
  using std::tanh;
  T t = tanh(a.v);
  return {t, T((T(1.0) - t * t) * a.d)};
}
template <class T> Dual<T> sqrt(const Dual<T>& a) { using std::sqrt; T r = sqrt(a.v); return {r, T(a.d / (T(2.0) * r))}; }

template <class T> double value_of(const Dual<T>& x) { return value_of(x.v); }

// Seed a vector of values with a direction: x + ε·dx.
template <class T> Vec3<Dual<T>> make_dual(const Vec3<T>& x, const Vec3<T>& dx) {
  Vec3<Dual<T>> r;
  for (int i = 0; i < 3; ++i) r[i] = Dual<T>(x[i], dx[i]);
  return r;
}
template <class T> Mat3<T> dual_part(const Mat3<Dual<T>>& m) { return m.unaryExpr([](const Dual<T>& x) { return x.d; }); }
template <class T> Mat3<T> real_part(const Mat3<Dual<T>>& m) { return m.unaryExpr([](const Dual<T>& x) { return x.v; }); }
template <class T> Vec3<T> dual_part(const Vec3<Dual<T>>& m) { return m.unaryExpr([](const Dual<T>& x) { return x.d; }); }
template <class T> Vec3<T> real_part(const Vec3<Dual<T>>& m) { return m.unaryExpr([](const Dual<T>& x) { return x.v; }); }

template <class T> struct is_interval<Dual<T>> : std::false_type {};

}  // namespace afsmc

namespace Eigen {
template <class T> struct NumTraits<afsmc::Dual<T>> : GenericNumTraits<afsmc::Dual<T>> {
  using Real = afsmc::Dual<T>;
  using NonInteger = afsmc::Dual<T>;
  using Nested = afsmc::Dual<T>;
  using Literal = double;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 2, AddCost = 4, MulCost = 8 };
  static inline Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static inline Real dummy_precision() { return Real(1e-12); }
  static inline Real highest() { return Real(std::numeric_limits<double>::max()); }
  static inline Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static inline int digits10() { return std::numeric_limits<double>::digits10; }
};
}  // namespace Eigen
