#pragma once
// The fuzzy tuner of λ (Section 3, Figure 2, eq. 4): one tuner per joint, on any scalar
// (double, AutoDiff, Dual<T>, Interval).
//
//   x = sat(e_i / e_universe_i),  y = sat(ė_i / ed_universe_i)        (saturated to [-1, 1])
//   five sets NL NS ZE PS PL per input, centres -1, -½, 0, ½, 1
//   rule (a, b): IF e is A_a AND ė is B_b THEN λ is output[rules[a][b]]
//   eq. (4):  λ_i = Σ_ab out_ab μ_a(x) μ_b(y) / Σ_ab μ_a(x) μ_b(y)   (product t-norm, weighted average)
//
// Figure 2's header reads "ė(t) \ ė(t)": one of the two is a typo. We read ROWS = e and COLUMNS = ė:
// the paper states its rules as "IF e is [A] AND ė is [B]", naming e first, and a "row \ column"
// header names the row variable first. The table is not symmetric under transposition (e.g.
// rules[NL][PS] = M but rules[PS][NL] = MS), so the reading matters; test_control_fuzzy_tuner shows the two
// readings give different λ. A configuration can supply the transpose.
//
// Membership shapes on the normalised axis (spacing ½):
//   triangular: μ_a(x) = max(0, 1 − |x − c_a| / ½). Because x is saturated to [-1, 1] first, the end
//               sets act as shoulders (μ_NL = 1 for every e ≤ −universe): Σ_a μ_a(x) = 1 everywhere, so
//               the weights never vanish and λ is bilinear interpolation of the singletons per cell.
//   gaussian:   μ_a(x) = exp(−(x − c_a)² / (2σ²)), σ = gaussian_width; smooth inside the universe, for
//               gradient searches; Σ_a μ_a(x) ≥ exp(−(¼)²/(2σ²)) > 0 on [-1, 1].
// Either way λ_i is a convex combination of the singletons: λ_i ∈ [min output, max output].
#include <algorithm>
#include <array>
#include <limits>

#include "common/dual.hpp"
#include "control/controller_config.hpp"

namespace afsmc::control {

inline constexpr std::array<double, 5> kFuzzyCentres{-1.0, -0.5, 0.0, 0.5, 1.0};
inline constexpr double kFuzzySpacing = 0.5;

// Memberships of the five sets at a normalised, saturated input x ∈ [-1, 1].
template <class T>
std::array<T, 5> fuzzy_memberships(const FuzzyConfig& c, const T& x) {
  using std::exp;
  std::array<T, 5> mu;
  for (int a = 0; a < 5; ++a) {
    const T d = T(x - T(kFuzzyCentres[a]));
    if (c.membership == Membership::Triangular) {
      mu[a] = smax(T(T(1.0) - sabs(d) / kFuzzySpacing), T(0.0));
    } else {
      mu[a] = exp(T(-ssquare(d) / (2.0 * c.gaussian_width * c.gaussian_width)));
    }
  }
  return mu;
}

// The tuner's inputs on the normalised axis: e / universe, saturated to [-1, 1].
template <class T>
T fuzzy_normalise(const T& v, double universe) {
  return sclamp(T(v / universe), -1.0, 1.0);
}

namespace fuzzy_detail {
template <class T>
struct Weights {
  std::array<T, 5> e, ed;
};
template <class T>
Weights<T> weights(const FuzzyConfig& c, int joint, const T& e, const T& ed) {
  return {fuzzy_memberships(c, fuzzy_normalise(e, c.e_universe[joint])),
          fuzzy_memberships(c, fuzzy_normalise(ed, c.ed_universe[joint]))};
}
}  // namespace fuzzy_detail

// Σ_ab μ_a(e) μ_b(ė): the denominator of eq. (4). Positive for every input (see the header comment).
template <class T>
T fuzzy_weight_sum(const FuzzyConfig& c, int joint, const T& e, const T& ed) {
  const auto w = fuzzy_detail::weights(c, joint, e, ed);
  T se(0.0), sd(0.0);
  for (int a = 0; a < 5; ++a) {
    se += w.e[a];
    sd += w.ed[a];
  }
  return T(se * sd);
}

// eq. (4) on the normalised, saturated inputs x = fuzzy_normalise(e), y = fuzzy_normalise(ė).
template <class T>
T fuzzy_lambda_normalised(const FuzzyConfig& c, const T& x, const T& y) {
  const fuzzy_detail::Weights<T> w{fuzzy_memberships(c, x), fuzzy_memberships(c, y)};
  T num(0.0), den(0.0);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;  // hull of the singletons that fire
  for (int a = 0; a < 5; ++a) {
    for (int b = 0; b < 5; ++b) {
      const T wab = T(w.e[a] * w.ed[b]);
      const double out = c.output[c.rules[a][b]];
      num += T(wab * out);
      den += wab;
      if constexpr (is_enclosure_v<T>) {
        if (value_range(wab).upper() > 0) {
          lo = std::min(lo, out);
          hi = std::max(hi, out);
        }
      }
    }
  }
  if constexpr (is_interval_v<T>) {
    // The weighted average is a convex combination of the firing singletons: intersect the naive
    // interval quotient (which overestimates through the dependency on the weights) with their hull.
    const T hull(lo, hi);
    if (den.lower() <= 0) return hull;
    return boost::numeric::intersect(T(num / den), hull);
  } else if constexpr (is_enclosure_v<T>) {
    // The same for enclosures with derivatives (GradInterval, Dual over them): the value narrowed to the
    // hull, the derivatives as computed.
    return enclosure_within(T(num / den), Interval(lo, hi));
  } else {
    return T(num / den);
  }
}

// eq. (4): λ_joint(e, ė).
template <class T>
T fuzzy_lambda(const FuzzyConfig& c, int joint, const T& e, const T& ed) {
  return fuzzy_lambda_normalised(c, fuzzy_normalise(e, c.e_universe[joint]), fuzzy_normalise(ed, c.ed_universe[joint]));
}

template <class T>
Vec3<T> fuzzy_lambda(const FuzzyConfig& c, const Vec3<T>& e, const Vec3<T>& ed) {
  Vec3<T> l;
  for (int i = 0; i < 3; ++i) l[i] = fuzzy_lambda(c, i, e[i], ed[i]);
  return l;
}

// ∂λ_i/∂e_i and ∂λ_i/∂ė_i by the chain rule through the saturation: ∂λ/∂x (fuzzy_lambda_normalised, unit
// seed) times dx/de (fuzzy_normalise on a dual number: 1/universe inside, 0 outside). Equal to seeding
// fuzzy_lambda itself; on an enclosure whose box reaches a saturation edge, dx/de is the hull [0, 1/universe]
// and multiplies ∂λ/∂x once, instead of entering every membership's derivative on its own, which loses that
// the factor is common (the Section 4 set of certify/gain_search.hpp: boxes along |ė_2| = 2 enclosed
// ±3·10⁴ around a true −800).
template <class T>
struct LambdaPartials {
  Vec3<T> de, ded;
};
template <class T>
LambdaPartials<T> fuzzy_lambda_partials(const FuzzyConfig& c, const Vec3<T>& e, const Vec3<T>& ed) {
  LambdaPartials<T> p;
  for (int i = 0; i < 3; ++i) {
    const Dual<T> x = fuzzy_normalise(Dual<T>(e[i], T(1.0)), c.e_universe[i]);
    const Dual<T> y = fuzzy_normalise(Dual<T>(ed[i], T(1.0)), c.ed_universe[i]);
    p.de[i] = T(fuzzy_lambda_normalised(c, Dual<T>(x.v, T(1.0)), Dual<T>(y.v, T(0.0))).d * x.d);
    p.ded[i] = T(fuzzy_lambda_normalised(c, Dual<T>(x.v, T(0.0)), Dual<T>(y.v, T(1.0))).d * y.d);
  }
  return p;
}

// λ̇_i = ∂λ_i/∂e_i · ė_i + ∂λ_i/∂ė_i · ë_i, from the one fuzzy_lambda via Dual<T> (no second
// implementation of the derivative). For the triangular shape λ has kinks on the grid lines; there
// the one-sided derivative chosen by the branches is returned.
// On enclosure types the two partials are taken with unit seeds and combined afterwards: the same
// derivative, but a single pass along (ė, ë) would carry the wide ë through every dependency of the
// fuzzy system's interval arithmetic (measured: 30x wider enclosures of λ̇ on a box of the default region).
template <class T>
Vec3<T> fuzzy_lambda_rate(const FuzzyConfig& c, const Vec3<T>& e, const Vec3<T>& ed, const Vec3<T>& edd) {
  Vec3<T> r;
  if constexpr (is_enclosure_v<T>) {
    const LambdaPartials<T> p = fuzzy_lambda_partials(c, e, ed);
    for (int i = 0; i < 3; ++i) r[i] = T(p.de[i] * ed[i] + p.ded[i] * edd[i]);
  } else {
    for (int i = 0; i < 3; ++i) r[i] = fuzzy_lambda(c, i, Dual<T>(e[i], ed[i]), Dual<T>(ed[i], edd[i])).d;
  }
  return r;
}

// Sound upper bounds of |∂λ_joint/∂e| and |∂λ_joint/∂ė| over ALL inputs (Lipschitz constants of λ in
// each argument), for the proof of eq. (9): |λ̇_i| ≤ slope_e·|ė_i| + slope_ed·|ë_i|. Derivation in
// fuzzy_slope.cpp. Triangular: exact (attained), closed form. Gaussian: rigorous via interval
// arithmetic over a 4096-piece partition (about 10 ms per call: compute once, not per sample); sampled
// slopes come within a factor ~1.5 (e) and ~2 (ė) of it with the defaults.
double fuzzy_slope_bound_e(const FuzzyConfig& c, int joint);
double fuzzy_slope_bound_ed(const FuzzyConfig& c, int joint);

// The sup over x ∈ [-1, 1] of Σ_a p_a(x)·|c_a − c̄(x)| / σ², p_a = μ_a/Σμ, c̄ = Σ p_a c_a: the Gaussian
// shape's factor in the slope bound (an interval-arithmetic upper bound). Exposed for tests.
double gaussian_spread_bound(double sigma);

}  // namespace afsmc::control
