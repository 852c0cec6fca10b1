#pragma once
// Ball: a real number enclosed by an interval [lo, hi] of FLINT/Arb floating-point numbers (arf_t, kPrecision
// bits), every operation rounded outward by Arb's directed rounding and every elementary function bounded by
// Arb's rigorous ball functions. It is the trusted base of the certificate checker (check/README.md): the
// branch-and-bound's own interval arithmetic (common/scalar.hpp, certify/grad_interval.hpp) decides nothing
// here. End points rather than Arb's midpoint-radius balls: a ball's radius has a 30-bit magnitude and its
// product of two wide balls overestimates by up to half the width, which left the checker 5·10⁻⁸ above the
// branch-and-bound's tightest leaf bounds however finely it cut them; 64-bit end points are not.
//
// Ball joins the enclosure protocol of common/scalar.hpp (is_enclosure, enclosure_max/min/abs/sign/square,
// enclosure_norm, value_range, jump_hull, enclosure_within), so the templated model, controller and closed
// loop evaluate on it unchanged. value_range and enclosure_within exchange bounds as the protocol's
// Interval; the checker only reads those two doubles (rounded outward from the end points) and compares them.
#include <arb.h>

#include <string>
#include <utility>

#include "common/scalar.hpp"

namespace afsmc::check {

// The working precision [bits] of every end point (a double is exact at ≥ 53).
inline constexpr slong kPrecision = 64;

namespace detail {
// An end point that owns no memory (its mantissa in place, a small exponent) is a plain struct: copied and
// cleared without a call into Arb. That is every end point of 64 bits; the others take Arb's own path.
inline bool owns_nothing(const arf_struct* x) { return !ARF_HAS_PTR(x) && !COEFF_IS_MPZ(ARF_EXP(x)); }
inline void init_copy(arf_ptr x, const arf_struct* o) {
  if (owns_nothing(o)) {
    *x = *o;
    return;
  }
  arf_init(x);
  arf_set(x, o);
}
inline void assign(arf_ptr x, const arf_struct* o) {
  if (owns_nothing(x) && owns_nothing(o)) *x = *o;
  else arf_set(x, o);
}
inline void clear(arf_ptr x) {
  if (!owns_nothing(x)) arf_clear(x);
}
}  // namespace detail

class Ball {
 public:
  Ball() {
    arf_init(lo_);
    arf_init(hi_);
  }
  Ball(double v) {  // NOLINT: constants promote, as for any scalar of the templated code
    arf_init(lo_);
    arf_init(hi_);
    arf_set_d(lo_, v);  // exact
    arf_set_d(hi_, v);
  }
  // Every real in [lo, hi] (NaN or lo > hi: every real).
  static Ball between(double lo, double hi);
  static Ball whole();
  Ball(const Ball& o) {
    detail::init_copy(lo_, o.lo_);
    detail::init_copy(hi_, o.hi_);
  }
  Ball(Ball&& o) noexcept {
    arf_init(lo_);
    arf_init(hi_);
    arf_swap(lo_, o.lo_);
    arf_swap(hi_, o.hi_);
  }
  Ball& operator=(const Ball& o) {
    if (this != &o) {
      detail::assign(lo_, o.lo_);
      detail::assign(hi_, o.hi_);
    }
    return *this;
  }
  Ball& operator=(Ball&& o) noexcept {
    arf_swap(lo_, o.lo_);
    arf_swap(hi_, o.hi_);
    return *this;
  }
  ~Ball() {
    detail::clear(lo_);
    detail::clear(hi_);
  }

  // A double ≤ every value (−inf when not finite), and one ≥ every value (+inf).
  double lower() const;
  double upper() const;
  double mid() const;  // the midpoint, rounded to nearest
  bool finite() const { return arf_is_finite(lo_) && arf_is_finite(hi_); }
  bool positive() const { return finite() && arf_sgn(lo_) > 0; }      // every value > 0
  bool negative() const { return finite() && arf_sgn(hi_) < 0; }      // every value < 0
  bool nonnegative() const { return finite() && arf_sgn(lo_) >= 0; }  // every value ≥ 0
  bool nonpositive() const { return finite() && arf_sgn(hi_) <= 0; }
  bool exactly_zero() const { return arf_is_zero(lo_) && arf_is_zero(hi_); }
  bool contains_zero() const { return !finite() || (arf_sgn(lo_) <= 0 && arf_sgn(hi_) >= 0); }
  bool is_point() const { return finite() && arf_equal(lo_, hi_); }
  bool contains(double v) const;
  std::string text() const;  // "[lower, upper]" for messages

  Ball& operator+=(const Ball& o);
  Ball& operator-=(const Ball& o);
  Ball& operator*=(const Ball& o);
  Ball& operator/=(const Ball& o);

  arf_srcptr lo() const { return lo_; }
  arf_srcptr hi() const { return hi_; }
  arf_ptr lo() { return lo_; }
  arf_ptr hi() { return hi_; }

 private:
  arf_t lo_, hi_;
};

// Each returns its by-value operand, moved (`return a += b` would copy the reference += returns).
inline Ball operator+(Ball a, const Ball& b) {
  a += b;
  return a;
}
inline Ball operator-(Ball a, const Ball& b) {
  a -= b;
  return a;
}
inline Ball operator*(Ball a, const Ball& b) {
  a *= b;
  return a;
}
inline Ball operator/(Ball a, const Ball& b) {
  a /= b;
  return a;
}
inline Ball operator+(Ball a, double b) { return std::move(a) + Ball(b); }
inline Ball operator+(double a, const Ball& b) { return Ball(a) + b; }
inline Ball operator-(Ball a, double b) { return std::move(a) - Ball(b); }
inline Ball operator-(double a, const Ball& b) { return Ball(a) - b; }
inline Ball operator*(Ball a, double b) { return std::move(a) * Ball(b); }
inline Ball operator*(double a, const Ball& b) { return Ball(a) * b; }
inline Ball operator/(Ball a, double b) { return std::move(a) / Ball(b); }
inline Ball operator/(double a, const Ball& b) { return Ball(a) / b; }
Ball operator-(const Ball& a);
inline Ball operator+(const Ball& a) { return a; }

Ball exp(const Ball& x);
Ball log(const Ball& x);  // every real where x may be ≤ 0
Ball sin(const Ball& x);
Ball cos(const Ball& x);
Ball tanh(const Ball& x);
Ball sqrt(const Ball& x);  // every real where x may be negative
Ball abs(const Ball& x);

// The enclosure protocol (common/scalar.hpp).
Ball enclosure_max(const Ball& a, const Ball& b);
Ball enclosure_min(const Ball& a, const Ball& b);
Ball enclosure_abs(const Ball& a);     // non-negative even where a straddles 0
Ball enclosure_square(const Ball& a);  // likewise
Ball enclosure_sign(const Ball& a);    // 1, −1, 0 where decided, else [−1, 1]
Ball enclosure_norm(const Vec3<Ball>& v);
Ball jump_hull(const Ball& a, const Ball& b);
Ball enclosure_within(const Ball& a, const Interval& h);  // a ∩ h; a itself if that is empty
Interval value_range(const Ball& a);                      // [lower, upper] as the protocol's bounds
inline double value_of(const Ball& a) { return a.mid(); }

// The hull of two balls (every value of either).
Ball hull(const Ball& a, const Ball& b);
// a ∩ b, or nothing when they are disjoint (false).
bool intersect(const Ball& a, const Ball& b, Ball& out);

}  // namespace afsmc::check

namespace afsmc {
template <>
struct is_enclosure<check::Ball> : std::true_type {};
// The checker evaluates the closed loop itself (check/loop.hpp): no structured form on Ball.
template <>
struct uses_structured_forms<check::Ball> : std::false_type {};
}  // namespace afsmc

namespace Eigen {
template <>
struct NumTraits<afsmc::check::Ball> : afsmc::detail::DoubleBasedNumTraits<afsmc::check::Ball> {};
}  // namespace Eigen
