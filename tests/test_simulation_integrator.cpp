// The CVODE wrapper and the RK4 reference on ODEs with known solutions: agreement with the analytic
// solution, RK4's fourth order, root location, and every failure path (flag + name, not garbage).
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "simulation/cvode_integrator.hpp"
#include "simulation/rk4.hpp"

using namespace afsmc;
using namespace afsmc::sim;

namespace {

// y'' = −ω² y as a first-order system; y = cos ωt, y' = −ω sin ωt from (1, 0).
OdeSystem oscillator(double omega) {
  OdeSystem s;
  s.size = 2;
  s.rhs = [omega](double, const double* y, double* yd) {
    yd[0] = y[1];
    yd[1] = -omega * omega * y[0];
    return 0;
  };
  return s;
}

// Logistic y' = r y (1 − y): y(t) = 1 / (1 + (1/y0 − 1) e^{−r t}). Nonlinear, written on Eigen maps.
OdeSystem logistic(double r) {
  OdeSystem s;
  s.size = 1;
  s.rhs = eigen_rhs(1, [r](double, ConstStateMap y, StateMap yd) {
    yd[0] = r * y[0] * (1.0 - y[0]);
    return 0;
  });
  return s;
}
double logistic_exact(double r, double y0, double t) { return 1.0 / (1.0 + (1.0 / y0 - 1.0) * std::exp(-r * t)); }

IntegratorConfig tight() {
  IntegratorConfig c;
  c.rtol = 1e-10;
  c.atol = 1e-12;
  return c;
}

// Largest |y(t_k) − cos ω t_k| on a 0.01 s grid to t_end.
template <class Integrator>
double oscillator_error(Integrator& integ, double omega, double t_end) {
  const double y0[2] = {1.0, 0.0};
  integ.reset(0.0, y0);
  double worst = 0.0;
  for (int k = 1; k * 0.01 <= t_end + 1e-12; ++k) {
    const double t = k * 0.01;
    REQUIRE(integ.advance(t).status == AdvanceStatus::Reached);
    worst = std::max(worst, std::abs(integ.state()[0] - std::cos(omega * t)));
    worst = std::max(worst, std::abs(integ.state()[1] + omega * std::sin(omega * t)) / omega);
  }
  return worst;
}

}  // namespace

TEST_CASE("CVODE matches the analytic oscillator to 1e-7 over 10 s at rtol 1e-10", "[sim][cvode]") {
  CvodeIntegrator cv(oscillator(2.0), tight());
  const double err = oscillator_error(cv, 2.0, 10.0);
  WARN("CVODE oscillator max error over 10 s (3 periods+): " << err);
  CHECK(err < 1e-7);
  // The same comparison against a wrong ODE (ω off by 0.1 %) is far outside the bound: it can fail.
  CvodeIntegrator wrong(oscillator(2.002), tight());
  CHECK(oscillator_error(wrong, 2.0, 10.0) > 1e-3);
}

TEST_CASE("CVODE matches the analytic logistic solution, written on Eigen maps", "[sim][cvode]") {
  CvodeIntegrator cv(logistic(3.0), tight());
  const double y0 = 0.01;
  cv.reset(0.0, &y0);
  double worst = 0.0;
  for (int k = 1; k <= 50; ++k) {
    REQUIRE(cv.advance(0.1 * k).status == AdvanceStatus::Reached);
    CHECK(cv.time() == 0.1 * k);  // a stop time: exactly at the output time
    worst = std::max(worst, std::abs(cv.state()[0] - logistic_exact(3.0, y0, 0.1 * k)));
  }
  WARN("CVODE logistic max error over 5 s: " << worst);
  CHECK(worst < 1e-8);
  CHECK(cv.stats().steps > 0);
  CHECK(cv.stats().rhs_evals > cv.stats().steps);
}

TEST_CASE("RK4 reference: fourth-order convergence and 1e-10 agreement at h = 1.25e-3", "[sim][rk4]") {
  // Steps that divide the 0.01 s output grid, so each is exactly h.
  Rk4Integrator coarse(oscillator(2.0), 5e-3), fine(oscillator(2.0), 2.5e-3), finest(oscillator(2.0), 1.25e-3);
  const double e4 = oscillator_error(coarse, 2.0, 5.0), e2 = oscillator_error(fine, 2.0, 5.0),
               e1 = oscillator_error(finest, 2.0, 5.0);
  WARN("RK4 oscillator errors at h = 5e-3, 2.5e-3, 1.25e-3: " << e4 << ", " << e2 << ", " << e1);
  // Halving h divides the error by 2⁴ = 16 for a fourth-order method (a first-order one would give 2).
  CHECK(e4 / e2 == Approx(16.0).epsilon(0.1));
  CHECK(e2 / e1 == Approx(16.0).epsilon(0.1));
  CHECK(e1 < 1e-10);
}

// What a test expects of each integrator: how it is made, how closely it locates a root (CVODE to its root
// tolerance; RK4 detects a sign change and reports the end of that step), its name for a root return.
template <class Integrator>
struct IntegratorTraits;
template <>
struct IntegratorTraits<CvodeIntegrator> {
  static CvodeIntegrator make(OdeSystem s) { return CvodeIntegrator(std::move(s), tight()); }
  static constexpr double root_before = 1e-10, root_after = 1e-10;
  static constexpr const char* root_flag = "CV_ROOT_RETURN";
};
template <>
struct IntegratorTraits<Rk4Integrator> {
  static constexpr double step = 0.01;
  static Rk4Integrator make(OdeSystem s) { return Rk4Integrator(std::move(s), step); }
  static constexpr double root_before = 1e-12, root_after = step + 1e-12;
  static constexpr const char* root_flag = "RK4_ROOT";
};

TEMPLATE_TEST_CASE("an integrator locates a root: CVODE to the root tolerance, RK4 to its step", "[sim][roots]",
                   CvodeIntegrator, Rk4Integrator) {
  using Traits = IntegratorTraits<TestType>;
  OdeSystem s;  // y' = 1 from 0: g = y − 0.3 vanishes at t = 0.3
  s.size = 1;
  s.rhs = [](double, const double*, double* yd) {
    yd[0] = 1.0;
    return 0;
  };
  s.num_roots = 1;
  s.roots = [](double, const double* y, double* g) {
    g[0] = y[0] - 0.3;
    return 0;
  };
  const double y0 = 0.0;
  TestType integ = Traits::make(s);
  integ.reset(0.0, &y0);
  const AdvanceResult a = integ.advance(1.0);
  REQUIRE(a.status == AdvanceStatus::Root);
  CHECK(a.flag_name == Traits::root_flag);
  CHECK(a.t >= 0.3 - Traits::root_before);
  CHECK(a.t <= 0.3 + Traits::root_after);
  REQUIRE(a.roots_found.size() == 1);
  CHECK(a.roots_found[0] == 1);  // g increasing through 0
}

TEST_CASE("CVODE failures come back with the flag and CVODE's name for it", "[sim][cvode]") {
  SECTION("a right-hand side that refuses for good") {
    OdeSystem s = logistic(1.0);
    s.rhs = [](double t, const double*, double* yd) {
      yd[0] = 1.0;
      return t > 0.5 ? -1 : 0;
    };
    CvodeIntegrator cv(s, tight());
    const double y0 = 0.5;
    cv.reset(0.0, &y0);
    const AdvanceResult a = cv.advance(1.0);
    CHECK(a.status == AdvanceStatus::Failed);
    CHECK(a.rhs_failed);
    CHECK(a.flag_name == "CV_RHSFUNC_FAIL");
    CHECK(a.t <= 0.5 + 1e-12);  // the last time reached, not the target
    CHECK_FALSE(a.message.empty());
  }
  SECTION("too much work") {
    IntegratorConfig c = tight();
    c.max_steps = 5;
    CvodeIntegrator cv(oscillator(50.0), c);
    const double y0[2] = {1.0, 0.0};
    cv.reset(0.0, y0);
    const AdvanceResult a = cv.advance(10.0);
    CHECK(a.status == AdvanceStatus::Failed);
    CHECK_FALSE(a.rhs_failed);
    CHECK(a.flag == -1);
    CHECK(a.flag_name == "CV_TOO_MUCH_WORK");
  }
  SECTION("bad tolerances at set-up throw IntegratorError with the flag name") {
    IntegratorConfig c;
    c.rtol = -1.0;
    try {
      CvodeIntegrator cv(oscillator(1.0), c);
      FAIL("no exception");
    } catch (const IntegratorError& e) {
      CHECK(e.flag_name() == "CV_ILL_INPUT");
      CHECK(std::string(e.what()).find("CVodeSStolerances") != std::string::npos);
    }
  }
  SECTION("an exception in the right-hand side reaches the caller, not CVODE's C stack") {
    OdeSystem s = logistic(1.0);
    s.rhs = [](double, const double*, double*) -> int { throw std::runtime_error("boom"); };
    CvodeIntegrator cv(s, tight());
    const double y0 = 0.5;
    cv.reset(0.0, &y0);
    CHECK_THROWS_WITH(cv.advance(1.0), "boom");
  }
}

TEMPLATE_TEST_CASE("reset() restarts the solution and counts the restart", "[sim][cvode][rk4]", CvodeIntegrator,
                   Rk4Integrator) {
  TestType integ = IntegratorTraits<TestType>::make(logistic(2.0));
  const double a = 0.2, b = 0.9;
  integ.reset(0.0, &a);
  REQUIRE(integ.advance(1.0).status == AdvanceStatus::Reached);
  integ.reset(1.0, &b);  // a new initial value at t = 1: the old history must not leak in
  REQUIRE(integ.advance(2.0).status == AdvanceStatus::Reached);
  CHECK(integ.state()[0] == Approx(logistic_exact(2.0, b, 1.0)).margin(1e-8));
  CHECK(integ.stats().resets == 1);
  CHECK(integ.last_initial_step() > 0.0);
}
