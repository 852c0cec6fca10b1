#pragma once
// GradInterval<N>: a centred-form number for enclosures over a box X with centre c. It carries
//   c  an interval enclosing the value at the centre (the function evaluated on the point c),
//   v  an interval enclosing the values over X,
//   g  interval enclosures of the N partial derivatives over X (forward mode),
// and after every operation tightens v to v ∩ (c + Σ_j g_j (X_j − c_j)) (the mean-value form of that
// intermediate). The natural interval extension alone loses every cancellation the code does not spell out
// (e = (q + e) − q inside the law, M M⁻¹ in the loop); the centred form at every node keeps them to first
// order, and the gradients are then computed from tight values too.
// Sparsity: `nz` marks the derivatives that may be non-zero; every other g_j is exactly 0 (the intermediate
// does not depend on x_j) and is skipped, not added. Adding an exact 0 needs no rounding, while the outward
// rounding of [0, 0] + [0, 0] would give [−2⁻¹⁰⁷⁴, 2⁻¹⁰⁷⁴] and end the sparsity; most intermediates of the
// closed loop depend on a few of the 22 variables (λ_i on e_i, ė_i; M on q_3 and the deviations).
// Kinks (max, min, abs, the clamp of sat) take the hull of the branch derivatives: that encloses Clarke's
// generalised gradient, for which the mean-value inclusion still holds (Lebourg's theorem). Jumps (sign,
// or the derivative part of a Dual at a kink) lose their derivatives (entire): no mean-value form exists
// across a jump, and v is then the natural extension.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "common/dual.hpp"
#include "common/scalar.hpp"

namespace afsmc::certify {

inline Interval entire() { return Interval::whole(); }
inline bool bounded(const Interval& x) { return std::isfinite(x.lower()) && std::isfinite(x.upper()); }

using VariableMask = std::uint32_t;

// f(j) for every variable j in `mask`, in increasing order.
template <class F>
void each_variable(VariableMask mask, F f) {
  for (; mask != 0; mask &= mask - 1) f(std::countr_zero(mask));
}

// The box as deviations from its centre, X_j − c_j, and which of them are not zero (`active`: only those
// carry derivatives).
template <int N>
struct Deviations {
  static_assert(N <= 32, "a VariableMask holds 32 variables");
  std::array<Interval, N> dx;
  VariableMask active = 0;
  // Sets X_j − c_j and marks j active when the side has a width.
  void set(int j, const Interval& side, double centre) {
    dx[j] = side - Interval(centre);
    if (side.upper() > side.lower()) active |= VariableMask{1} << j;
  }
};

// c + Σ_{j ∈ nz} g_j·dx_j, the same bits as Interval's * and += term by term (tests/test_certify_rounding.cpp
// compares them): where every dx_j straddles 0 and the bounds are finite, a product's extremes are g_lo·dx_hi
// or g_hi·dx_lo (lower) and g_lo·dx_lo or g_hi·dx_hi (upper), rounding to nearest is monotone, so two of the
// four products and no branch on the signs are needed; anything else takes the term-by-term path. The centred
// form was a third of the time of the trajectory certificates.
template <int N>
Interval centred_form(const Interval& c, const std::array<Interval, N>& g, VariableMask nz,
                      const std::array<Interval, N>& dx) {
  double lo = c.lower(), hi = c.upper();
  bool plain = lo <= hi;
  for (VariableMask m = nz; m != 0 && plain; m &= m - 1) {
    const int j = std::countr_zero(m);
    const double gl = g[j].lower(), gu = g[j].upper(), dl = dx[j].lower(), du = dx[j].upper();
    double pl = 0.0, pu = 0.0;  // a point 0 factor: Interval's exact [0, 0]
    if (!((gl == 0.0 && gu == 0.0) || (dl == 0.0 && du == 0.0))) {
      pl = std::min(gl * du, gu * dl);
      pu = std::max(gl * dl, gu * du);
      plain = gl <= gu && dl <= 0.0 && du >= 0.0 && std::isfinite(gl) && std::isfinite(gu) && std::isfinite(dl) &&
              std::isfinite(du) && std::isfinite(pl) && std::isfinite(pu);
      pl -= OutwardRounding::step(pl);
      pu += OutwardRounding::step(pu);
    }
    lo = OutwardRounding::down(lo + pl);
    hi = OutwardRounding::up(hi + pu);
  }
  if (plain) return Interval(lo, hi, true);
  Interval r = c;
  each_variable(nz, [&](int j) { r += g[j] * dx[j]; });
  return r;
}

template <int N>
struct GradInterval {
  Interval c{0.0};
  Interval v{0.0};
  std::array<Interval, N> g;
  const Deviations<N>* box = nullptr;  // null for constants (zero gradient)
  VariableMask nz = 0;                 // j ∉ nz: g_j is exactly 0; nz ⊆ box->active

  GradInterval() { g.fill(Interval(0.0)); }
  GradInterval(double x) : c(x), v(x) { g.fill(Interval(0.0)); }  // NOLINT: constants promote, as for any scalar
  // Variable j of the box: value X_j (centre c_j), derivative e_j (none when X_j is a point).
  static GradInterval variable(const Interval& x, double centre, int j, const Deviations<N>* box) {
    GradInterval r(centre);
    r.v = x;
    r.box = box;
    r.nz = box->active & (VariableMask{1} << j);
    if (r.nz) r.g[j] = Interval(1.0);
    return r;
  }

  // Every derivative an enclosure of all reals (across a jump).
  void lose_derivatives() {
    if (!box) return;
    nz = box->active;
    each_variable(nz, [&](int j) { g[j] = entire(); });
  }
  void tighten() {
    if (!box) return;
    const Interval m = centred_form<N>(c, g, nz, box->dx);
    if (!bounded(m)) return;
    if (!bounded(v)) {
      v = m;
      return;
    }
    const Interval both = boost::numeric::intersect(v, m);
    // Both enclose the range, so they cannot be disjoint; if rounding ever made them so, fail closed.
    v = boost::numeric::empty(both) ? entire() : both;
  }

  GradInterval& operator+=(const GradInterval& o) {
    if (!box) box = o.box;
    c += o.c;
    v += o.v;
    each_variable(nz & o.nz, [&](int j) { g[j] += o.g[j]; });
    each_variable(o.nz & ~nz, [&](int j) { g[j] = o.g[j]; });
    nz |= o.nz;
    tighten();
    return *this;
  }
  GradInterval& operator-=(const GradInterval& o) {
    if (!box) box = o.box;
    c -= o.c;
    v -= o.v;
    each_variable(nz & o.nz, [&](int j) { g[j] -= o.g[j]; });
    each_variable(o.nz & ~nz, [&](int j) { g[j] = -o.g[j]; });
    nz |= o.nz;
    tighten();
    return *this;
  }
  GradInterval& operator*=(const GradInterval& o) {
    if (!box) box = o.box;
    each_variable(nz & o.nz, [&](int j) { g[j] = g[j] * o.v + v * o.g[j]; });
    each_variable(nz & ~o.nz, [&](int j) { g[j] = g[j] * o.v; });
    each_variable(o.nz & ~nz, [&](int j) { g[j] = v * o.g[j]; });
    nz |= o.nz;
    c *= o.c;
    v *= o.v;
    tighten();
    return *this;
  }
  GradInterval& operator/=(const GradInterval& o) {
    if (!box) box = o.box;
    const Interval q = v / o.v;
    each_variable(nz & o.nz, [&](int j) { g[j] = (g[j] - q * o.g[j]) / o.v; });
    each_variable(nz & ~o.nz, [&](int j) { g[j] = g[j] / o.v; });
    each_variable(o.nz & ~nz, [&](int j) { g[j] = -(q * o.g[j]) / o.v; });
    nz |= o.nz;
    c /= o.c;
    v = q;
    tighten();
    return *this;
  }
  GradInterval& operator*=(double k) {
    const Interval ki(k);
    c *= ki;
    v *= ki;
    each_variable(nz, [&](int j) { g[j] *= ki; });
    return *this;
  }
};

template <int N>
GradInterval<N> operator+(GradInterval<N> a, const GradInterval<N>& b) {
  return a += b;
}
template <int N>
GradInterval<N> operator-(GradInterval<N> a, const GradInterval<N>& b) {
  return a -= b;
}
template <int N>
GradInterval<N> operator*(GradInterval<N> a, const GradInterval<N>& b) {
  return a *= b;
}
template <int N>
GradInterval<N> operator/(GradInterval<N> a, const GradInterval<N>& b) {
  return a /= b;
}
template <int N>
GradInterval<N> operator-(GradInterval<N> a) {
  a.c = -a.c;
  a.v = -a.v;
  each_variable(a.nz, [&](int j) { a.g[j] = -a.g[j]; });
  return a;
}
template <int N>
GradInterval<N> operator+(const GradInterval<N>& a) {
  return a;
}
template <int N>
GradInterval<N> operator+(GradInterval<N> a, double b) {
  return a += GradInterval<N>(b);
}
template <int N>
GradInterval<N> operator+(double b, GradInterval<N> a) {
  return a += GradInterval<N>(b);
}
template <int N>
GradInterval<N> operator-(GradInterval<N> a, double b) {
  return a -= GradInterval<N>(b);
}
template <int N>
GradInterval<N> operator-(double b, const GradInterval<N>& a) {
  return GradInterval<N>(b) - a;
}
template <int N>
GradInterval<N> operator*(GradInterval<N> a, double b) {
  return a *= b;
}
template <int N>
GradInterval<N> operator*(double b, GradInterval<N> a) {
  return a *= b;
}
template <int N>
GradInterval<N> operator/(const GradInterval<N>& a, double b) {
  return a / GradInterval<N>(b);
}
template <int N>
GradInterval<N> operator/(double b, const GradInterval<N>& a) {
  return GradInterval<N>(b) / a;
}

// f(a): fc = f(a.c), fv = f(a.v), dv ⊇ f'(a.v).
template <int N>
GradInterval<N> chain(const GradInterval<N>& a, const Interval& fc, const Interval& fv, const Interval& dv) {
  GradInterval<N> r(0.0);
  r.c = fc;
  r.v = fv;
  r.box = a.box;
  r.nz = a.nz;
  each_variable(a.nz, [&](int j) { r.g[j] = dv * a.g[j]; });
  r.tighten();
  return r;
}
template <int N>
GradInterval<N> exp(const GradInterval<N>& a) {
  const Interval e = boost::numeric::exp(a.v);
  return chain(a, boost::numeric::exp(a.c), e, e);
}
template <int N>
GradInterval<N> sin(const GradInterval<N>& a) {
  return chain(a, boost::numeric::sin(a.c), boost::numeric::sin(a.v), boost::numeric::cos(a.v));
}
template <int N>
GradInterval<N> cos(const GradInterval<N>& a) {
  return chain(a, boost::numeric::cos(a.c), boost::numeric::cos(a.v), Interval(-boost::numeric::sin(a.v)));
}
template <int N>
GradInterval<N> tanh(const GradInterval<N>& a) {
  const Interval t = boost::numeric::tanh(a.v);
  return chain(a, boost::numeric::tanh(a.c), t, Interval(1.0) - boost::numeric::square(t));
}
// √ has no bounded derivative at 0: a box reaching 0 gets no gradient (natural extension only).
template <int N>
GradInterval<N> sqrt(const GradInterval<N>& a) {
  const Interval r = boost::numeric::sqrt(a.v);
  if (!(r.lower() > 0)) return chain(a, boost::numeric::sqrt(a.c), r, entire());
  return chain(a, boost::numeric::sqrt(a.c), r, Interval(1.0) / (Interval(2.0) * r));
}

// The hull of two branches as a continuous function (a kink): values, centre values, derivatives.
template <int N>
GradInterval<N> hull_of(const GradInterval<N>& a, const GradInterval<N>& b) {
  GradInterval<N> r(0.0);
  r.box = a.box ? a.box : b.box;
  r.c = boost::numeric::hull(a.c, b.c);
  r.v = boost::numeric::hull(a.v, b.v);
  r.nz = a.nz | b.nz;  // an absent g_j is [0, 0], a branch derivative like any other
  each_variable(r.nz, [&](int j) { r.g[j] = boost::numeric::hull(a.g[j], b.g[j]); });
  return r;
}
// A value known to lie in h (e.g. a convex combination of known constants): range and centre value
// narrowed, the derivatives unchanged.
template <int N>
GradInterval<N> enclosure_within(GradInterval<N> a, const Interval& h) {
  a.v = enclosure_within(a.v, h);
  a.c = enclosure_within(a.c, h);
  return a;
}
// Across a jump: values only.
template <int N>
GradInterval<N> jump_hull(const GradInterval<N>& a, const GradInterval<N>& b) {
  GradInterval<N> r = hull_of(a, b);
  r.lose_derivatives();
  return r;
}
// Kinks: the branch the whole box agrees on (tie rules of the double code, see common/dual.hpp), else the
// continuous hull of values and of branch derivatives, the value bounds taken by the interval operation
// (its centre value c and value v).
template <int N>
GradInterval<N> kink_hull(const GradInterval<N>& a, const GradInterval<N>& b, const Interval& c, const Interval& v) {
  GradInterval<N> r = hull_of(a, b);
  r.c = c;
  r.v = v;
  r.tighten();
  return r;
}
template <int N>
GradInterval<N> enclosure_max(const GradInterval<N>& a, const GradInterval<N>& b) {
  if (a.v.lower() >= b.v.upper()) return a;
  if (b.v.lower() > a.v.upper()) return b;
  return kink_hull(a, b, boost::numeric::max(a.c, b.c), boost::numeric::max(a.v, b.v));
}
template <int N>
GradInterval<N> enclosure_min(const GradInterval<N>& a, const GradInterval<N>& b) {
  if (a.v.upper() <= b.v.lower()) return a;
  if (b.v.upper() < a.v.lower()) return b;
  return kink_hull(a, b, boost::numeric::min(a.c, b.c), boost::numeric::min(a.v, b.v));
}
// x²: the product, with its value cut to the non-negative square of the value (x·x alone is not
// non-negative where x straddles 0).
template <int N>
GradInterval<N> enclosure_square(const GradInterval<N>& a) {
  GradInterval<N> r = a * a;
  r.c = boost::numeric::square(a.c);
  r.v = boost::numeric::intersect(r.v, boost::numeric::square(a.v));
  return r;
}
template <int N>
GradInterval<N> enclosure_abs(const GradInterval<N>& a) {
  if (a.v.lower() >= 0) return a;
  if (a.v.upper() < 0) return -a;
  return kink_hull(a, -a, boost::numeric::abs(a.c), boost::numeric::abs(a.v));
}
template <int N>
GradInterval<N> enclosure_sign(const GradInterval<N>& a) {
  if (a.v.lower() > 0) return GradInterval<N>(1.0);
  if (a.v.upper() < 0) return GradInterval<N>(-1.0);
  if (a.v.lower() == 0 && a.v.upper() == 0) return GradInterval<N>(0.0);
  GradInterval<N> r(0.0);
  r.box = a.box;
  r.c = sign_of(a.c);
  r.v = Interval(-1.0, 1.0);
  r.lose_derivatives();
  return r;
}

// ‖v‖₂ with a bounded gradient where v may vanish: ∂‖v‖/∂x_j = Σ_i u_i ∂v_i/∂x_j with u = v/‖v‖ a unit
// vector where v ≠ 0 and, at v = 0, in the unit ball (Clarke's gradient of the norm), so each u_i lies in
// [−1, 1], intersected with V_i/‖V‖ when the box keeps v away from 0. √ of the sum alone has no bounded
// derivative at 0 and would leave every box around e = 0 to the natural extension.
template <int N>
GradInterval<N> enclosure_norm(const Vec3<GradInterval<N>>& v) {
  GradInterval<N> r(0.0);
  r.box = v[0].box ? v[0].box : (v[1].box ? v[1].box : v[2].box);
  auto norm_of = [](const Interval& a, const Interval& b, const Interval& c) {
    return boost::numeric::sqrt(boost::numeric::square(a) + boost::numeric::square(b) + boost::numeric::square(c));
  };
  r.c = norm_of(v[0].c, v[1].c, v[2].c);
  r.v = norm_of(v[0].v, v[1].v, v[2].v);
  std::array<Interval, 3> u;
  for (int i = 0; i < 3; ++i) {
    u[i] = Interval(-1.0, 1.0);
    if (r.v.lower() > 0) u[i] = boost::numeric::intersect(u[i], v[i].v / r.v);
  }
  r.nz = v[0].nz | v[1].nz | v[2].nz;
  each_variable(r.nz, [&](int j) {
    bool first = true;
    for (int i = 0; i < 3; ++i) {
      if (!(v[i].nz >> j & 1)) continue;
      r.g[j] = first ? u[i] * v[i].g[j] : r.g[j] + u[i] * v[i].g[j];
      first = false;
    }
  });
  r.tighten();
  return r;
}

template <int N>
Interval value_range(const GradInterval<N>& x) {
  return x.v;
}
template <int N>
double value_of(const GradInterval<N>& x) {
  return boost::numeric::median(x.v);
}

}  // namespace afsmc::certify

namespace afsmc {
template <int N>
struct is_enclosure<certify::GradInterval<N>> : std::true_type {};
}  // namespace afsmc

namespace Eigen {
template <int N>
struct NumTraits<afsmc::certify::GradInterval<N>>
    : afsmc::detail::DoubleBasedNumTraits<afsmc::certify::GradInterval<N>, N> {};
}  // namespace Eigen
