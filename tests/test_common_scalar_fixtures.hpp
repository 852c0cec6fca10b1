#pragma once
// The scalar types of common/scalar.hpp for typed tests (TEMPLATE_TEST_CASE over double, AutoDiff and
// Interval): one property, one test body. A number (double, AutoDiff) is evaluated at a point; an interval over
// a small box around it, where the property becomes a sound inclusion: the enclosure contains the double
// evaluation at every point of the box (tested at the centre, the two extreme corners and seeded points).
#include <sstream>
#include <string>
#include <vector>

#include "common/rng.hpp"
#include "common/scalar.hpp"

namespace afsmc::test {

// The half-width of an interval input's box around its centre.
inline constexpr double kBoxHalfWidth = 1e-3;

// A vector input on T at centre c: c itself; AutoDiff variables in slots first..first+2; the box c ± kBoxHalfWidth.
template <class T>
Vec3<T> typed_input(const Vec3<double>& c, int first) {
  Vec3<T> v;
  for (int i = 0; i < 3; ++i) {
    if constexpr (is_autodiff_v<T>) {
      v[i] = make_variable(c[i], first + i);
    } else if constexpr (is_interval_v<T>) {
      v[i] = Interval(c[i] - kBoxHalfWidth, c[i] + kBoxHalfWidth);
    } else {
      v[i] = c[i];
    }
  }
  return v;
}

// The double points an input on T stands for, paired by index across inputs (same count for every c): the
// centre for a number; for an interval also the box's lower and upper corner and seeded points inside it.
template <class T>
std::vector<Vec3<double>> covered_points(const Vec3<double>& c, Rng& rng) {
  std::vector<Vec3<double>> out{c};
  if constexpr (is_interval_v<T>) {
    out.push_back(c - Vec3<double>::Constant(kBoxHalfWidth));
    out.push_back(c + Vec3<double>::Constant(kBoxHalfWidth));
    for (int n = 0; n < 8; ++n) {
      Vec3<double> p;
      for (int i = 0; i < 3; ++i) p[i] = rng.uniform(c[i] - kBoxHalfWidth, c[i] + kBoxHalfWidth);
      out.push_back(p);
    }
  }
  return out;
}

// x on T stands for the double d: equal to it within tol (double; the value part of an AutoDiff), contains it
// (Interval).
template <class T>
bool stands_for(const T& x, double d, double tol) {
  if constexpr (is_interval_v<T>) {
    return boost::numeric::in(d, x);
  } else {
    return std::abs(value_of(x) - d) <= tol * (1.0 + std::abs(d));
  }
}

// x on T is zero as an identity is: |x| <= tol (double); value and every derivative (AutoDiff: an identity in
// its inputs has a zero gradient too); contains 0 (Interval).
template <class T>
bool is_zero(const T& x, double tol) {
  if constexpr (is_interval_v<T>) {
    return boost::numeric::in(0.0, x);
  } else if constexpr (is_autodiff_v<T>) {
    return std::abs(x.value()) <= tol && x.derivatives().cwiseAbs().maxCoeff() <= tol;
  } else {
    return std::abs(x) <= tol;
  }
}

// x on T for a message.
template <class T>
std::string describe(const T& x) {
  std::ostringstream o;
  o.precision(17);
  if constexpr (is_interval_v<T>) {
    o << "[" << x.lower() << ", " << x.upper() << "]";
  } else if constexpr (is_autodiff_v<T>) {
    o << x.value() << " (largest |derivative| " << x.derivatives().cwiseAbs().maxCoeff() << ")";
  } else {
    o << x;
  }
  return o.str();
}

}  // namespace afsmc::test
