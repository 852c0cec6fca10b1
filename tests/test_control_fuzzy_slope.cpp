// The slope bounds of the fuzzy λ (Lipschitz constants in e and ė, for eq. 9's β2) against sampled
// difference quotients, and the continuity of λ they imply.
#include <catch2/catch.hpp>

#include <cmath>

#include "common/rng.hpp"
#include "control/fuzzy_tuner.hpp"
#include "test_control_fuzzy_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::control;

namespace {

struct Sampled {
  double max_e = 0.0, max_ed = 0.0;  // largest |Δλ|/|Δe|, |Δλ|/|Δė| seen
};

// Difference quotients at random points, a third of them on the grid lines of the other input
// (where the triangular bound is attained) and some outside the universes.
Sampled sample_slopes(const FuzzyConfig& c, int joint, std::uint64_t seed, int n) {
  Rng rng(seed);
  Sampled s;
  const double U = c.e_universe[joint], V = c.ed_universe[joint];
  for (int k = 0; k < n; ++k) {
    double e = rng.uniform(-1.3, 1.3) * U, ed = rng.uniform(-1.3, 1.3) * V;
    if (k % 3 == 0) ed = V * (-1.0 + 0.5 * static_cast<int>(rng.uniform(0.0, 5.0)));
    if (k % 3 == 1) e = U * (-1.0 + 0.5 * static_cast<int>(rng.uniform(0.0, 5.0)));
    const double h = 1e-4 * (1.0 + rng.uniform());
    s.max_e = std::max(s.max_e, std::abs(fuzzy_lambda(c, joint, e + h, ed) - fuzzy_lambda(c, joint, e, ed)) / h);
    s.max_ed = std::max(s.max_ed, std::abs(fuzzy_lambda(c, joint, e, ed + h) - fuzzy_lambda(c, joint, e, ed)) / h);
  }
  return s;
}

}  // namespace

TEST_CASE("triangular slope bounds: closed form, sound and attained") {
  const FuzzyConfig c;
  // Figure 2 with S..L = 4..12. Largest step between adjacent ROWS (e sets): column PL, NS→ZE is
  // S(4)→ML(10), 6; so slope_e = 2·6/U = 12 (U = 1). Largest step between adjacent COLUMNS (ė sets):
  // row PL, NS→ZE is MS(6)→ML(10), 4; so slope_ed = 2·4/V = 4 (V = 2).
  CHECK(fuzzy_slope_bound_e(c, 0) == Approx(12.0));
  CHECK(fuzzy_slope_bound_ed(c, 0) == Approx(4.0));
  for (int j = 0; j < 3; ++j) {
    const Sampled s = sample_slopes(c, j, derive_seed(77, j), 30000);
    INFO("joint " << j << " sampled " << s.max_e << ", " << s.max_ed);
    CHECK(s.max_e <= fuzzy_slope_bound_e(c, j) * (1 + 1e-9));
    CHECK(s.max_ed <= fuzzy_slope_bound_ed(c, j) * (1 + 1e-9));
    // The bound is exact: sampling on grid lines comes within 1 %.
    CHECK(s.max_e >= 0.99 * fuzzy_slope_bound_e(c, j));
    CHECK(s.max_ed >= 0.99 * fuzzy_slope_bound_ed(c, j));
  }
}

TEST_CASE("Gaussian slope bounds: sound and within a factor 3 of the sampled maximum") {
  const FuzzyConfig c = test::gaussian_fuzzy();
  for (int j = 0; j < 3; ++j) {
    const Sampled s = sample_slopes(c, j, derive_seed(78, j), 30000);
    const double be = fuzzy_slope_bound_e(c, j), bd = fuzzy_slope_bound_ed(c, j);
    INFO("joint " << j << " sampled " << s.max_e << ", " << s.max_ed << " bounds " << be << ", " << bd);
    CHECK(s.max_e <= be);
    CHECK(s.max_ed <= bd);
    CHECK(s.max_e >= be / 3.0);
    CHECK(s.max_ed >= bd / 3.0);
  }
}

TEST_CASE("the slope-bound check fails where it should: a smaller bound is exceeded") {
  // Triangular: the bound is exact, so 95 % of it is exceeded; Gaussian: within a factor 3 (above).
  for (const FuzzyConfig& c : test::both_memberships()) {
    const double shrink = c.membership == Membership::Triangular ? 0.95 : 1.0 / 3.0;
    const Sampled s = sample_slopes(c, 0, derive_seed(79, 0), 30000);
    CHECK(s.max_e > shrink * fuzzy_slope_bound_e(c, 0));
    CHECK(s.max_ed > shrink * fuzzy_slope_bound_ed(c, 0));
  }
}

TEST_CASE("Gaussian spread factor: interval bound covers dense sampling") {
  for (double sigma : {0.15, 0.25, 0.5}) {
    double sampled = 0.0;
    for (int k = 0; k <= 20000; ++k) {
      const double x = -1.0 + 2.0 * k / 20000.0;
      double g[5], total = 0.0, cbar = 0.0, s = 0.0;
      for (int a = 0; a < 5; ++a) total += g[a] = std::exp(-std::pow(x - kFuzzyCentres[a], 2) / (2 * sigma * sigma));
      for (int a = 0; a < 5; ++a) cbar += g[a] / total * kFuzzyCentres[a];
      for (int a = 0; a < 5; ++a) s += g[a] / total * std::abs(kFuzzyCentres[a] - cbar);
      sampled = std::max(sampled, s / (sigma * sigma));
    }
    const double bound = gaussian_spread_bound(sigma);
    INFO("sigma " << sigma << " sampled " << sampled << " bound " << bound);
    CHECK(bound >= sampled);
    CHECK(bound <= 1.03 * sampled);  // a fine partition: little interval overestimation
  }
}

TEST_CASE("fuzzy lambda is continuous: nearby inputs give nearby outputs, within the slope bound") {
  Rng rng(derive_seed(80, 0));
  for (const FuzzyConfig& c : test::both_memberships()) {
    const Vec3<double> slope_e(fuzzy_slope_bound_e(c, 0), fuzzy_slope_bound_e(c, 1), fuzzy_slope_bound_e(c, 2));
    const Vec3<double> slope_ed(fuzzy_slope_bound_ed(c, 0), fuzzy_slope_bound_ed(c, 1), fuzzy_slope_bound_ed(c, 2));
    for (int k = 0; k < 20000; ++k) {
      const int j = k % 3;
      const auto [e, ed] = test::universe_point(rng, c, j, -2, 2);
      const double de = rng.uniform(-1e-3, 1e-3), ded = rng.uniform(-1e-3, 1e-3);
      const double jump = std::abs(fuzzy_lambda(c, j, e + de, ed + ded) - fuzzy_lambda(c, j, e, ed));
      const double allowed = slope_e[j] * std::abs(de) + slope_ed[j] * std::abs(ded);
      INFO(to_string(c.membership) << " e " << e << " ed " << ed);
      REQUIRE(jump <= allowed * (1 + 1e-9) + 1e-14);
    }
  }
}

TEST_CASE("slope bounds scale with the universes and the singletons") {
  FuzzyConfig c;
  c.e_universe[1] = 4.0;
  c.ed_universe[2] = 0.5;
  CHECK(fuzzy_slope_bound_e(c, 1) == Approx(3.0));    // 2·6 / 4
  CHECK(fuzzy_slope_bound_ed(c, 2) == Approx(16.0));  // 2·4 / 0.5
  c.output = {1.0, 1.0, 1.0, 1.0, 1.0};               // constant λ: no slope
  CHECK(fuzzy_slope_bound_e(c, 0) == 0.0);
  CHECK(fuzzy_slope_bound_ed(c, 0) == 0.0);
}
