// The fuzzy λ tuner (Figure 2, eq. 4): weights, range, hand-computed values, the reading of Figure 2,
// interval enclosures and the scalar types it runs on.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "common/rng.hpp"
#include "control/fuzzy_tuner.hpp"
#include "test_control_fuzzy_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::control;

namespace {

// Inputs from the deep inside to far outside the universes (1e6 universes), including the edges.
std::vector<double> probe_values(double universe) {
  std::vector<double> v{0.0, 1e-12, -1e-12};
  for (double f : {0.1, 0.25, 0.5, 0.75, 0.999, 1.0, 1.001, 2.0, 10.0, 1e3, 1e6}) {
    v.push_back(f * universe);
    v.push_back(-f * universe);
  }
  return v;
}

RuleTable transpose(const RuleTable& r) {
  RuleTable t{};
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) t[a][b] = r[b][a];
  return t;
}

}  // namespace

TEST_CASE("fuzzy weights sum to a positive number everywhere, also far outside the universes") {
  for (const FuzzyConfig& c : test::both_memberships()) {
    for (int j = 0; j < 3; ++j) {
      for (double e : probe_values(c.e_universe[j])) {
        for (double ed : probe_values(c.ed_universe[j])) {
          const double w = fuzzy_weight_sum(c, j, e, ed);
          INFO("membership " << to_string(c.membership) << " joint " << j << " e " << e << " ed " << ed);
          REQUIRE(std::isfinite(w));
          REQUIRE(w > 0.05);  // Gaussian: ≥ (e^{-1/2})² ≈ 0.37 with σ = ¼; triangular: exactly 1
          if (c.membership == Membership::Triangular) REQUIRE(w == Approx(1.0).epsilon(1e-14));
        }
      }
    }
  }
}

TEST_CASE("the positivity check fails where it should: triangular sets without saturation vanish") {
  // The reason eq. (4) needs saturation: beyond the last centre every unsaturated triangle is 0.
  const FuzzyConfig c;
  double sum = 0.0;
  for (double mu : fuzzy_memberships(c, 3.0)) sum += mu;
  REQUIRE(sum == 0.0);
  double sum_saturated = 0.0;
  for (double mu : fuzzy_memberships(c, fuzzy_normalise(3.0, 1.0))) sum_saturated += mu;
  REQUIRE(sum_saturated == 1.0);
}

TEST_CASE("fuzzy lambda stays within [S, L] everywhere") {
  Rng rng(derive_seed(20240603, 1));
  for (const FuzzyConfig& c : test::both_memberships()) {
    const double lo = c.output[S], hi = c.output[L];
    double min_seen = hi, max_seen = lo;
    for (int n = 0; n < 20000; ++n) {
      const int j = n % 3;
      const double scale = n % 4 == 0 ? 50.0 : 1.5;  // a quarter far outside the universes
      const auto [e, ed] = test::universe_point(rng, c, j, -scale, scale);
      const double l = fuzzy_lambda(c, j, e, ed);
      min_seen = std::min(min_seen, l);
      max_seen = std::max(max_seen, l);
    }
    INFO(to_string(c.membership) << " range seen [" << min_seen << ", " << max_seen << "]");
    REQUIRE(min_seen >= lo);
    REQUIRE(max_seen <= hi);
    // Not vacuous: the samples come close to both ends, and the narrower range [MS, ML] is violated.
    REQUIRE(min_seen < c.output[MS]);
    REQUIRE(max_seen > c.output[ML]);
  }
}

TEST_CASE("fuzzy lambda at hand-computed points (triangular)") {
  const FuzzyConfig c;  // output S..L = 4, 6, 8, 10, 12; universes e 1, ė 2
  const double U = c.e_universe[0], V = c.ed_universe[0];
  // e = ė = 0: only rule [ZE][ZE] fires: M.
  CHECK(fuzzy_lambda(c, 0, 0.0, 0.0) == Approx(8.0));
  // Grid vertices: exactly that rule's singleton. [NL][PS] = M, [PS][NL] = MS, [PL][NL] = S.
  CHECK(fuzzy_lambda(c, 0, -U, 0.5 * V) == Approx(8.0));
  CHECK(fuzzy_lambda(c, 0, 0.5 * U, -V) == Approx(6.0));
  CHECK(fuzzy_lambda(c, 0, U, -V) == Approx(4.0));
  CHECK(fuzzy_lambda(c, 0, -U, -V) == Approx(12.0));
  // Far outside saturates to the corner rule [PL][NL] = S.
  CHECK(fuzzy_lambda(c, 0, 100.0 * U, -100.0 * V) == Approx(4.0));
  // Midway between [NL][PS] = M (8) and [NL][PL] = MS (6): the average 7.
  CHECK(fuzzy_lambda(c, 0, -U, 0.75 * V) == Approx(7.0));
  // Centre of the cell [PS..PL]×[PS..PL]: (ML + L + L + L)/4 = (10 + 36)/4 = 11.5.
  CHECK(fuzzy_lambda(c, 0, 0.75 * U, 0.75 * V) == Approx(11.5));
  // e = 0.3, ė = −0.3 (x = 0.3, y = −0.15): 0.4(0.3·[ZE][NS] + 0.7·[ZE][ZE]) + 0.6(0.3·[PS][NS] + 0.7·[PS][ZE])
  //   = 0.4(0.3·8 + 0.7·8) + 0.6(0.3·6 + 0.7·8) = 3.2 + 4.44 = 7.64.
  CHECK(fuzzy_lambda(c, 0, 0.3, -0.3) == Approx(7.64));
  // Per-joint universes are honoured: joint 1 with e_universe 4 sees e = 2 as x = ½ (PS).
  FuzzyConfig wide = c;
  wide.e_universe[1] = 4.0;
  CHECK(fuzzy_lambda(wide, 1, 2.0, -V) == Approx(6.0));
  CHECK(fuzzy_lambda(wide, 0, 2.0, -V) == Approx(4.0));
}

TEST_CASE("fuzzy lambda at e = ė = 0 (Gaussian) against the explicit weighted sum") {
  const FuzzyConfig c = test::gaussian_fuzzy();
  // Centre weights exp(−c²/(2σ²)), σ = ¼: 1 at 0, e^{−2} at ±½, e^{−8} at ±1; same on both inputs.
  const double g[5] = {std::exp(-8.0), std::exp(-2.0), 1.0, std::exp(-2.0), std::exp(-8.0)};
  double num = 0.0, den = 0.0;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) {
      num += g[a] * g[b] * c.output[kFigure2Rules[a][b]];
      den += g[a] * g[b];
    }
  CHECK(fuzzy_lambda(c, 0, 0.0, 0.0) == Approx(num / den).epsilon(1e-13));
  // The ZE row and column are ML M M M ML: near M but pulled up by the ML corners.
  CHECK(num / den > 8.0);
  CHECK(num / den < 8.2);
}

TEST_CASE("Figure 2 read as rows = e differs from the transposed reading") {
  FuzzyConfig rows_e;
  FuzzyConfig rows_ed;
  rows_ed.rules = transpose(kFigure2Rules);
  const double U = rows_e.e_universe[0], V = rows_e.ed_universe[0];
  // e = NL, ė = PS: rules[NL][PS] = M (8) as we read it; the transpose gives rules[PS][NL] = MS (6).
  CHECK(fuzzy_lambda(rows_e, 0, -U, 0.5 * V) == Approx(8.0));
  CHECK(fuzzy_lambda(rows_ed, 0, -U, 0.5 * V) == Approx(6.0));
  // And the table really is asymmetric: count the differing entries.
  int differ = 0;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) differ += kFigure2Rules[a][b] != kFigure2Rules[b][a];
  CHECK(differ == 6);
}

TEST_CASE("interval fuzzy lambda encloses sampled double values over boxes") {
  Rng rng(derive_seed(20240603, 2));
  test::for_each_draw(200, [&](const FuzzyConfig& c, int j, int box) {
    const auto [e0, ed0] = test::universe_point(rng, c, j, -1.5, 1.5);
    const auto [we, wd] = test::universe_point(rng, c, j, 0.0, 0.4);
    const Interval E(e0, e0 + we), ED(ed0, ed0 + wd);
    const Interval enclosure = fuzzy_lambda(c, j, E, ED);
    REQUIRE(enclosure.lower() <= enclosure.upper());
    for (int n = 0; n < 50; ++n) {
      const double e = e0 + (n == 0 ? 0.0 : n == 1 ? we : rng.uniform(0.0, we));
      const double ed = ed0 + (n == 0 ? 0.0 : n == 1 ? wd : rng.uniform(0.0, wd));
      const double l = fuzzy_lambda(c, j, e, ed);
      INFO(to_string(c.membership) << " box " << box << " [" << enclosure.lower() << ", " << enclosure.upper()
                                   << "] misses " << l);
      REQUIRE(boost::numeric::in(l, enclosure));
    }
  });
}

TEST_CASE("the enclosure check fails where it should: a tight box excludes a far value") {
  const FuzzyConfig c;
  // A small box about the vertex [NL][NL] = L (12) cannot contain the value at [PL][NL] = S (4).
  const Interval enclosure = fuzzy_lambda(c, 0, Interval(-1.2, -0.95), Interval(-2.5, -1.9));
  REQUIRE(boost::numeric::in(12.0, enclosure));
  REQUIRE_FALSE(boost::numeric::in(fuzzy_lambda(c, 0, 1.0, -2.0), enclosure));
  // Not merely the hull [S, L]: only the corner rules L, L, L, ML can fire.
  REQUIRE(enclosure.lower() >= 10.0);
  REQUIRE(enclosure.upper() <= 12.0);
}

// The input x as scalar T: variable number `index` for the derivative types, a point for the interval.
template <class T>
T scalar_input(double x, int index) {
  if constexpr (is_autodiff_v<T>) {
    return make_variable(x, index);
  } else if constexpr (is_interval_v<T>) {
    return T(x);
  } else {
    return T(x, index == 0 ? 1.0 : 0.0);  // Dual: the derivative along e
  }
}

TEMPLATE_TEST_CASE("fuzzy lambda on a scalar type equals the double value", "[fuzzy][scalar]", AutoDiff, Dual<double>,
                   Interval) {
  for (const FuzzyConfig& c : test::both_memberships()) {
    const double e = 0.37, ed = -0.81;
    const double l = fuzzy_lambda(c, 2, e, ed);
    const TestType out = fuzzy_lambda(c, 2, scalar_input<TestType>(e, 0), scalar_input<TestType>(ed, 1));
    INFO(to_string(c.membership));
    CHECK(value_of(out) == Approx(l).epsilon(1e-15));
    if constexpr (is_interval_v<TestType>) CHECK(boost::numeric::in(l, out));  // a point's enclosure holds its value
  }
}

TEST_CASE("the vector form of fuzzy lambda equals the per-joint one") {
  for (const FuzzyConfig& c : test::both_memberships()) {
    const Vec3<double> ev(0.1, 0.37, -0.2), edv(0.3, -0.81, 0.5);
    const Vec3<double> lv = fuzzy_lambda(c, ev, edv);
    for (int i = 0; i < 3; ++i) CHECK(lv[i] == Approx(fuzzy_lambda(c, i, ev[i], edv[i])));
  }
}

TEST_CASE("AutoDiff gradient of lambda matches central finite differences") {
  Rng rng(derive_seed(20240603, 3));
  test::for_each_draw(300, [&](const FuzzyConfig& c, int j, int) {
    const auto [e, ed] = test::universe_point(rng, c, j, -1.2, 1.2);
    const AutoDiff l = fuzzy_lambda(c, j, make_variable(e, 0), make_variable(ed, 1));
    const double h = 1e-6;
    const double fd_e = (fuzzy_lambda(c, j, e + h, ed) - fuzzy_lambda(c, j, e - h, ed)) / (2 * h);
    const double fd_ed = (fuzzy_lambda(c, j, e, ed + h) - fuzzy_lambda(c, j, e, ed - h)) / (2 * h);
    INFO(to_string(c.membership) << " joint " << j << " e " << e << " ed " << ed);
    // Random points are almost surely off the triangular kinks (grid lines, saturation edges).
    CHECK(l.derivatives()[0] == Approx(fd_e).margin(1e-5));
    CHECK(l.derivatives()[1] == Approx(fd_ed).margin(1e-5));
  });
}

TEST_CASE("Dual lambda rate matches a finite difference in time along a trajectory") {
  for (const FuzzyConfig& c : test::both_memberships()) {
    // e(t) = a∘sin(ω t) + b∘t: ė, ë analytic.
    const Vec3<double> a(0.8, 0.5, 1.3), w(2.0, 3.0, 1.5), b(0.1, -0.2, 0.05);
    auto e_at = [&](double t) {
      return Vec3<double>(a[0] * std::sin(w[0] * t) + b[0] * t, a[1] * std::sin(w[1] * t) + b[1] * t,
                          a[2] * std::sin(w[2] * t) + b[2] * t);
    };
    auto ed_at = [&](double t) {
      return Vec3<double>(a[0] * w[0] * std::cos(w[0] * t) + b[0], a[1] * w[1] * std::cos(w[1] * t) + b[1],
                          a[2] * w[2] * std::cos(w[2] * t) + b[2]);
    };
    auto edd_at = [&](double t) {
      return Vec3<double>(-a[0] * w[0] * w[0] * std::sin(w[0] * t), -a[1] * w[1] * w[1] * std::sin(w[1] * t),
                          -a[2] * w[2] * w[2] * std::sin(w[2] * t));
    };
    int compared = 0;
    double worst = 0.0;
    for (double t = 0.013; t < 4.0; t += 0.0517) {
      const Vec3<double> rate = fuzzy_lambda_rate(c, e_at(t), ed_at(t), edd_at(t));
      const double h = 1e-6;
      const Vec3<double> fd =
          (fuzzy_lambda(c, e_at(t + h), ed_at(t + h)) - fuzzy_lambda(c, e_at(t - h), ed_at(t - h))) / (2 * h);
      for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(rate[i] - fd[i]) / (1.0 + std::abs(fd[i])));
      ++compared;
    }
    INFO(to_string(c.membership) << " worst relative difference " << worst);
    CHECK(compared > 70);
    CHECK(worst < 1e-4);
  }
  // The rate is not trivially zero: at a generic state it is the chain rule's value.
  const FuzzyConfig c;
  const Vec3<double> r =
      fuzzy_lambda_rate(c, Vec3<double>(0.3, 0.3, 0.3), Vec3<double>(-0.3, -0.3, -0.3), Vec3<double>(1.0, 0.0, 0.0));
  // At (e, ė) = (0.3, −0.3), x = 0.3, y = −0.15: ∂λ/∂e = (2/U)·[0.3(6 − 8) + 0.7(8 − 8)] = −1.2,
  // ∂λ/∂ė = (2/V)·[0.4(8 − 8) + 0.6(8 − 6)] = 1.2 (U = 1, V = 2). λ̇ = −1.2·ė + 1.2·ë.
  CHECK(r[0] == Approx(-1.2 * -0.3 + 1.2 * 1.0));
  CHECK(r[1] == Approx(-1.2 * -0.3));
}
