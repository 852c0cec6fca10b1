#pragma once
// Scalar types the model and controller are instantiated on, and the few helpers that templated code
// needs to stay generic over them: double, Eigen::AutoDiffScalar (gradients) and a Boost interval
// (enclosures). Templated code calls sin/cos/... unqualified after `using std::sin;` so that ADL picks
// the right overload; branches go through value_of(), smax()/smin() and sign_of().
#include <Eigen/Core>
#include <boost/numeric/interval.hpp>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace afsmc {

// Outward rounding without touching the FPU rounding mode: every bound is computed in round-to-nearest
// and then stepped outward. GCC reorders and merges arithmetic across rounding-mode switches even with
// -frounding-math (seen here: at -O3 the lower bound of m2 + m3 came out rounded up), so Boost's
// default rounding policies are not safe. One ulp covers the ≤ ½ ulp error of +, −, ×, ÷, √; the
// transcendental functions are stepped out by two ulps (glibc's sin/cos/exp/tanh are within one).
//
// The step is x ∓ δ with δ = |x|·2⁻⁵² + 2⁻¹⁰⁷⁴, in round-to-nearest: for finite x, δ ≥ ulp(x) (|x|·2⁻⁵² is
// exact, or rounds to a multiple of 2⁻¹⁰⁷⁴ not below ulp(x)), x ∓ ulp(x) is a double, so by monotonicity
// of rounding the result lies at least one ulp outward (at most about two). It replaces std::nextafter, a
// library call that took half the time of an interval enclosure. ±inf and NaN go through nextafter
// (down(+inf) is the largest double, as there).
struct OutwardRounding {
  using unprotected_rounding = OutwardRounding;  // no mode to save or restore
  static double step(double x) { return std::fabs(x) * 0x1p-52 + 0x1p-1074; }
  static double down(double x) {
    return std::isfinite(x) ? x - step(x) : std::nextafter(x, -std::numeric_limits<double>::infinity());
  }
  static double up(double x) {
    return std::isfinite(x) ? x + step(x) : std::nextafter(x, std::numeric_limits<double>::infinity());
  }
  // Exact operations (conversions from double, 0 and ±inf) are not widened.
  template <class U>
  double conv_down(const U& v) {
    return static_cast<double>(v);
  }
  template <class U>
  double conv_up(const U& v) {
    return static_cast<double>(v);
  }
  double add_down(double x, double y) { return down(x + y); }
  double add_up(double x, double y) { return up(x + y); }
  double sub_down(double x, double y) { return down(x - y); }
  double sub_up(double x, double y) { return up(x - y); }
  double mul_down(double x, double y) { return down(x * y); }
  double mul_up(double x, double y) { return up(x * y); }
  double div_down(double x, double y) { return down(x / y); }
  double div_up(double x, double y) { return up(x / y); }
  double median(double x, double y) { return (x + y) / 2; }
  double sqrt_down(double x) { return x <= 0 ? 0.0 : down(std::sqrt(x)); }
  double sqrt_up(double x) { return up(std::sqrt(x)); }
  double int_down(double x) { return std::floor(x); }
  double int_up(double x) { return std::ceil(x); }
#define AFSMC_OUTWARD_TRANSC(f)                               \
  double f##_down(double x) { return down(down(std::f(x))); } \
  double f##_up(double x) { return up(up(std::f(x))); }
  AFSMC_OUTWARD_TRANSC(exp)
  AFSMC_OUTWARD_TRANSC(log)
  AFSMC_OUTWARD_TRANSC(sin)
  AFSMC_OUTWARD_TRANSC(cos)
  AFSMC_OUTWARD_TRANSC(tan)
  AFSMC_OUTWARD_TRANSC(asin)
  AFSMC_OUTWARD_TRANSC(acos)
  AFSMC_OUTWARD_TRANSC(atan)
  AFSMC_OUTWARD_TRANSC(sinh)
  AFSMC_OUTWARD_TRANSC(cosh)
  AFSMC_OUTWARD_TRANSC(tanh)
  AFSMC_OUTWARD_TRANSC(asinh)
  AFSMC_OUTWARD_TRANSC(acosh)
  AFSMC_OUTWARD_TRANSC(atanh)
#undef AFSMC_OUTWARD_TRANSC
};

using Interval = boost::numeric::interval<
    double,
    boost::numeric::interval_lib::policies<OutwardRounding, boost::numeric::interval_lib::checking_base<double>>>;

// x·y with the same bounds as Boost's operator*, without its branches on the signs (the products were a
// third of the time of the certificates). Boost picks, by the signs, the product that is exactly the
// extreme; rounding to nearest is monotone, so that product's rounded value is also the extreme of the four
// rounded products, and OutwardRounding's down/up are monotone, so stepping the extreme outward equals
// Boost's min/max of stepped products (the straddling case). A point 0 gives Boost's exact [0, 0]; empty or
// unbounded operands and overflowing products go to Boost. Found by ADL (OutwardRounding is ours), also
// from Boost's own *=; tests/test_certify_rounding.cpp compares the two bit for bit.
namespace detail {
[[gnu::noinline, gnu::cold]] inline Interval boost_product(const Interval& x, const Interval& y) {
  return boost::numeric::operator*(x, y);
}
}  // namespace detail
inline Interval operator*(const Interval& x, const Interval& y) {
  const double xl = x.lower(), xu = x.upper(), yl = y.lower(), yu = y.upper();
  if (xl <= xu && yl <= yu) [[likely]] {  // not empty
    if ((xl == 0.0 && xu == 0.0) || (yl == 0.0 && yu == 0.0)) return Interval(0.0, 0.0, true);
    // Finite bounds: no product is NaN (std::min/max would drop it), so only overflow is left to check.
    if (std::isfinite(xl) && std::isfinite(xu) && std::isfinite(yl) && std::isfinite(yu)) [[likely]] {
      const double a = xl * yl, b = xl * yu, c = xu * yl, d = xu * yu;
      const double lo = std::min(std::min(a, b), std::min(c, d)), hi = std::max(std::max(a, b), std::max(c, d));
      if (std::isfinite(lo) && std::isfinite(hi)) [[likely]]  // unchecked constructor: lo <= hi
        return Interval(lo - OutwardRounding::step(lo), hi + OutwardRounding::step(hi), true);
    }
  }
  return detail::boost_product(x, y);
}

// AutoDiff with a fixed-size derivative vector. Eigen's dynamic-size AutoDiffScalar asserts when a
// constant (empty derivatives) meets a variable inside a nested expression, which model code does
// everywhere; a fixed size makes every constant's derivative a proper zero vector. Problems with fewer
// variables use the leading entries.
inline constexpr int kMaxDerivatives = 32;
template <int N>
using AutoDiffN = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
using AutoDiff = AutoDiffN<kMaxDerivatives>;
// Half as wide, for the searches with at most 16 free variables (most of them: the 15 of q, q̇, e, ė, q̈_d
// where f_ext and the deviations are fixed): each derivative slot is computed by the same operations at any
// width, so the free variables' derivatives are the same bits at half the cost per operation.
inline constexpr int kNarrowDerivatives = 16;
using NarrowAutoDiff = AutoDiffN<kNarrowDerivatives>;

// An AutoDiff variable: value x, derivative 1 in slot `index`.
inline AutoDiff make_variable(double x, int index) {
  AutoDiff v(x);
  v.derivatives().setZero();
  v.derivatives()[index] = 1.0;
  return v;
}

template <class T>
struct is_interval : std::false_type {};
template <>
struct is_interval<Interval> : std::true_type {};
template <class T>
inline constexpr bool is_interval_v = is_interval<T>::value;

// Types whose values are sets: the interval, and derivative enclosures built over it (Dual<Interval>,
// certify/grad_interval.hpp). A branch helper on them must cover every branch the set allows instead of
// picking one by the midpoint; such types provide, found by ADL, enclosure_max/min/abs/sign.
template <class T>
struct is_enclosure : is_interval<T> {};
template <class T>
inline constexpr bool is_enclosure_v = is_enclosure<T>::value;

// Whether the closed loop may take its structured forms on T (proofs/structured_loop.hpp: the law's own
// cancellations made before enclosing): every enclosure type but the certificate checker's, which evaluates
// the definitional loop so that a wrong factoring cannot certify itself (check/README.md).
template <class T>
struct uses_structured_forms : is_enclosure<T> {};
template <class T>
inline constexpr bool uses_structured_forms_v = uses_structured_forms<T>::value;

template <class T>
struct is_autodiff : std::false_type {};
template <class D>
struct is_autodiff<Eigen::AutoDiffScalar<D>> : std::true_type {};
template <class T>
inline constexpr bool is_autodiff_v = is_autodiff<T>::value;

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

// The double a scalar stands for: itself, the AutoDiff value, the interval midpoint.
inline double value_of(double x) { return x; }
template <class D>
double value_of(const Eigen::AutoDiffScalar<D>& x) {
  return value_of(x.value());
}
inline double value_of(const Interval& x) { return boost::numeric::median(x); }
template <class T>
Vec3<double> value_of(const Vec3<T>& v) {
  return v.unaryExpr([](const T& x) { return value_of(x); });
}
template <class T>
Mat3<double> value_of(const Mat3<T>& m) {
  return m.unaryExpr([](const T& x) { return value_of(x); });
}

// Convert a double (or a matrix of them) to the scalar T: constants of the model enter this way.
template <class T>
T from_double(double x) {
  return T(x);
}

template <class T>
T smax(const T& a, const T& b) {
  if constexpr (is_interval_v<T>) {
    return boost::numeric::max(a, b);
  } else if constexpr (is_enclosure_v<T>) {
    return enclosure_max(a, b);
  } else {
    return value_of(a) >= value_of(b) ? a : b;
  }
}
template <class T>
T smin(const T& a, const T& b) {
  if constexpr (is_interval_v<T>) {
    return boost::numeric::min(a, b);
  } else if constexpr (is_enclosure_v<T>) {
    return enclosure_min(a, b);
  } else {
    return value_of(a) <= value_of(b) ? a : b;
  }
}
template <class T>
T sclamp(const T& x, double lo, double hi) {
  return smin(smax(x, T(lo)), T(hi));
}

// sign(x) with sign(0) = 0. Its derivative is zero almost everywhere, so AutoDiff gets a constant;
// an interval that straddles 0 gets [-1, 1].
template <class T>
T sign_of(const T& x) {
  if constexpr (is_interval_v<T>) {
    if (boost::numeric::zero_in(x)) return T(-1.0, 1.0);
    return T(x.lower() > 0 ? 1.0 : -1.0);
  } else if constexpr (is_enclosure_v<T>) {
    return enclosure_sign(x);
  } else {
    const double v = value_of(x);
    return T(v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0));
  }
}

// |x|: interval abs for intervals, the enclosing operation for the other enclosure types, std::abs for
// double, otherwise (AutoDiff, Dual) the branch on the value (derivative sign(x), 0 picks +).
template <class T>
T sabs(const T& x) {
  if constexpr (is_interval_v<T>) {
    return boost::numeric::abs(x);
  } else if constexpr (is_enclosure_v<T>) {
    return enclosure_abs(x);
  } else if constexpr (std::is_arithmetic_v<T>) {
    return std::abs(x);
  } else {
    return value_of(x) >= 0 ? x : T(-x);
  }
}

// x²: boost's square keeps an interval that straddles 0 non-negative (x*x would not); so does
// enclosure_square for the other enclosure types.
template <class T>
T ssquare(const T& x) {
  if constexpr (is_interval_v<T>) {
    return boost::numeric::square(x);
  } else if constexpr (is_enclosure_v<T>) {
    return enclosure_square(x);
  } else {
    return T(x * x);
  }
}

// M·v by explicit loops: one summation order on every scalar type, so that double, AutoDiff and the
// enclosures evaluate the same expression.
template <class T>
Vec3<T> mat_vec(const Mat3<T>& m, const Vec3<T>& v) {
  Vec3<T> r;
  for (int i = 0; i < 3; ++i) r[i] = T(m(i, 0) * v[0] + m(i, 1) * v[1] + m(i, 2) * v[2]);
  return r;
}

// m * v as Eigen computes it, bit for bit, on every scalar. On double, Eigen reads m two coefficients at a time
// (rows 0-1 one SSE2 packet, row 2 alone), and such a read of a matrix just stored one coefficient at a time waits
// for the stores to retire (no store forwarding: measured, a fifth of a closed-loop run for M⁻¹ and C of eq. 1);
// so the double product is read one coefficient at a time, summed in Eigen's order.
// tests/test_model_dynamics.cpp checks the bits against Eigen's product.
template <class T>
Vec3<T> eigen_mat_vec(const Mat3<T>& m, const Vec3<T>& v) {
  if constexpr (std::is_same_v<T, double>) {
    const auto packet_row = [&](int i) { return (m(i, 0) * v[0] + m(i, 1) * v[1]) + m(i, 2) * v[2]; };
    return Vec3<double>(packet_row(0), packet_row(1), m(2, 0) * v[0] + (m(2, 1) * v[1] + m(2, 2) * v[2]));
  } else {
    return m * v;
  }
}

inline bool is_finite(double x) { return std::isfinite(x); }

// The set of values an enclosure type stands for (the interval itself for Interval).
inline Interval value_range(const Interval& x) { return x; }
// The hull of two branches of a function that jumps between them (for Interval, the plain hull; types that
// carry derivatives also lose them, since a jump has none).
inline Interval jump_hull(const Interval& a, const Interval& b) { return boost::numeric::hull(a, b); }
// The enclosure x narrowed by a set h known to contain its value (an empty intersection, which sound
// enclosures cannot give, keeps x: fail wide, not narrow).
inline Interval enclosure_within(const Interval& x, const Interval& h) {
  const Interval r = boost::numeric::intersect(x, h);
  return boost::numeric::empty(r) ? x : r;
}

}  // namespace afsmc

namespace afsmc::detail {
// Eigen's traits for a scalar type built on double (Interval, Dual<T>, certify's GradInterval); Cost
// scales the operation costs Eigen uses to decide on unrolling.
template <class T, int Cost = 1>
struct DoubleBasedNumTraits : Eigen::GenericNumTraits<T> {
  using Real = T;
  using NonInteger = T;
  using Nested = T;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 4 * Cost,
    MulCost = 8 * Cost
  };
  static inline Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static inline Real dummy_precision() { return Real(1e-12); }
  static inline Real highest() { return Real(std::numeric_limits<double>::max()); }
  static inline Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static inline int digits10() { return std::numeric_limits<double>::digits10; }
};
}  // namespace afsmc::detail

namespace Eigen {
// Lets Eigen matrices hold intervals; only arithmetic, no decompositions (those need comparisons).
template <>
struct NumTraits<afsmc::Interval> : afsmc::detail::DoubleBasedNumTraits<afsmc::Interval> {};
namespace internal {
// Boost's interval has an unconstrained converting constructor, so Eigen would take any matrix for a
// scalar and `matrix * vector` becomes ambiguous. No Eigen expression converts to an interval.
// Eigen's promotion of a "scalar" operand is cut off for interval expressions and Eigen operands.
template <class T>
requires std::is_base_of_v<Eigen::EigenBase<T>, T>
struct promote_scalar_arg<afsmc::Interval, T, false> {
};
}  // namespace internal
}  // namespace Eigen

namespace afsmc {
// ‖v‖₂ of an interval vector: squares (not x·x, which loses that both factors are the same) then √.
inline Interval enclosure_norm(const Vec3<Interval>& v) {
  return boost::numeric::sqrt(boost::numeric::square(v[0]) + boost::numeric::square(v[1]) +
                              boost::numeric::square(v[2]));
}
}  // namespace afsmc
