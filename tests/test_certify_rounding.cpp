// The soundness assumptions of the enclosures (proofs/README.md, "Certified enclosures"): every interval
// operation contains the exact real result of its double operands. The exact result is known without
// higher precision through error-free transformations (TwoSum; fma for products and quotients), and the
// transcendental functions are checked against long double. Each check fails if the outward step is
// removed (round-to-nearest bounds): the cases are chosen so that the exact result is not a double.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <iterator>
#include <random>
#include <vector>

#include "certify/grad_interval.hpp"
#include "common/scalar.hpp"

using namespace afsmc;

namespace {

// Where the exact value a ∘ b lies relative to its rounded r: −1 below, 0 equal, +1 above.
int side_of_sum(double a, double b, double r) {
  const double bb = r - a;
  const double err = (a - (r - bb)) + (b - bb);  // TwoSum: a + b = r + err exactly
  return err > 0 ? 1 : (err < 0 ? -1 : 0);
}
int side_of_product(double a, double b, double r) {
  const double err = std::fma(a, b, -r);  // a·b − r exactly
  return err > 0 ? 1 : (err < 0 ? -1 : 0);
}
int side_of_quotient(double a, double b, double r) {
  const double res = std::fma(-r, b, a);  // a − r·b exactly; a/b − r has the sign of res·b
  const double s = b > 0 ? res : -res;
  return s > 0 ? 1 : (s < 0 ? -1 : 0);
}

// The interval contains the exact value that lies on `side` of the rounded result r.
bool contains_exact(const Interval& x, double r, int side) {
  if (side == 0) return x.lower() <= r && r <= x.upper();
  return side > 0 ? (x.lower() <= r && x.upper() > r) : (x.upper() >= r && x.lower() < r);
}

}  // namespace

TEST_CASE("outward rounding: 0.1 + 0.2 encloses the exact sum, which round-to-nearest misses", "[certify][rounding]") {
  const double a = 0.1, b = 0.2, r = a + b;
  REQUIRE(side_of_sum(a, b, r) != 0);  // the exact sum is not a double: a nearest-rounded [r, r] misses it
  const Interval s = Interval(a) + Interval(b);
  CHECK(contains_exact(s, r, side_of_sum(a, b, r)));
  CHECK(s.lower() < r);
  CHECK(s.upper() > r);
  // Width: one to about two ulps each side, not more (the step is |x|·2⁻⁵² + 2⁻¹⁰⁷⁴).
  CHECK(s.upper() - s.lower() <= 5 * (std::nextafter(r, 1.0) - r));
}

TEST_CASE("outward rounding: products, quotients and square roots enclose the exact result", "[certify][rounding]") {
  const double a = 0.1, b = 3.0;
  const double p = a * b;
  REQUIRE(side_of_product(a, b, p) != 0);
  CHECK(contains_exact(Interval(a) * Interval(b), p, side_of_product(a, b, p)));
  const double q = 1.0 / 3.0;
  REQUIRE(side_of_quotient(1.0, 3.0, q) != 0);
  CHECK(contains_exact(Interval(1.0) / Interval(3.0), q, side_of_quotient(1.0, 3.0, q)));
  const Interval r = boost::numeric::sqrt(Interval(2.0));
  CHECK(r.lower() * r.lower() < 2.0);  // both bounds rounded: lower² < 2 < upper²
  CHECK(r.upper() * r.upper() > 2.0);
}

TEST_CASE("outward rounding: exp, sin, cos, tanh enclose the long double values", "[certify][rounding]") {
  for (double x : {0.1, -0.7, 1.3, 2.5, -3.0, 0.0625}) {
    INFO("x = " << x);
    const Interval xi(x);
    const long double lx = x;
    auto inside = [](const Interval& i, long double v) {
      return static_cast<long double>(i.lower()) <= v && v <= static_cast<long double>(i.upper());
    };
    CHECK(inside(boost::numeric::exp(xi), std::exp(lx)));
    CHECK(inside(boost::numeric::sin(xi), std::sin(lx)));
    CHECK(inside(boost::numeric::cos(xi), std::cos(lx)));
    CHECK(inside(boost::numeric::tanh(xi), std::tanh(lx)));
  }
}

TEST_CASE("outward rounding: random +, x, / of doubles enclose the exact result (rapidcheck)", "[certify][rounding]") {
  rc::prop("interval arithmetic contains the exact real result", [] {
    const double a = std::ldexp(*rc::gen::inRange(-(1 << 30), 1 << 30) + 0.5, *rc::gen::inRange(-60, 30));
    const double b = std::ldexp(*rc::gen::inRange(1, 1 << 30) + 0.25, *rc::gen::inRange(-60, 30)) *
                     (*rc::gen::arbitrary<bool>() ? 1.0 : -1.0);
    const double s = a + b, p = a * b, q = a / b;
    RC_ASSERT(contains_exact(Interval(a) + Interval(b), s, side_of_sum(a, b, s)));
    RC_ASSERT(contains_exact(Interval(a) * Interval(b), p, side_of_product(a, b, p)));
    RC_ASSERT(contains_exact(Interval(a) / Interval(b), q, side_of_quotient(a, b, q)));
    // Interval operands: the bounds are outward too.
    const Interval x(std::min(a, b), std::max(a, b));
    const Interval sq = boost::numeric::square(x);
    RC_ASSERT(sq.lower() <= std::min(a * a, b * b) || (a < 0) != (b < 0));
    RC_ASSERT(sq.upper() >= std::max(a * a, b * b));
  });
}

TEST_CASE("outward rounding: infinities and zero step as nextafter does", "[certify][rounding]") {
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(OutwardRounding::down(inf) == std::numeric_limits<double>::max());
  CHECK(OutwardRounding::up(inf) == inf);
  CHECK(OutwardRounding::down(0.0) < 0.0);
  CHECK(OutwardRounding::up(0.0) > 0.0);
  const double tiny = std::numeric_limits<double>::denorm_min();
  CHECK(OutwardRounding::down(tiny) < tiny);
  CHECK(OutwardRounding::up(-tiny) > -tiny);
  CHECK(std::isnan(OutwardRounding::up(std::numeric_limits<double>::quiet_NaN())));
}

namespace {

// Bounds that hit every branch of Boost's product: signs, the point 0 and ±0, subnormals, overflow,
// infinities.
double special_bound(std::mt19937_64& rng) {
  static const double special[] = {0.0, -0.0, 1e-310, -4.9e-324, 1e-170, 1e300, -1e300, INFINITY, -INFINITY, 1.0};
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const std::uint64_t k = rng() % 20;
  return k < std::size(special) ? special[k] : u(rng);
}

// The same bits, or both empty.
bool same(const Interval& a, const Interval& b) {
  const bool empty_a = std::isnan(a.lower()) || std::isnan(a.upper());
  const bool empty_b = std::isnan(b.lower()) || std::isnan(b.upper());
  if (empty_a || empty_b) return empty_a && empty_b;
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

TEST_CASE("interval product: the branch-free x*y equals Boost's bit for bit, edge cases included",
          "[certify][rounding]") {
  std::mt19937_64 rng(2026);
  std::vector<Interval> xs{Interval(0.0),           Interval::whole(),         Interval::empty(),
                           Interval(0.0, INFINITY), Interval(-INFINITY, -1.0), Interval(-1.0, 0.0),
                           Interval(-0.0, 0.0)};
  for (int i = 0; i < 600; ++i) {
    double a = special_bound(rng), b = special_bound(rng);
    if (a > b) std::swap(a, b);
    xs.emplace_back(a, b);
  }
  std::size_t differ = 0;
  for (const Interval& x : xs)
    for (const Interval& y : xs) {
      const Interval ours = x * y;  // afsmc::operator*, by ADL
      const Interval theirs = boost::numeric::operator*(x, y);
      if (!same(ours, theirs)) {
        if (differ++ < 3)
          FAIL_CHECK("[" << x.lower() << ", " << x.upper() << "] x [" << y.lower() << ", " << y.upper() << "]: ["
                         << ours.lower() << ", " << ours.upper() << "] vs Boost's [" << theirs.lower() << ", "
                         << theirs.upper() << "]");
      }
    }
  CHECK(differ == 0);
  Interval z(-1.5, 2.0);
  z *= Interval(-3.0, 0.5);  // Boost's *= reaches the same product
  CHECK(same(z, boost::numeric::operator*(Interval(-1.5, 2.0), Interval(-3.0, 0.5))));
}

TEST_CASE("centred form: c + sum g_j dx_j on the bounds equals Interval's * and += term by term, bit for bit",
          "[certify][rounding]") {
  // GradInterval's tighten takes the sum on the bounds where every dx_j straddles 0; here the deviations of a
  // box from its centre (the case it serves), and bounds of every kind, signs, 0, infinities and empty.
  constexpr int N = 6;
  std::mt19937_64 rng(2027);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  auto any_interval = [&] {
    if (rng() % 25 == 0) return Interval::empty();
    double a = special_bound(rng), b = special_bound(rng);
    if (a > b) std::swap(a, b);
    return Interval(a, b);
  };
  std::size_t differ = 0, straddling = 0;
  for (int i = 0; i < 20000; ++i) {
    std::array<Interval, N> g, dx;
    for (int j = 0; j < N; ++j) {
      g[j] = rng() % 4 == 0 ? any_interval() : Interval(std::min(u(rng), 0.0), std::max(u(rng), 0.0)) * u(rng);
      const double lo = u(rng), hi = u(rng), mid = 0.5 * (std::min(lo, hi) + std::max(lo, hi));
      dx[j] = rng() % 8 == 0 ? any_interval() : Interval(std::min(lo, hi), std::max(lo, hi)) - Interval(mid);
    }
    const Interval c = rng() % 10 == 0 ? any_interval() : Interval(u(rng)) + Interval(0.0, 1e-3);
    const auto nz = static_cast<certify::VariableMask>(rng() % (1u << N));
    Interval reference = c;
    certify::each_variable(nz, [&](int j) { reference += g[j] * dx[j]; });
    const Interval ours = certify::centred_form<N>(c, g, nz, dx);
    bool all_straddle = true;
    certify::each_variable(nz, [&](int j) { all_straddle &= dx[j].lower() <= 0.0 && dx[j].upper() >= 0.0; });
    straddling += all_straddle;
    if (!same(ours, reference) && differ++ < 3)
      FAIL_CHECK("case " << i << ": [" << ours.lower() << ", " << ours.upper() << "] vs [" << reference.lower() << ", "
                         << reference.upper() << "]");
  }
  CHECK(differ == 0);
  CHECK(straddling > 10000);  // most cases take the sum on the bounds
}
