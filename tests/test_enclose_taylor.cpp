// The Taylor-series scalar (enclose/taylor.hpp) and the series of the plant's flow (enclose/plant_flow.hpp):
// coefficients against closed forms, the interval coefficients enclosing the double ones, and the flow's
// first coefficients against the simulator's right-hand side (the same eq. 1 in both).
#include <catch2/catch.hpp>
#include <cmath>

#include "enclose/plant_flow.hpp"
#include "simulation/plant_ode.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::enclose;

namespace {

constexpr int kN = 8;
using TD = Taylor<double, kN>;
using TI = Taylor<Interval, kN>;

// t ↦ a + t as a series.
template <class T>
T variable(double a) {
  T x(a);
  x.c[1] = 1.0;
  return x;
}

double factorial(int k) { return k <= 1 ? 1.0 : k * factorial(k - 1); }

bool contains(const Interval& x, double v) { return x.lower() <= v && v <= x.upper(); }

}  // namespace

TEST_CASE("Taylor series of exp, sin, cos, tanh, sqrt and a quotient match their closed forms", "[enclose]") {
  const double a = 0.3;
  const TD x = variable<TD>(a);
  const TD e = exp(x), s = sin(x), c = cos(x), q = TD(1.0) / (TD(1.0) - x + a), r = sqrt(x), th = tanh(x);
  for (int k = 0; k <= kN; ++k) {
    CHECK(e.c[k] == Approx(std::exp(a) / factorial(k)).epsilon(1e-13));
    // d^k sin = sin(a + kπ/2)
    CHECK(s.c[k] == Approx(std::sin(a + k * M_PI / 2) / factorial(k)).margin(1e-15));
    CHECK(c.c[k] == Approx(std::cos(a + k * M_PI / 2) / factorial(k)).margin(1e-15));
    CHECK(q.c[k] == Approx(1.0).epsilon(1e-13));  // 1/(1 − t) = Σ t^k
  }
  // sqrt(a + t) = √a (1 + t/(2a) − t²/(8a²) + ...), tanh' = 1 − tanh², tanh'' = −2 tanh (1 − tanh²)
  CHECK(r.c[1] == Approx(0.5 / std::sqrt(a)));
  CHECK(r.c[2] == Approx(-0.125 / std::pow(a, 1.5)));
  const double t0 = std::tanh(a);
  CHECK(th.c[1] == Approx(1 - t0 * t0));
  CHECK(th.c[2] == Approx(-t0 * (1 - t0 * t0)));
  // The order known: an operand known to order 2 gives a result known to order 2.
  TD partial = x;
  partial.n = 2;
  CHECK((partial * x).n == 2);
  CHECK((exp(partial)).n == 2);
}

TEST_CASE("Taylor series over intervals enclose the double series", "[enclose]") {
  const double a = 1.1;
  const TI xi = variable<TI>(a);
  const TD xd = variable<TD>(a);
  const TI yi = exp(sin(xi) * xi) / (TI(2.0) + cos(xi)) + tanh(xi) * sqrt(xi);
  const TD yd = exp(sin(xd) * xd) / (TD(2.0) + cos(xd)) + tanh(xd) * sqrt(xd);
  for (int k = 0; k <= kN; ++k) {
    INFO("coefficient " << k);
    CHECK(contains(yi.c[k], yd.c[k]));
    CHECK(boost::numeric::width(yi.c[k]) < 1e-12 * (1.0 + std::abs(yd.c[k])));
  }
}

TEST_CASE("The flow's series starts with the state and the simulator's right-hand side", "[enclose]") {
  const study::Study s = study::default_study();
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  sim::ClosedLoopSystem loop(plant);
  sim::PlantOde ode(loop);
  ode.held_tau = Vec3<double>(40.0, 500.0, 150.0);
  const double y[6] = {0.3, 0.8, 1.7, 2.0, -0.4, 0.9};
  double ydot[6];
  REQUIRE(ode.rhs(0.0, y, ydot) == 0);

  const model::Model<TI> series_plant = plant.cast<Interval>().cast<TI>();
  IVec6 y0;
  for (int i = 0; i < 6; ++i) y0[i] = Interval(y[i]);
  Vec3<Interval> tau;
  for (int i = 0; i < 3; ++i) tau[i] = Interval(ode.held_tau[i]);
  const Vec3<TI> no_force = Vec3<TI>::Constant(TI(0.0));
  const Vec6<TI> series = solution_series<Interval, kN>(series_plant, y0, tau, no_force);
  for (int i = 0; i < 6; ++i) {
    INFO("component " << i);
    CHECK(contains(series[i].c[0], y[i]));
    CHECK(series[i].c[1].lower() <= ydot[i] + 1e-12 * std::abs(ydot[i]));
    CHECK(series[i].c[1].upper() >= ydot[i] - 1e-12 * std::abs(ydot[i]));
    CHECK(series[i].n == kN);
  }
  // c_2 of q is c_1 of q̇ / 2 (q̇ = v).
  for (int i = 0; i < 3; ++i) CHECK(boost::numeric::median(series[i].c[2]) == Approx(ydot[3 + i] / 2).epsilon(1e-12));
}

TEST_CASE("A Picard a-priori enclosure contains the flow over the step and fails closed on a long step", "[enclose]") {
  const study::Study s = study::default_study();
  const model::Model<Interval> plant = model::Model<double>(s.plant.variant, s.plant.params).cast<Interval>();
  IVec6 y0;
  const double y[6] = {0.3, 0.8, 1.7, 2.0, -0.4, 0.9};
  for (int i = 0; i < 6; ++i) y0[i] = Interval(y[i]);
  const Vec3<Interval> tau(Interval(40.0), Interval(500.0), Interval(150.0));
  const Vec3<Interval> none = Vec3<Interval>::Constant(Interval(0.0));
  const auto rhs = [&](const IVec6& b) { return plant_rhs<Interval>(plant, b, tau, none); };
  const std::optional<IVec6> b = picard_enclosure(y0, Interval(1e-3), rhs);
  REQUIRE(b);
  for (int i = 0; i < 6; ++i) CHECK(contains((*b)[i], y[i]));
  // q̇1 = 2 over 1 ms: q1 stays within [0.3, 0.3 + 2e-3 (+ the acceleration's share)].
  CHECK((*b)[0].upper() > 0.3 + 1.9e-3);
  CHECK((*b)[0].upper() < 0.3 + 2.2e-3);
  // A step of 100 s cannot be enclosed a priori by a box (q grows without bound): no box, not a wrong one.
  CHECK_FALSE(picard_enclosure(y0, Interval(100.0), rhs));
}
