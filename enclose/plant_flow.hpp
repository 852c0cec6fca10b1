#pragma once
// The plant's flow over one sample with the torque held, enclosed: y' = f(y) = [q̇, M⁻¹(τ − f_ext − h − F − G)]
// (eq. 1, model::Model::acceleration) with τ constant. Three pieces, each on any coefficient scalar:
//   - a-priori enclosure (Picard–Lindelöf): a box B with y0 + [0, h]·f(B) ⊆ B holds the solution from every
//     y0 for all t in [0, h];
//   - Taylor coefficients y_0..y_N of the solution, from the model evaluated on Taylor series;
//   - the step y(h) ∈ Σ_{j<N} y_j(y0) h^j + y_N(B) h^N (Lagrange remainder: the N-th coefficient over B).
// On Dual<Interval> the same code encloses the derivative of the flow along a direction (the variational
// equation is the derivative part of the right-hand side), so no derivative is typed.
#include <optional>

#include "common/dual.hpp"
#include "enclose/taylor.hpp"
#include "model/model.hpp"

namespace afsmc::enclose {

template <class S>
using Vec6 = Eigen::Matrix<S, 6, 1>;
using IVec6 = Vec6<Interval>;
using DualInterval = Dual<Interval>;

// f(y) (eq. 1).
template <class S>
Vec6<S> plant_rhs(const model::Model<S>& plant, const Vec6<S>& y, const Vec3<S>& tau, const Vec3<S>& fext) {
  const Vec3<S> q = y.template head<3>(), v = y.template tail<3>();
  const Vec3<S> a = plant.acceleration(plant.M(q), q, v, tau, fext);
  Vec6<S> f;
  f << v, a;
  return f;
}

// The Taylor coefficients of the solution from y0 with τ constant and f_ext(t) given as its series in time:
// one evaluation per coefficient, each at the order known so far.
template <class S, int N>
Vec6<Taylor<S, N>> solution_series(const model::Model<Taylor<S, N>>& plant, const Vec6<S>& y0, const Vec3<S>& tau,
                                   const Vec3<Taylor<S, N>>& f) {
  using TS = Taylor<S, N>;
  Vec6<TS> y;
  for (int i = 0; i < 6; ++i) {
    y[i] = TS(y0[i]);
    y[i].n = 0;
  }
  Vec3<TS> u;
  for (int i = 0; i < 3; ++i) u[i] = TS(tau[i]);
  for (int k = 0; k < N; ++k) {
    const Vec6<TS> dy = plant_rhs(plant, y, u, f);
    for (int i = 0; i < 6; ++i) {
      y[i].c[k + 1] = S(dy[i].c[k] / double(k + 1));
      y[i].n = k + 1;
    }
  }
  return y;
}

// Σ_{j<N} a_j h^j + r h^N (Horner).
template <class S, int N>
S taylor_step(const Taylor<S, N>& a, const S& r, const Interval& h) {
  S sum = r;
  for (int j = N - 1; j >= 0; --j) sum = S(S(sum * S(h)) + a.c[j]);
  return sum;
}

inline bool finite(const Interval& x) { return std::isfinite(x.lower()) && std::isfinite(x.upper()); }
inline bool finite(const DualInterval& x) { return finite(x.v) && finite(x.d); }
template <class S>
bool finite(const Vec6<S>& v) {
  for (int i = 0; i < 6; ++i)
    if (!finite(v[i])) return false;
  return true;
}

// The box widened by `factor` of its radius plus `floor` on each side.
inline IVec6 inflate(const IVec6& b, double factor, double floor) {
  IVec6 r;
  for (int i = 0; i < 6; ++i) {
    const double w = factor * boost::numeric::width(b[i]) / 2 + floor * (1.0 + boost::numeric::norm(b[i]));
    r[i] = Interval(b[i].lower() - w, b[i].upper() + w);
  }
  return r;
}
inline bool subset(const IVec6& a, const IVec6& b) {
  for (int i = 0; i < 6; ++i)
    if (!(a[i].lower() >= b[i].lower() && a[i].upper() <= b[i].upper())) return false;
  return true;
}
// Picard: the least of a few inflated candidates B with p(B) ⊆ B, where p(B) = y0 + [0, h]·g(B); nullopt when
// none closes (h too long for the enclosure's growth, or g not finite). `g` returns the right-hand side's
// enclosure over B (the state's, or a derivative part's).
template <class G>
std::optional<IVec6> picard_enclosure(const IVec6& y0, const Interval& h, const G& g, double floor = 1e-14) {
  const Interval span(0.0, h.upper());
  const auto picard = [&](const IVec6& b) -> IVec6 {
    const IVec6 gb = g(b);
    IVec6 r;
    for (int i = 0; i < 6; ++i) r[i] = y0[i] + span * gb[i];
    return r;
  };
  // Iterate b ← inflate(p(b)): each component settles at its own width (a hull with the previous b would keep
  // every inflation, and a component coupled to an inflated one could then never close).
  IVec6 next = picard(y0);
  for (int attempt = 0; attempt < 16; ++attempt) {
    if (!finite(next)) return std::nullopt;
    const IVec6 b = inflate(next, 0.1 * (1 << attempt / 4), floor);
    next = picard(b);
    if (finite(next) && subset(next, b)) return next;  // the solution stays in next ⊆ b on [0, h]
  }
  return std::nullopt;
}

}  // namespace afsmc::enclose
