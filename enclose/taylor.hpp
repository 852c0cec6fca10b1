#pragma once
// Truncated Taylor series in time, x(t0 + t) = Σ_{j ≤ N} c_j t^j, over any coefficient scalar (Interval for
// enclosures of the flow, Dual<Interval> for enclosures of its derivative in the initial state). The plant
// model is a template on the scalar, so evaluating its right-hand side on series gives the series of the
// right-hand side along the motion: the Taylor coefficients of the solution follow from the one
// implementation of eq. (1) (enclose/plant_flow.hpp).
//
// `n` is the highest coefficient that is known: the coefficients c_0..c_n of a result depend only on those
// of its operands, so an operation computes up to the least n of its operands (constants have n = N) and
// the solution's series grows one coefficient per evaluation at the cost of that order only.
#include <array>
#include <cmath>

#include "common/dual.hpp"

namespace afsmc::enclose {

// Whether a coefficient is exactly zero (a point 0): the model's many zero entries (a diagonal M, C, the
// friction coefficients) then cost a scaling instead of a convolution.
inline bool is_exact_zero(double x) { return x == 0.0; }
inline bool is_exact_zero(const Interval& x) { return x.lower() == 0.0 && x.upper() == 0.0; }
template <class T>
bool is_exact_zero(const Dual<T>& x) {
  return is_exact_zero(x.v) && is_exact_zero(x.d);
}

template <class T, int N>
struct Taylor {
  static_assert(N >= 0);
  std::array<T, N + 1> c;
  int n = N;

  Taylor() { c.fill(T(0.0)); }
  Taylor(double x) : Taylor() { c[0] = T(x); }  // NOLINT: constants promote, as for any scalar
  template <class U>
  requires(!std::is_same_v<U, double> && !std::is_same_v<U, Taylor> && std::is_convertible_v<U, T> &&
           !std::is_base_of_v<Eigen::EigenBase<U>, U>) Taylor(const U& x)
      : Taylor() {  // NOLINT
    c[0] = T(x);
  }

  Taylor& operator+=(const Taylor& o) {
    n = std::min(n, o.n);
    for (int k = 0; k <= n; ++k) c[k] += o.c[k];
    return *this;
  }
  Taylor& operator-=(const Taylor& o) {
    n = std::min(n, o.n);
    for (int k = 0; k <= n; ++k) c[k] -= o.c[k];
    return *this;
  }
  Taylor& operator*=(const Taylor& o) { return *this = *this * o; }
  Taylor& operator/=(const Taylor& o) { return *this = *this / o; }

  friend Taylor operator+(Taylor a, const Taylor& b) { return a += b; }
  friend Taylor operator-(Taylor a, const Taylor& b) { return a -= b; }
  friend Taylor operator-(Taylor a) {
    for (int k = 0; k <= a.n; ++k) a.c[k] = T(-a.c[k]);
    return a;
  }
  friend Taylor operator+(const Taylor& a) { return a; }
  // Whether c_1..c_n are all exactly zero (a constant as far as it is known).
  bool is_constant() const {
    for (int k = 1; k <= n; ++k)
      if (!is_exact_zero(c[k])) return false;
    return true;
  }
  // (ab)_k = Σ_{i ≤ k} a_i b_{k−i}
  friend Taylor operator*(const Taylor& a, const Taylor& b) {
    Taylor r;
    r.n = std::min(a.n, b.n);
    if (a.is_constant() || b.is_constant()) {  // a scaling: the same sums with the zero terms left out
      const bool ac = a.is_constant();
      const Taylor& k0 = ac ? a : b;
      const Taylor& other = ac ? b : a;
      if (is_exact_zero(k0.c[0])) return r;
      for (int k = 0; k <= r.n; ++k) r.c[k] = T(k0.c[0] * other.c[k]);
      return r;
    }
    for (int k = 0; k <= r.n; ++k) {
      T s = T(a.c[0] * b.c[k]);
      for (int i = 1; i <= k; ++i) s += T(a.c[i] * b.c[k - i]);
      r.c[k] = s;
    }
    return r;
  }
  // q = a/b: q_k = (a_k − Σ_{1 ≤ i ≤ k} b_i q_{k−i}) / b_0
  friend Taylor operator/(const Taylor& a, const Taylor& b) {
    Taylor r;
    r.n = std::min(a.n, b.n);
    if (b.is_constant()) {
      for (int k = 0; k <= r.n; ++k) r.c[k] = T(a.c[k] / b.c[0]);
      return r;
    }
    for (int k = 0; k <= r.n; ++k) {
      T s = a.c[k];
      for (int i = 1; i <= k; ++i) s -= T(b.c[i] * r.c[k - i]);
      r.c[k] = T(s / b.c[0]);
    }
    return r;
  }
  friend Taylor operator*(Taylor a, double b) {
    for (int k = 0; k <= a.n; ++k) a.c[k] = T(a.c[k] * b);
    return a;
  }
  friend Taylor operator*(double b, const Taylor& a) { return a * b; }
  friend Taylor operator/(Taylor a, double b) {
    for (int k = 0; k <= a.n; ++k) a.c[k] = T(a.c[k] / b);
    return a;
  }
  friend Taylor operator+(Taylor a, double b) {
    a.c[0] = T(a.c[0] + b);
    return a;
  }
  friend Taylor operator+(double b, const Taylor& a) { return a + b; }
  friend Taylor operator-(Taylor a, double b) {
    a.c[0] = T(a.c[0] - b);
    return a;
  }
  friend Taylor operator-(double b, const Taylor& a) { return -a + b; }
  friend Taylor operator/(double b, const Taylor& a) { return Taylor(b) / a; }
};

// Σ_{1 ≤ i ≤ k} i a_i f_{k−i}: k times the k-th coefficient of the r with r' = a'f, from f up to order k − 1.
template <class T, int N>
T chain_sum(const Taylor<T, N>& a, const Taylor<T, N>& f, int k) {
  T s = T(a.c[1] * f.c[k - 1]);
  for (int i = 2; i <= k; ++i) s += T(T(a.c[i] * f.c[k - i]) * double(i));
  return s;
}

// A series of a's order with constant term c0: the start of a function of a, built up order by order.
template <class T, int N>
Taylor<T, N> with_constant(const Taylor<T, N>& a, const T& c0) {
  Taylor<T, N> r;
  r.n = a.n;
  r.c[0] = c0;
  return r;
}

// exp: e' = a'e.
template <class T, int N>
Taylor<T, N> exp(const Taylor<T, N>& a) {
  using std::exp;
  Taylor<T, N> r = with_constant(a, T(exp(a.c[0])));
  for (int k = 1; k <= a.n; ++k) r.c[k] = T(chain_sum(a, r, k) / double(k));
  return r;
}

// sin and cos together: s' = a'c, c' = −a's.
template <class T, int N>
void sin_cos(const Taylor<T, N>& a, Taylor<T, N>& s, Taylor<T, N>& c) {
  using std::cos;
  using std::sin;
  s = Taylor<T, N>();
  c = Taylor<T, N>();
  s.n = c.n = a.n;
  s.c[0] = sin(a.c[0]);
  c.c[0] = cos(a.c[0]);
  for (int k = 1; k <= a.n; ++k) {
    s.c[k] = T(chain_sum(a, c, k) / double(k));
    c.c[k] = T(T(-chain_sum(a, s, k)) / double(k));  // reads s only below k
  }
}
template <class T, int N>
Taylor<T, N> sin(const Taylor<T, N>& a) {
  Taylor<T, N> s, c;
  sin_cos(a, s, c);
  return s;
}
template <class T, int N>
Taylor<T, N> cos(const Taylor<T, N>& a) {
  Taylor<T, N> s, c;
  sin_cos(a, s, c);
  return c;
}

// tanh: t' = a'u with u = 1 − t².
template <class T, int N>
Taylor<T, N> tanh(const Taylor<T, N>& a) {
  using std::tanh;
  Taylor<T, N> t, u;
  t.n = u.n = a.n;
  t.c[0] = tanh(a.c[0]);
  u.c[0] = T(T(1.0) - ssquare(t.c[0]));
  for (int k = 1; k <= a.n; ++k) {
    t.c[k] = T(chain_sum(a, u, k) / double(k));
    T sq = T(t.c[0] * t.c[k]);
    for (int i = 1; i <= k; ++i) sq += T(t.c[i] * t.c[k - i]);
    u.c[k] = T(-sq);  // u_k = −(t²)_k
  }
  return t;
}

// sqrt: r² = a, so 2 r_0 r_k = a_k − Σ_{1 ≤ i < k} r_i r_{k−i}.
template <class T, int N>
Taylor<T, N> sqrt(const Taylor<T, N>& a) {
  using std::sqrt;
  Taylor<T, N> r = with_constant(a, T(sqrt(a.c[0])));
  for (int k = 1; k <= a.n; ++k) {
    T s = a.c[k];
    for (int i = 1; i < k; ++i) s -= T(r.c[i] * r.c[k - i]);
    r.c[k] = T(s / T(r.c[0] * 2.0));
  }
  return r;
}

template <class T, int N>
double value_of(const Taylor<T, N>& x) {
  return value_of(x.c[0]);
}

}  // namespace afsmc::enclose

namespace Eigen {
template <class T, int N>
struct NumTraits<afsmc::enclose::Taylor<T, N>>
    : afsmc::detail::DoubleBasedNumTraits<afsmc::enclose::Taylor<T, N>, N + 1> {};
}  // namespace Eigen
