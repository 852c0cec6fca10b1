#pragma once
// The candidate forward-invariant set of R.invariant (certify/reaching.hpp) and the box of region
// variables that covers it:
//   B = {|e_i| ≤ ε_i, |s_i| ≤ σ_i},  s = ė + λ∘e,
// with q, q̇, q̈_d (and f_ext, plant deviations) ranging over the region's box. On B, ė = s − λ∘e, so
// |ė_i| ≤ σ_i + λ_hi ε_i (λ_hi the largest value λ can take): the covering box puts e_i in [−ε_i, ε_i] and
// ė_i in ±(σ_i + λ_hi ε_i). A box, not B itself: every statement proven over the box holds on B.
// The shape: σ = k φ, ε = k · 2φ/λ_lo (scale k ≥ 1, so B contains the boundary layer; the factor 2 leaves
// the e-faces a margin: e_i ė_i ≤ ε_i σ_i − λ_lo ε_i² = −ε_i σ_i < 0 on |e_i| = ε_i).
#include <algorithm>
#include <cmath>
#include <limits>

#include "certify/box.hpp"
#include "control/controller_config.hpp"
#include "proofs/region.hpp"
#include "proofs/region_point.hpp"

namespace afsmc::certify {

struct TrajectorySet {
  double scale = 0.0;
  Vec3<double> epsilon = Vec3<double>::Zero();  // |e_i| ≤ ε_i
  Vec3<double> sigma = Vec3<double>::Zero();    // |s_i| ≤ σ_i
  bool contains(const Vec3<double>& e, const Vec3<double>& s) const {
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(e[i]) <= epsilon[i] && std::abs(s[i]) <= sigma[i])) return false;
    return true;
  }
};

// [λ_lo, λ_hi]: every value λ_i can take. Fuzzy: a convex combination of the singletons (fuzzy_tuner.hpp),
// so the least and the largest singleton (a fact of eq. 4, for every input); constant λ: itself.
struct LambdaRange {
  Vec3<double> lo, hi;
};
inline LambdaRange lambda_range(const control::ControllerConfig& c) {
  LambdaRange r;
  if (c.kind == control::ControllerKind::Afsmc) {
    const auto [mn, mx] = std::minmax_element(c.fuzzy.output.begin(), c.fuzzy.output.end());
    r.lo = Vec3<double>::Constant(*mn);
    r.hi = Vec3<double>::Constant(*mx);
  } else {
    r.lo = r.hi = c.lambda;
  }
  return r;
}

// The set at scale k (shape above).
inline TrajectorySet scaled_set(const control::ControllerConfig& c, double k) {
  TrajectorySet b;
  b.scale = k;
  const LambdaRange l = lambda_range(c);
  for (int i = 0; i < 3; ++i) {
    b.sigma[i] = k * c.switching.phi[i];
    b.epsilon[i] = k * 2.0 * c.switching.phi[i] / l.lo[i];
  }
  return b;
}

// |ė_i| ≤ σ_i + λ_hi ε_i on B.
inline Vec3<double> error_rate_bound(const control::ControllerConfig& c, const TrajectorySet& b) {
  const LambdaRange l = lambda_range(c);
  return b.sigma + l.hi.cwiseProduct(b.epsilon);
}

// The largest scale whose ė bound fits the region's |q̇| bound: q̇ = q̇_d − ė must stay in the region, so
// B is a statement about references with |q̇_d,i| ≤ qd_max_i − ė_max_i, and at this scale only about
// references at rest (q̇_d = 0: constant targets).
inline double largest_scale(const control::ControllerConfig& c, const proofs::Region& r) {
  const Vec3<double> unit = error_rate_bound(c, scaled_set(c, 1.0));
  double k = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) k = std::min(k, r.qd_max[i] / unit[i]);
  return k;
}

// The box of region variables covering B (layout of proofs/region_point.hpp).
inline Box set_box(const control::ControllerConfig& c, const proofs::Region& r, const TrajectorySet& b) {
  Box box;
  proofs::region_bounds(r, box.lo, box.hi);
  const Vec3<double> ed = error_rate_bound(c, b);
  for (int i = 0; i < 3; ++i) {
    box.lo[proofs::block::e[i]] = -b.epsilon[i];
    box.hi[proofs::block::e[i]] = b.epsilon[i];
    box.lo[proofs::block::ed[i]] = -ed[i];
    box.hi[proofs::block::ed[i]] = ed[i];
  }
  return box;
}

}  // namespace afsmc::certify
