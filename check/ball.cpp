#include "check/ball.hpp"

#include <cmath>
#include <sstream>

#include "common/special_values.hpp"

namespace afsmc::check {

namespace {

// An arf_t for the duration of a scope.
struct Arf {
  arf_t v;
  Arf() { arf_init(v); }
  explicit Arf(double d) {
    arf_init(v);
    arf_set_d(v, d);
  }
  ~Arf() { detail::clear(v); }
  Arf(const Arf&) = delete;
  Arf& operator=(const Arf&) = delete;
};

void set_whole(Ball& b) {
  arf_neg_inf(b.lo());
  arf_pos_inf(b.hi());
}

// An end point is NaN only after an indeterminate operation (inf − inf, 0·inf): then nothing is known.
void settle(Ball& b) {
  if (arf_is_nan(b.lo()) || arf_is_nan(b.hi())) set_whole(b);
}

using ArbUnary = void (*)(arb_t, const arb_t, slong);

// f at a point `p` (an end point, exact): Arb's rigorous ball around f(p), whose bounds go to `lo`/`hi`.
void at_point(ArbUnary f, arf_srcptr p, arf_ptr lo, arf_ptr hi) {
  arb_t x, y;
  arb_init(x);
  arb_init(y);
  arb_set_arf(x, p);
  f(y, x, kPrecision);
  if (lo) arb_get_lbound_arf(lo, y, kPrecision);
  if (hi) arb_get_ubound_arf(hi, y, kPrecision);
  arb_clear(x);
  arb_clear(y);
}

// An f non-decreasing in both arguments and exact on arf (max, min): applied to the lower ends and to the upper.
Ball end_by_end(void (*f)(arf_ptr, arf_srcptr, arf_srcptr), const Ball& a, const Ball& b) {
  if (!a.finite() || !b.finite()) return Ball::whole();
  Ball r;
  f(r.lo(), a.lo(), b.lo());
  f(r.hi(), a.hi(), b.hi());
  return r;
}

// A non-decreasing f: [f(lo) rounded down, f(hi) rounded up].
Ball increasing(ArbUnary f, const Ball& x) {
  if (!x.finite()) return Ball::whole();
  Ball r;
  at_point(f, x.lo(), r.lo(), nullptr);
  at_point(f, x.hi(), nullptr, r.hi());
  settle(r);
  return r;
}

// f on the whole interval by Arb's ball function (sin, cos: |f'| ≤ 1, so its radius propagation is tight).
Ball by_arb(ArbUnary f, const Ball& x) {
  if (!x.finite()) return Ball::whole();
  Ball r;
  arb_t b, y;
  arb_init(b);
  arb_init(y);
  arb_set_interval_arf(b, x.lo(), x.hi(), kPrecision);
  f(y, b, kPrecision);
  arb_get_lbound_arf(r.lo(), y, kPrecision);
  arb_get_ubound_arf(r.hi(), y, kPrecision);
  arb_clear(b);
  arb_clear(y);
  settle(r);
  return r;
}

}  // namespace

Ball Ball::between(double lo, double hi) {
  if (!(lo <= hi)) return whole();
  Ball r;
  arf_set_d(r.lo_, lo);
  arf_set_d(r.hi_, hi);
  return r;
}

Ball Ball::whole() {
  Ball r;
  set_whole(r);
  return r;
}

double Ball::lower() const {
  if (!finite()) return -kInf;
  return arf_get_d(lo_, ARF_RND_FLOOR);
}

double Ball::upper() const {
  if (!finite()) return kInf;
  return arf_get_d(hi_, ARF_RND_CEIL);
}

double Ball::mid() const {
  if (!finite()) return kNaN;
  Arf m;
  arf_add(m.v, lo_, hi_, kPrecision, ARF_RND_NEAR);
  arf_mul_2exp_si(m.v, m.v, -1);
  return arf_get_d(m.v, ARF_RND_NEAR);
}

bool Ball::contains(double v) const {
  Arf a(v);
  return finite() ? arf_cmp(lo_, a.v) <= 0 && arf_cmp(a.v, hi_) <= 0 : true;
}

std::string Ball::text() const {
  std::ostringstream o;
  o.precision(17);
  o << "[" << lower() << ", " << upper() << "]";
  return o.str();
}

Ball& Ball::operator+=(const Ball& o) {
  arf_add(lo_, lo_, o.lo_, kPrecision, ARF_RND_FLOOR);
  arf_add(hi_, hi_, o.hi_, kPrecision, ARF_RND_CEIL);
  settle(*this);
  return *this;
}

Ball& Ball::operator-=(const Ball& o) {
  Arf l;
  arf_sub(l.v, lo_, o.hi_, kPrecision, ARF_RND_FLOOR);
  arf_sub(hi_, hi_, o.lo_, kPrecision, ARF_RND_CEIL);
  arf_swap(lo_, l.v);
  settle(*this);
  return *this;
}

Ball& Ball::operator*=(const Ball& o) {
  if (!finite() || !o.finite()) {
    // 0 · inf is indeterminate: only an exact 0 times anything stays 0.
    if (exactly_zero() || o.exactly_zero()) *this = Ball(0.0);
    else set_whole(*this);
    return *this;
  }
  // By the signs of the factors (−1 ≤ 0, +1 ≥ 0, 0 across 0): the two end products that bound the product,
  // each rounded outward; only across 0 × across 0 needs all four.
  const auto sign = [](const arf_struct* l, const arf_struct* h) {
    return arf_sgn(l) >= 0 ? 1 : arf_sgn(h) <= 0 ? -1 : 0;
  };
  const int sa = sign(lo_, hi_), sb = sign(o.lo_, o.hi_);
  Arf lo, hi;
  const auto ends = [&](const arf_struct* l1, const arf_struct* l2, const arf_struct* h1, const arf_struct* h2) {
    arf_mul(lo.v, l1, l2, kPrecision, ARF_RND_FLOOR);
    arf_mul(hi.v, h1, h2, kPrecision, ARF_RND_CEIL);
  };
  const arf_struct *al = lo_, *ah = hi_, *bl = o.lo_, *bh = o.hi_;
  if (sa == 1 && sb == 1) ends(al, bl, ah, bh);
  else if (sa == 1 && sb == -1) ends(ah, bl, al, bh);
  else if (sa == -1 && sb == 1) ends(al, bh, ah, bl);
  else if (sa == -1 && sb == -1) ends(ah, bh, al, bl);
  else if (sa == 1) ends(ah, bl, ah, bh);
  else if (sa == -1) ends(al, bh, al, bl);
  else if (sb == 1) ends(al, bh, ah, bh);
  else if (sb == -1) ends(ah, bl, al, bl);
  else {
    Arf p;
    ends(al, bh, al, bl);
    arf_mul(p.v, ah, bl, kPrecision, ARF_RND_FLOOR);
    if (arf_cmp(p.v, lo.v) < 0) arf_swap(lo.v, p.v);
    arf_mul(p.v, ah, bh, kPrecision, ARF_RND_CEIL);
    if (arf_cmp(p.v, hi.v) > 0) arf_swap(hi.v, p.v);
  }
  arf_swap(lo_, lo.v);
  arf_swap(hi_, hi.v);
  return *this;
}

Ball& Ball::operator/=(const Ball& o) {
  if (o.contains_zero() || !finite()) {
    set_whole(*this);  // across 0 nothing is known
    return *this;
  }
  Ball r;  // 1/o = [1/hi, 1/lo] (o has one sign)
  Arf one;
  arf_one(one.v);
  arf_div(r.lo_, one.v, o.hi_, kPrecision, ARF_RND_FLOOR);
  arf_div(r.hi_, one.v, o.lo_, kPrecision, ARF_RND_CEIL);
  return *this *= r;
}

Ball operator-(const Ball& a) {
  Ball r;
  arf_neg(r.lo(), a.hi());
  arf_neg(r.hi(), a.lo());
  return r;
}

Ball exp(const Ball& x) { return increasing(arb_exp, x); }
Ball tanh(const Ball& x) { return increasing(arb_tanh, x); }
Ball log(const Ball& x) { return x.positive() ? increasing(arb_log, x) : Ball::whole(); }
Ball sqrt(const Ball& x) { return x.nonnegative() ? increasing(arb_sqrt, x) : Ball::whole(); }
Ball sin(const Ball& x) { return by_arb(arb_sin, x); }
Ball cos(const Ball& x) { return by_arb(arb_cos, x); }
Ball abs(const Ball& x) { return enclosure_abs(x); }

Ball enclosure_max(const Ball& a, const Ball& b) { return end_by_end(arf_max, a, b); }
Ball enclosure_min(const Ball& a, const Ball& b) { return end_by_end(arf_min, a, b); }

Ball enclosure_abs(const Ball& a) {
  if (a.nonnegative()) return a;
  if (a.nonpositive()) return -a;
  if (!a.finite()) return Ball::whole();
  Ball r;
  arf_zero(r.lo());
  Arf m;
  arf_neg(m.v, a.lo());
  arf_max(r.hi(), m.v, a.hi());
  return r;
}

Ball enclosure_square(const Ball& a) {
  if (a.nonnegative()) return a * a;
  if (a.nonpositive()) return -a * -a;
  if (!a.finite()) return Ball::whole();
  const Ball m = enclosure_abs(a);
  Ball r;
  arf_zero(r.lo());
  arf_mul(r.hi(), m.hi(), m.hi(), kPrecision, ARF_RND_CEIL);
  return r;
}

Ball enclosure_sign(const Ball& a) {
  if (a.positive()) return Ball(1.0);
  if (a.negative()) return Ball(-1.0);
  if (a.exactly_zero()) return Ball(0.0);
  return Ball::between(-1.0, 1.0);
}

Ball enclosure_norm(const Vec3<Ball>& v) {
  Ball s = enclosure_square(v[0]);
  s += enclosure_square(v[1]);
  s += enclosure_square(v[2]);
  if (!s.finite()) return Ball::whole();
  if (arf_sgn(s.lo()) < 0) arf_zero(s.lo());  // a sum of squares: its true values are ≥ 0
  return sqrt(s);
}

Ball hull(const Ball& a, const Ball& b) {
  if (!a.finite() || !b.finite()) return Ball::whole();
  Ball r;
  arf_min(r.lo(), a.lo(), b.lo());
  arf_max(r.hi(), a.hi(), b.hi());
  return r;
}

Ball jump_hull(const Ball& a, const Ball& b) { return hull(a, b); }

bool intersect(const Ball& a, const Ball& b, Ball& out) {
  if (!a.finite()) {
    out = b;
    return true;
  }
  if (!b.finite()) {
    out = a;
    return true;
  }
  Ball r;
  arf_max(r.lo(), a.lo(), b.lo());
  arf_min(r.hi(), a.hi(), b.hi());
  if (arf_cmp(r.lo(), r.hi()) > 0) return false;
  out = std::move(r);
  return true;
}

Ball enclosure_within(const Ball& a, const Interval& h) {
  Ball r;
  if (!intersect(a, Ball::between(h.lower(), h.upper()), r)) return a;  // fail wide, not narrow
  return r;
}

Interval value_range(const Ball& a) {
  if (!a.finite()) return Interval::whole();
  return Interval(a.lower(), a.upper());
}

}  // namespace afsmc::check
