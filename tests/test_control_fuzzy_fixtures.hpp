#pragma once
// The fuzzy λ tuner's configuration with Gaussian memberships (smooth in e and ė), for the fuzzy tests.
#include <array>

#include "common/rng.hpp"
#include "control/fuzzy_tuner.hpp"

namespace afsmc::test {

inline control::FuzzyConfig gaussian_fuzzy() {
  control::FuzzyConfig c;
  c.membership = control::Membership::Gaussian;
  return c;
}

// Both memberships the tuner offers: the default triangles, and Gaussians.
inline std::array<control::FuzzyConfig, 2> both_memberships() { return {control::FuzzyConfig{}, gaussian_fuzzy()}; }

// The fuzzy tests' random cases: f(c, j, k) for each membership c and k = 0 .. n-1, on joint j = k % 3.
template <class F>
void for_each_draw(int n, F&& f) {
  for (const control::FuzzyConfig& c : both_memberships())
    for (int k = 0; k < n; ++k) f(c, k % 3, k);
}

// A point (e, ė) of joint j drawn uniformly from [lo, hi] times joint j's universes (e first, then ė).
struct UniversePoint {
  double e = 0.0, ed = 0.0;
};
inline UniversePoint universe_point(Rng& rng, const control::FuzzyConfig& c, int j, double lo, double hi) {
  UniversePoint p;
  p.e = rng.uniform(lo, hi) * c.e_universe[j];
  p.ed = rng.uniform(lo, hi) * c.ed_universe[j];
  return p;
}

}  // namespace afsmc::test
