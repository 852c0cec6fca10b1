// The checker's arithmetic (check/ball.hpp, check/centred.hpp): Arb balls enclose what double computes,
// the protocol's kink helpers stay sound where a ball straddles 0, the centred form keeps the cancellations
// the natural extension loses, and the definitional closed loop on it encloses the double loop at points
// of its box (and is never the structured form).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "check/loop.hpp"
#include "proofs/region_point.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::check;

TEST_CASE("Ball arithmetic and functions enclose the exact results", "[check]") {
  const Ball a(0.1), b(3.0);
  // The exact sum of the two doubles lies within one ulp of their rounded sum, and the ball is tighter.
  const double sum = 0.1 + 3.0;
  CHECK((a + b).lower() >= std::nextafter(sum, 0.0));
  CHECK((a + b).upper() <= std::nextafter(sum, 10.0));
  CHECK((a / b).lower() <= std::nextafter(0.1 / 3.0, 1.0));
  CHECK((a / b).upper() >= std::nextafter(0.1 / 3.0, 0.0));
  CHECK((a / b).upper() - (a / b).lower() < 1e-16);  // 64 bits: inside a double's ulp
  for (double x : {-2.0, -0.3, 0.0, 0.7, 5.0}) {
    INFO(x);
    // glibc's exp and tanh are within an ulp: the ball must meet [f(x) − ulp, f(x) + ulp].
    CHECK(exp(Ball(x)).lower() <= std::nextafter(std::exp(x), 1e300));
    CHECK(exp(Ball(x)).upper() >= std::nextafter(std::exp(x), -1e300));
    CHECK(tanh(Ball(x)).lower() <= std::tanh(x) + 1e-15);
    CHECK(tanh(Ball(x)).upper() >= std::tanh(x) - 1e-15);
  }
  // 1/3 is not a double: the ball has a width, and contains the real 1/3 (between the doubles around it).
  const Ball third = Ball(1.0) / Ball(3.0);
  CHECK(third.lower() < third.upper());
  CHECK(third.lower() <= 1.0 / 3.0);
  CHECK(third.upper() >= std::nextafter(1.0 / 3.0, 0.0));
  CHECK_FALSE((Ball(1.0) / Ball::between(-1.0, 1.0)).finite());  // division across 0: nothing known
  CHECK(Ball::between(-1.0, 1.0).lower() == -1.0);               // exact where the radius fits 30 bits
  CHECK(Ball::between(-1.0, 1.0).upper() == 1.0);
}

TEST_CASE("Ball products by sign case equal the hull of the four corner products", "[check]") {
  // Every sign case of the factors (≥ 0, ≤ 0, across 0, with zero end points): the product's ends are the
  // least and largest of the corners' point products (each a correctly rounded point ball), no wider.
  const std::vector<std::pair<double, double>> cases = {{0.5, 3.0},  {0.0, 2.0},  {-4.0, -0.25}, {-1.5, 0.0},
                                                        {-2.0, 3.0}, {-3.0, 0.1}, {0.0, 0.0},    {1.1, 1.1}};
  for (const auto& [al, ah] : cases)
    for (const auto& [bl, bh] : cases) {
      INFO("[" << al << ", " << ah << "] x [" << bl << ", " << bh << "]");
      const Ball p = Ball::between(al, ah) * Ball::between(bl, bh);
      double lo = INFINITY, hi = -INFINITY;
      for (double x : {al, ah})
        for (double y : {bl, bh}) {
          const Ball c = Ball(x) * Ball(y);
          lo = std::min(lo, c.lower());
          hi = std::max(hi, c.upper());
        }
      CHECK(p.lower() == lo);
      CHECK(p.upper() == hi);
    }
}

TEST_CASE("Ball's kink helpers are sound where a ball straddles 0", "[check]") {
  const Ball x = Ball::between(-0.5, 2.0);
  CHECK(enclosure_abs(x).lower() == 0.0);
  CHECK(enclosure_abs(x).upper() >= 2.0);
  CHECK(enclosure_square(x).lower() == 0.0);
  CHECK(enclosure_square(x).upper() >= 4.0);
  CHECK(enclosure_sign(x).lower() == -1.0);
  CHECK(enclosure_sign(x).upper() == 1.0);
  CHECK_FALSE(enclosure_sign(Ball::between(0.1, 2.0)).exactly_zero());
  CHECK(enclosure_sign(Ball::between(0.1, 2.0)).contains(1.0));
  // Arb's radius has 30 bits: bounds may lie 2^-30 of the radius outward, never inward.
  CHECK(enclosure_max(x, Ball(1.0)).lower() >= 1.0 - 1e-8);
  CHECK(enclosure_max(x, Ball(1.0)).lower() <= 1.0);
  CHECK(enclosure_norm(Vec3<Ball>(x, Ball(0.0), Ball(0.0))).lower() >= 0.0);
  const Ball w = enclosure_within(Ball::between(0.0, 10.0), Interval(2.0, 3.0));
  CHECK(w.lower() >= 2.0 - 1e-8);
  CHECK(w.lower() <= 2.0);
  CHECK(w.upper() <= 3.0 + 1e-8);
  CHECK(w.upper() >= 3.0);
}

TEST_CASE("the centred form keeps a cancellation that the natural extension loses", "[check]") {
  // f(q, e) = (q + e) - q over q in [0, 10], e in [-0.01, 0.01]: exactly e.
  Frame<2> frame;
  const double cq = 5.0, ce = 0.0;
  frame.offset[0] = Ball::between(0.0, 10.0) - Ball(cq);
  frame.offset[1] = Ball::between(-0.01, 0.01) - Ball(ce);
  frame.wide = 3;
  const auto q = Centred<2>::variable(Ball::between(0.0, 10.0), cq, 0, &frame);
  const auto e = Centred<2>::variable(Ball::between(-0.01, 0.01), ce, 1, &frame);
  const Centred<2> f = (q + e) - q;
  CHECK(f.over.lower() >= -0.0100001);
  CHECK(f.over.upper() <= 0.0100001);
  const Ball natural = (Ball::between(0.0, 10.0) + Ball::between(-0.01, 0.01)) - Ball::between(0.0, 10.0);
  CHECK(natural.upper() > 10.0);  // the natural extension alone
  // And it encloses every value at points of the box (a product and a quotient).
  const Centred<2> g = exp(q * e) / (q + 1.0);
  std::mt19937_64 rng(3);
  for (int k = 0; k < 200; ++k) {
    const double x = std::uniform_real_distribution<double>(0.0, 10.0)(rng);
    const double y = std::uniform_real_distribution<double>(-0.01, 0.01)(rng);
    const double v = std::exp(x * y) / (x + 1.0);
    CHECK(g.over.lower() <= v);
    CHECK(g.over.upper() >= v);
  }
}

TEST_CASE("the checker's closed loop encloses the double loop at points of its box", "[check]") {
  // The default study (the nominal-plant lemma) and configs/robust.toml (the mismatch lemma: a deviated plant
  // under f_ext; the box's deviations and f_ext are not 0, so a wrong mismatch force leaves the sampled values out).
  const bool robust = GENERATE(false, true);
  CAPTURE(robust);
  const study::Study s =
      robust ? study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/robust.toml") : study::default_study();
  const proofs::ProofSystem sys{model::Model<double>(s.plant.variant, s.plant.params), s.controller, s.region, s.proof};
  std::vector<double> lo, hi;
  proofs::region_bounds(s.region, lo, hi);
  // A small box inside the region, away from the layer: s_1 well outside it.
  std::vector<double> blo(lo.size()), bhi(lo.size()), mid(lo.size());
  for (std::size_t j = 0; j < lo.size(); ++j) {
    const double c = 0.5 * (lo[j] + hi[j]) + 0.3 * (hi[j] - lo[j]) * ((j % 3) - 1.0) * 0.5;
    const double w = 0.01 * (hi[j] - lo[j]);
    blo[j] = std::max(lo[j], c - w);
    bhi[j] = std::min(hi[j], c + w);
    mid[j] = 0.5 * (blo[j] + bhi[j]);
  }
  Frame<kVars> frame;
  for (int j = 0; j < kVars; ++j) {
    frame.offset[j] = Ball::between(blo[j], bhi[j]) - Ball(mid[j]);
    if (bhi[j] > blo[j]) frame.wide |= Dependence{1} << j;
  }
  std::vector<Region22> x(kVars);
  for (int j = 0; j < kVars; ++j) x[j] = Region22::variable(Ball::between(blo[j], bhi[j]), mid[j], j, &frame);
  const auto c = checker_loop(sys, proofs::unpack_point(x));
  REQUIRE(c.ok);
  CHECK_FALSE(c.structured_qdd);  // none of the structured forms of proofs/ and certify/
  CHECK_FALSE(c.structured_vdot);
  REQUIRE(c.Vdot.over.finite());
  std::mt19937_64 rng(5);
  for (int k = 0; k < 200; ++k) {
    std::vector<double> p(kVars);
    for (int j = 0; j < kVars; ++j) p[j] = std::uniform_real_distribution<double>(blo[j], bhi[j])(rng);
    const auto d = proofs::closed_loop(sys, proofs::unpack_point(p));
    REQUIRE(d.ok);
    CHECK(c.Vdot.over.lower() <= d.Vdot);
    CHECK(c.Vdot.over.upper() >= d.Vdot);
    for (int i = 0; i < 3; ++i) {
      CHECK(c.sdot_true[i].over.lower() <= d.sdot_true[i]);
      CHECK(c.sdot_true[i].over.upper() >= d.sdot_true[i]);
    }
  }
  // Tight enough to decide: the enclosure of V̇ is within a few times the spread of the sampled values.
  const double width = c.Vdot.over.upper() - c.Vdot.over.lower();
  INFO("V-dot enclosure " << c.Vdot.over.text());
  CHECK(width < 10.0);
}
