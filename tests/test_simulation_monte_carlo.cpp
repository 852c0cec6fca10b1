// The Monte Carlo runner: bitwise-identical results for 1 and 2 threads, replayable draws, and
// failed runs excluded from the statistics (fail closed).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "common/errors.hpp"
#include "common/rng.hpp"
#include "simulation/monte_carlo.hpp"
#include "test_simulation_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::sim;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every metric, draw and status of two campaigns, bit for bit.
bool identical(const MonteCarloResult& a, const MonteCarloResult& b) {
  if (a.runs.size() != b.runs.size()) return false;
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    const MonteCarloRun &x = a.runs[i], &y = b.runs[i];
    if (x.status != y.status || x.message != y.message || x.draw.seed != y.draw.seed) return false;
    for (int j = 0; j < 3; ++j) {
      if (!same_bits(x.draw.q0[j], y.draw.q0[j])) return false;
      for (const JointMetricField& f : joint_metric_fields()) {
        if (!same_bits(x.metrics.joint[static_cast<std::size_t>(j)].*f.value,
                       y.metrics.joint[static_cast<std::size_t>(j)].*f.value))
          return false;
      }
    }
    if (x.metrics.lyapunov_increases != y.metrics.lyapunov_increases) return false;
  }
  for (std::size_t m = 0; m < a.summary.metrics.size(); ++m) {
    for (std::size_t j = 0; j < 3; ++j) {
      if (!same_bits(a.summary.metrics[m].mean[j], b.summary.metrics[m].mean[j])) return false;
      if (!same_bits(a.summary.metrics[m].max[j], b.summary.metrics[m].max[j])) return false;
    }
  }
  return true;
}

Scenario short_scenario() {
  Scenario s;
  s.duration = 0.3;
  return s;
}

MonteCarloConfig small(int threads, std::uint64_t seed = 7) {
  MonteCarloConfig c;
  c.runs = 6;
  c.threads = threads;
  c.seed = seed;
  return c;
}

const model::Model<double> kLagrangian(model::Variant::Lagrangian, model::Parameters<double>{});

}  // namespace

TEST_CASE("Monte Carlo: 1 and 2 threads give bitwise-identical runs and statistics", "[sim][monte_carlo]") {
  const control::ControllerConfig cc;
  const MonteCarloResult one = run_monte_carlo(kLagrangian, cc, short_scenario(), IntegratorConfig{}, small(1));
  const MonteCarloResult two = run_monte_carlo(kLagrangian, cc, short_scenario(), IntegratorConfig{}, small(2));
  REQUIRE(one.runs.size() == 6);
  CHECK(one.summary.complete == 6);
  CHECK(identical(one, two));
  // The comparison does see a different campaign (another seed): it can fail.
  const MonteCarloResult other = run_monte_carlo(kLagrangian, cc, short_scenario(), IntegratorConfig{}, small(2, 8));
  CHECK_FALSE(identical(one, other));
}

TEST_CASE("Monte Carlo draws are replayable from (seed, index) and stay in their ranges", "[sim][monte_carlo]") {
  const Scenario sc = short_scenario();
  const MonteCarloConfig c = small(1);
  const model::Parameters<double> p;
  for (int i = 0; i < 50; ++i) {
    const MonteCarloDraw d = draw_run(p, sc, c, i);
    CHECK(d.seed == derive_seed(c.seed, static_cast<std::uint64_t>(i)));
    for (int j = 0; j < 3; ++j) CHECK(std::abs(d.q0[j] - sc.q0[j]) <= c.q0_spread[j]);
    CHECK(std::abs(d.plant.m2 / p.m2 - 1.0) <= c.parameter_deviation);
    CHECK(std::abs(d.plant.Iz / p.Iz - 1.0) <= c.parameter_deviation);
    CHECK(d.disturbance.kind == control::DisturbanceKind::Noise);
    const MonteCarloDraw again = draw_run(p, sc, c, i);
    CHECK(same_bits(again.plant.m3, d.plant.m3));
    CHECK(again.disturbance.seed == d.disturbance.seed);
  }
  CHECK(draw_run(p, sc, c, 0).plant.m1 != draw_run(p, sc, c, 1).plant.m1);
}

TEST_CASE("failed runs are counted and kept out of the statistics", "[sim][monte_carlo]") {
  const control::ControllerConfig cc = test::printed_controller();
  const model::Model<double> printed = test::printed_plant();
  Scenario sc;
  sc.duration = 1.5;
  MonteCarloConfig c = small(2);
  c.runs = 4;
  const MonteCarloResult r = run_monte_carlo(printed, cc, sc, IntegratorConfig{}, c);
  int not_ok = 0;
  for (const MonteCarloRun& run : r.runs) not_ok += run.status != RunStatus::Ok ? 1 : 0;
  CHECK(not_ok > 0);
  CHECK(r.summary.failures == not_ok);
  CHECK(r.summary.complete + r.summary.failures == 4);
  if (r.summary.complete == 0) {
    for (const MetricStatistics& m : r.summary.metrics) CHECK(std::isnan(m.mean[0]));
  }
  CHECK(r.summary.by_status.count("mass_matrix_indefinite") == 1);
}

TEST_CASE("bad Monte Carlo settings are InputErrors naming the field", "[sim][monte_carlo][input]") {
  const control::ControllerConfig cc;
  MonteCarloConfig c = small(1);
  c.runs = 0;
  CHECK_THROWS_AS(run_monte_carlo(kLagrangian, cc, short_scenario(), IntegratorConfig{}, c), InputError);
  c = small(1);
  c.parameter_deviation = 1.5;
  try {
    run_monte_carlo(kLagrangian, cc, short_scenario(), IntegratorConfig{}, c);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.field() == "monte_carlo.parameter_deviation");
  }
}
