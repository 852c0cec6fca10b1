// Lipschitz bounds of the fuzzy λ (eq. 4) in e and in ė, for the β2 bound of eq. (9).
//
// Chain rule through the saturation: x = sat(e/U) has ∂x/∂e = 1/U for |e| < U and 0 beyond, and λ is
// continuous, so |λ(e1) − λ(e2)| ≤ (1/U)·sup|∂λ/∂x|·|e1 − e2|. It remains to bound ∂λ/∂x on [-1, 1]²
// (same for y, with the roles of rows and columns exchanged). out_ab = output[rules[a][b]].
//
// Triangular. On the cell x ∈ [c_a, c_a+1], y ∈ [c_b, c_b+1] only μ_a = 1−t, μ_a+1 = t (t = 2(x − c_a))
// and ν_b = 1−u, ν_b+1 = u fire and Σμ = Σν = 1, so λ is the bilinear interpolation
//   λ = (1−t)(1−u) out_ab + t(1−u) out_a+1,b + (1−t)u out_a,b+1 + t u out_a+1,b+1,
//   ∂λ/∂x = 2[(1−u)(out_a+1,b − out_ab) + u(out_a+1,b+1 − out_a,b+1)],
// linear in u, so |∂λ/∂x| ≤ 2·max_b |out_a+1,b − out_ab|, attained on the grid line u ∈ {0, 1}.
// Hence slope_e = (2/U_e)·max_{a<4, b} |out_a+1,b − out_ab|: sound and exact.
//
// Gaussian. The product weights separate: λ = Σ_a p_a(x) Λ_a(y) with p_a = μ_a/Σμ,
// Λ_a(y) = Σ_b q_b(y) out_ab, q_b = ν_b/Σν. From μ_a' = −(x − c_a)/σ² μ_a:
//   p_a' = p_a (c_a − c̄)/σ²,  c̄ = Σ_k p_k c_k,  and Σ_a p_a' = 0,
// so ∂λ/∂x = Σ_a p_a'(Λ_a − m) for any m; with m the midrange of the Λ_a,
//   |∂λ/∂x| ≤ ½ Σ_a |p_a'| · (max_a Λ_a − min_a Λ_a) ≤ ½ S(σ) · D_e,
// S(σ) = sup_x Σ_a p_a |c_a − c̄| / σ², D_e = max_{a,a',b} |out_ab − out_a'b| (Λ_a − Λ_a' is a convex
// combination of out_ab − out_a'b). S(σ) is bounded by interval evaluation over a fine partition of
// [-1, 1] (outward rounding; see common/scalar.hpp on the transcendental functions).
#include <algorithm>
#include <cmath>
#include <limits>

#include "control/fuzzy_tuner.hpp"

namespace afsmc::control {

namespace {

// Largest |out_ab − out_a'b| over pairs of rows (adjacent_only: a' = a+1), or over pairs of columns.
double spread(const FuzzyConfig& c, bool along_rows, bool adjacent_only) {
  double d = 0.0;
  for (int a = 0; a < 5; ++a) {
    for (int a2 = a + 1; a2 < 5; ++a2) {
      if (adjacent_only && a2 != a + 1) continue;
      for (int b = 0; b < 5; ++b) {
        const double v1 = along_rows ? c.output[c.rules[a][b]] : c.output[c.rules[b][a]];
        const double v2 = along_rows ? c.output[c.rules[a2][b]] : c.output[c.rules[b][a2]];
        d = std::max(d, std::abs(v1 - v2));
      }
    }
  }
  return d;
}

double slope_normalised(const FuzzyConfig& c, bool along_rows) {
  if (c.membership == Membership::Triangular) return 2.0 * spread(c, along_rows, true);
  return 0.5 * gaussian_spread_bound(c.gaussian_width) * spread(c, along_rows, false);
}

}  // namespace

double gaussian_spread_bound_uncached(double sigma);

double gaussian_spread_bound(double sigma) {
  // 4096 interval pieces cost about a millisecond, and the property suite asks for the same σ several times
  // per case (reaching_bound, loop_properties.cpp). The last result is kept per thread: a pure function of
  // σ, so the memo changes no result, and per thread it needs no lock.
  thread_local double last_sigma = std::numeric_limits<double>::quiet_NaN(), last_bound = 0.0;
  if (sigma == last_sigma) return last_bound;
  last_bound = gaussian_spread_bound_uncached(sigma);
  last_sigma = sigma;
  return last_bound;
}

double gaussian_spread_bound_uncached(double sigma) {
  constexpr int kPieces = 4096;
  const double inv_s2 = 1.0 / (sigma * sigma);
  double sup = 0.0;
  for (int k = 0; k < kPieces; ++k) {
    const Interval x(-1.0 + 2.0 * k / kPieces, -1.0 + 2.0 * (k + 1) / kPieces);
    std::array<Interval, 5> g;
    Interval total(0.0);
    for (int a = 0; a < 5; ++a) {
      g[a] = exp(-boost::numeric::square(x - kFuzzyCentres[a]) * Interval(0.5 * inv_s2));
      total += g[a];
    }
    Interval cbar(0.0);
    for (int a = 0; a < 5; ++a) cbar += g[a] / total * kFuzzyCentres[a];
    Interval s(0.0);
    for (int a = 0; a < 5; ++a) s += g[a] / total * boost::numeric::abs(kFuzzyCentres[a] - cbar);
    sup = std::max(sup, s.upper() * inv_s2);
  }
  return sup * (1.0 + 1e-9);  // margin for the libm transcendental rounding
}

double fuzzy_slope_bound_e(const FuzzyConfig& c, int joint) { return slope_normalised(c, true) / c.e_universe[joint]; }
double fuzzy_slope_bound_ed(const FuzzyConfig& c, int joint) {
  return slope_normalised(c, false) / c.ed_universe[joint];
}

}  // namespace afsmc::control
