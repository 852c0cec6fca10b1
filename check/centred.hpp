#pragma once
// Centred<N>: the checker's enclosure of a function of N variables over a box X with centre x̂, on its balls
// (check/ball.hpp). It carries
//   at    a ball around the value at the centre point x̂,
//   over  a ball around every value over X,
//   d     balls around ∂/∂x_j over X (forward mode), for the variables j it may depend on (sorted by j; every
//         other partial is exactly 0),
// and after every operation narrows `over` to its intersection with the mean-value form
//   at + Σ_j d_j (X_j − x̂_j),
// which holds for every intermediate (for kinks with the hull of the branch derivatives, an enclosure of
// Clarke's generalised gradient: Lebourg's mean-value theorem). Across a jump (sign) the derivatives are
// unknown: every d_j becomes the whole line and `over` is the natural extension.
// The checker's own implementation, on its own arithmetic: nothing here is shared with the branch-and-bound's
// centred form (certify/grad_interval.hpp), whose results it re-verifies.
#include <array>
#include <bit>
#include <boost/container/small_vector.hpp>
#include <cstdint>

#include "check/ball.hpp"

namespace afsmc::check {

using Dependence = std::uint32_t;  // bit j: may depend on x_j

// The box as the checker sees it: X_j − x̂_j per variable, and which sides have a width.
template <int N>
struct Frame {
  static_assert(N <= 32, "a Dependence holds 32 variables");
  std::array<Ball, N> offset;  // X_j − x̂_j
  Dependence wide = 0;         // sides of non-zero width
};

template <class F>
void for_each_bit(Dependence m, F f) {
  while (m != 0) {
    f(std::countr_zero(m));
    m &= m - 1;
  }
}

struct Partial {
  int j = 0;
  Ball d;
};
using Partials = boost::container::small_vector<Partial, 6>;

// The partials of two operands side by side, by variable: f(j, a_j or null, b_j or null) for every j of either.
// A non-const `a` hands its balls out mutable, for an operator that updates its own partials in place.
template <class A, class B, class F>
void merge(A& a, B& b, F f) {
  std::size_t i = 0, k = 0;
  while (i < a.size() || k < b.size()) {
    if (k == b.size() || (i < a.size() && a[i].j < b[k].j)) {
      f(a[i].j, &a[i].d, nullptr);
      ++i;
    } else if (i == a.size() || b[k].j < a[i].j) {
      f(b[k].j, nullptr, &b[k].d);
      ++k;
    } else {
      f(a[i].j, &a[i].d, &b[k].d);
      ++i;
      ++k;
    }
  }
}

template <int N>
struct Centred {
  Ball at{0.0};
  Ball over{0.0};
  Partials d;
  const Frame<N>* frame = nullptr;

  Centred() = default;
  Centred(double x) : at(x), over(x) {}  // NOLINT: constants promote, as for any scalar

  // Variable j over `side` (centre x̂_j), derivative 1 (none for a zero-width side).
  static Centred variable(const Ball& side, double centre, int j, const Frame<N>* frame) {
    Centred r(centre);
    r.over = side;
    r.frame = frame;
    if (frame->wide >> j & 1) r.d.push_back({j, Ball(1.0)});
    return r;
  }

  Dependence deps() const {
    Dependence m = 0;
    for (const Partial& p : d) m |= Dependence{1} << p.j;
    return m;
  }
  void adopt(const Centred& o) {
    if (!frame) frame = o.frame;
  }
  // The mean-value form of this intermediate, intersected with its natural extension.
  void narrow() {
    if (!frame) return;
    Ball m = at;
    for (const Partial& p : d) m += p.d * frame->offset[static_cast<std::size_t>(p.j)];
    if (!m.finite()) return;
    if (!over.finite()) {
      over = m;
      return;
    }
    Ball both;
    // Both enclose the range: disjoint only if something is wrong, and then nothing is known.
    over = intersect(over, m, both) ? both : Ball::whole();
  }
  void forget_derivatives() {
    if (!frame) return;
    d.clear();
    for_each_bit(frame->wide, [&](int j) { d.push_back({j, Ball::whole()}); });
  }

  // The operators build the merged partials from their own, moved (each ball is written once, as in a + b);
  // a ball of `o` is read before the one of this at the same j is changed, so x op= x holds too.
  Centred& operator+=(const Centred& o) {
    adopt(o);
    Partials r;
    merge(d, o.d, [&](int j, Ball* a, const Ball* b) {
      if (!a) return r.push_back({j, *b});
      if (b) *a += *b;
      r.push_back({j, std::move(*a)});
    });
    d = std::move(r);
    at += o.at;
    over += o.over;
    narrow();
    return *this;
  }
  Centred& operator-=(const Centred& o) {
    adopt(o);
    Partials r;
    merge(d, o.d, [&](int j, Ball* a, const Ball* b) {
      if (!a) return r.push_back({j, -*b});
      if (b) *a -= *b;
      r.push_back({j, std::move(*a)});
    });
    d = std::move(r);
    at -= o.at;
    over -= o.over;
    narrow();
    return *this;
  }
  Centred& operator*=(const Centred& o) {
    adopt(o);
    // (uv)' = u'v + uv', both over the box.
    Partials r;
    merge(d, o.d, [&](int j, Ball* a, const Ball* b) {
      if (!a) return r.push_back({j, over * *b});
      const Ball uv = b ? over * *b : Ball(0.0);  // before *a changes: when o is this, *b is *a
      *a *= o.over;
      if (b) *a += uv;
      r.push_back({j, std::move(*a)});
    });
    d = std::move(r);
    at *= o.at;
    over *= o.over;
    narrow();
    return *this;
  }
  Centred& operator/=(const Centred& o) {
    adopt(o);
    const Ball q = over / o.over;
    // (u/v)' = (u' − (u/v) v')/v.
    Partials r;
    merge(d, o.d, [&](int j, Ball* a, const Ball* b) {
      if (!a) return r.push_back({j, -(q * *b) / o.over});
      if (b) *a -= q * *b;  // the product is formed before *a changes
      *a /= o.over;
      r.push_back({j, std::move(*a)});
    });
    d = std::move(r);
    at /= o.at;
    over = q;
    narrow();
    return *this;
  }
};

template <int N>
Centred<N> operator+(Centred<N> a, const Centred<N>& b) {
  a += b;
  return a;
}
template <int N>
Centred<N> operator-(Centred<N> a, const Centred<N>& b) {
  a -= b;
  return a;
}
template <int N>
Centred<N> operator*(Centred<N> a, const Centred<N>& b) {
  a *= b;
  return a;
}
template <int N>
Centred<N> operator/(Centred<N> a, const Centred<N>& b) {
  a /= b;
  return a;
}
template <int N>
Centred<N> operator-(Centred<N> a) {
  a.at = -a.at;
  a.over = -a.over;
  for (Partial& p : a.d) p.d = -p.d;
  return a;
}
template <int N>
Centred<N> operator+(const Centred<N>& a) {
  return a;
}
// A double factor or term: exact promotions; a factor scales value and partials (no narrowing needed).
template <int N>
Centred<N> scaled(Centred<N> a, double k) {
  const Ball kb(k);
  a.at *= kb;
  a.over *= kb;
  for (Partial& p : a.d) p.d *= kb;
  return a;
}
template <int N>
Centred<N> operator+(Centred<N> a, double b) {
  a += Centred<N>(b);
  return a;
}
template <int N>
Centred<N> operator+(double b, Centred<N> a) {
  a += Centred<N>(b);
  return a;
}
template <int N>
Centred<N> operator-(Centred<N> a, double b) {
  a -= Centred<N>(b);
  return a;
}
template <int N>
Centred<N> operator-(double b, const Centred<N>& a) {
  return Centred<N>(b) - a;
}
template <int N>
Centred<N> operator*(const Centred<N>& a, double b) {
  return scaled(a, b);
}
template <int N>
Centred<N> operator*(double b, const Centred<N>& a) {
  return scaled(a, b);
}
template <int N>
Centred<N> operator/(Centred<N> a, double b) {
  a /= Centred<N>(b);
  return a;
}
template <int N>
Centred<N> operator/(double b, const Centred<N>& a) {
  return Centred<N>(b) / a;
}

// f(a) with value f(a.at), range f(a.over) and derivative f'(over)·a'.
template <int N>
Centred<N> apply(const Centred<N>& a, const Ball& at, const Ball& over, const Ball& slope) {
  Centred<N> r(0.0);
  r.at = at;
  r.over = over;
  r.frame = a.frame;
  r.d = a.d;
  for (Partial& p : r.d) p.d = slope * p.d;
  r.narrow();
  return r;
}
template <int N>
Centred<N> exp(const Centred<N>& a) {
  const Ball e = exp(a.over);
  return apply(a, exp(a.at), e, e);
}
template <int N>
Centred<N> sin(const Centred<N>& a) {
  return apply(a, sin(a.at), sin(a.over), cos(a.over));
}
template <int N>
Centred<N> cos(const Centred<N>& a) {
  return apply(a, cos(a.at), cos(a.over), -sin(a.over));
}
template <int N>
Centred<N> tanh(const Centred<N>& a) {
  const Ball t = tanh(a.over);
  return apply(a, tanh(a.at), t, Ball(1.0) - enclosure_square(t));
}
// √ has no bounded derivative at 0: where the range reaches it, no slope.
template <int N>
Centred<N> sqrt(const Centred<N>& a) {
  const Ball r = sqrt(a.over);
  return apply(a, sqrt(a.at), r, r.positive() ? Ball(1.0) / (Ball(2.0) * r) : Ball::whole());
}

// Two branches joined continuously (a kink): hull of values and of branch derivatives (an absent one is 0).
template <int N>
Centred<N> joined(const Centred<N>& a, const Centred<N>& b) {
  Centred<N> r(0.0);
  r.frame = a.frame ? a.frame : b.frame;
  r.at = hull(a.at, b.at);
  r.over = hull(a.over, b.over);
  merge(a.d, b.d, [&](int j, const Ball* x, const Ball* y) {
    r.d.push_back({j, hull(x ? *x : Ball(0.0), y ? *y : Ball(0.0))});
  });
  return r;
}
// Where the box straddles the kink: joined, with the centre value `at` and the range `over` of the operation.
template <int N>
Centred<N> joined_at_kink(const Centred<N>& a, const Centred<N>& b, const Ball& at, const Ball& over) {
  Centred<N> r = joined(a, b);
  r.at = at;
  r.over = over;
  r.narrow();
  return r;
}
template <int N>
Centred<N> enclosure_max(const Centred<N>& a, const Centred<N>& b) {
  if (a.over.lower() >= b.over.upper()) return a;
  if (b.over.lower() > a.over.upper()) return b;
  return joined_at_kink(a, b, enclosure_max(a.at, b.at), enclosure_max(a.over, b.over));
}
template <int N>
Centred<N> enclosure_min(const Centred<N>& a, const Centred<N>& b) {
  if (a.over.upper() <= b.over.lower()) return a;
  if (b.over.upper() < a.over.lower()) return b;
  return joined_at_kink(a, b, enclosure_min(a.at, b.at), enclosure_min(a.over, b.over));
}
template <int N>
Centred<N> enclosure_abs(const Centred<N>& a) {
  if (a.over.nonnegative()) return a;
  if (a.over.nonpositive()) return -a;
  return joined_at_kink(a, -a, enclosure_abs(a.at), enclosure_abs(a.over));
}
template <int N>
Centred<N> enclosure_square(const Centred<N>& a) {
  Centred<N> r = a * a;
  r.at = enclosure_square(a.at);
  Ball both;
  if (intersect(r.over, enclosure_square(a.over), both)) r.over = both;
  return r;
}
template <int N>
Centred<N> enclosure_sign(const Centred<N>& a) {
  if (a.over.positive()) return Centred<N>(1.0);
  if (a.over.negative()) return Centred<N>(-1.0);
  if (a.over.exactly_zero()) return Centred<N>(0.0);
  Centred<N> r(0.0);
  r.frame = a.frame;
  r.at = enclosure_sign(a.at);
  r.over = Ball::between(-1.0, 1.0);
  r.forget_derivatives();
  return r;
}
// ‖v‖₂: ∂‖v‖/∂x_j = Σ_i u_i ∂v_i/∂x_j with u in the unit ball (Clarke's gradient at v = 0), each u_i in
// [−1, 1], narrowed to v_i/‖v‖ where the box keeps v away from 0.
template <int N>
Centred<N> enclosure_norm(const Vec3<Centred<N>>& v) {
  Centred<N> r(0.0);
  r.frame = v[0].frame ? v[0].frame : (v[1].frame ? v[1].frame : v[2].frame);
  r.at = enclosure_norm(Vec3<Ball>(v[0].at, v[1].at, v[2].at));
  r.over = enclosure_norm(Vec3<Ball>(v[0].over, v[1].over, v[2].over));
  std::array<Ball, 3> u;
  for (int i = 0; i < 3; ++i) {
    u[i] = Ball::between(-1.0, 1.0);
    Ball n;
    if (r.over.positive() && intersect(u[i], v[i].over / r.over, n)) u[i] = n;
  }
  Partials acc;
  for (int i = 0; i < 3; ++i) {
    Partials next;
    merge(acc, v[i].d, [&](int j, const Ball* a, const Ball* b) {
      if (a && b) next.push_back({j, *a + u[i] * *b});
      else if (a) next.push_back({j, *a});
      else next.push_back({j, u[i] * *b});
    });
    acc = std::move(next);
  }
  r.d = std::move(acc);
  r.narrow();
  return r;
}
template <int N>
Centred<N> jump_hull(const Centred<N>& a, const Centred<N>& b) {
  Centred<N> r = joined(a, b);
  r.forget_derivatives();
  return r;
}
template <int N>
Centred<N> enclosure_within(Centred<N> a, const Interval& h) {
  a.over = enclosure_within(a.over, h);
  a.at = enclosure_within(a.at, h);
  return a;
}
template <int N>
Interval value_range(const Centred<N>& a) {
  return value_range(a.over);
}
template <int N>
double value_of(const Centred<N>& a) {
  return a.over.mid();
}

}  // namespace afsmc::check

namespace afsmc {
template <int N>
struct is_enclosure<check::Centred<N>> : std::true_type {};
template <int N>
struct uses_structured_forms<check::Centred<N>> : std::false_type {};
}  // namespace afsmc

namespace Eigen {
template <int N>
struct NumTraits<afsmc::check::Centred<N>> : afsmc::detail::DoubleBasedNumTraits<afsmc::check::Centred<N>, N> {};
}  // namespace Eigen
