// Metrics on hand-built series with known answers (exponential and underdamped step responses, a
// sinusoidal torque), plus the fail-closed cases: never settled, never reached, failed run.
#include <catch2/catch.hpp>

#include <cmath>

#include "simulation/metrics.hpp"

using namespace afsmc;
using namespace afsmc::sim;

namespace {

constexpr double kPi = 3.14159265358979323846;

// 5 s at 1 ms. Joint 1: q = 1 − e^{−2t}; joint 2: q = 1 − e^{−t} cos 5t (underdamped);
// joint 3: stuck at 0.5 of a unit step (never settles). s = 3e on every joint; τ1 = 2 sin 2πt.
SimulationResult synthetic() {
  SimulationResult r;
  for (int k = 0; k <= 5000; ++k) {
    Sample s;
    s.t = k * 1e-3;
    s.q_des = Vec3<double>(1.0, 1.0, 1.0);
    s.q = Vec3<double>(1.0 - std::exp(-2.0 * s.t), 1.0 - std::exp(-s.t) * std::cos(5.0 * s.t), k == 0 ? 0.0 : 0.5);
    s.e = s.q_des - s.q;
    s.s = 3.0 * s.e;
    s.tau = Vec3<double>(2.0 * std::sin(2.0 * kPi * s.t), 1.0, 0.0);
    s.V = 0.5 * s.s.squaredNorm();
    r.series.push_back(s);
  }
  r.end_time = 5.0;
  return r;
}

}  // namespace

TEST_CASE("integral errors, settling, overshoot of an exponential step response", "[sim][metrics]") {
  const Metrics m = compute_metrics(synthetic(), Vec3<double>(0.3, 0.3, 0.3));
  REQUIRE(m.complete);
  const JointMetrics& j = m.joint[0];
  const double T = 5.0;
  CHECK(j.step_size == Approx(1.0));
  CHECK(j.iae == Approx((1.0 - std::exp(-2.0 * T)) / 2.0).epsilon(1e-6));
  CHECK(j.ise == Approx((1.0 - std::exp(-4.0 * T)) / 4.0).epsilon(1e-5));  // trapezoid error h²/12·4
  CHECK(j.itae == Approx(0.25 - std::exp(-2.0 * T) * (2.0 * T + 1.0) / 4.0).epsilon(1e-6));
  REQUIRE(j.settled);
  CHECK(j.settling_time == Approx(std::log(50.0) / 2.0).margin(1e-3));  // e^{−2t} = 0.02
  CHECK(j.max_error_after_settling <= 0.02);
  CHECK(j.overshoot_pct == 0.0);
  CHECK(j.steady_state_error == Approx(std::exp(-2.0 * 4.75)).epsilon(0.05));  // ≈ mean over [4.5, 5]
  REQUIRE(j.reached);
  CHECK(j.reaching_time == Approx(std::log(10.0) / 2.0).margin(1e-3));  // 3e^{−2t} = 0.3
}

TEST_CASE("overshoot of an underdamped response is found, and is 0 for the monotone one", "[sim][metrics]") {
  const Metrics m = compute_metrics(synthetic(), Vec3<double>(0.3, 0.3, 0.3));
  // max of −e = e^{−t} cos 5t past the target: at 5t = π − atan(1/5).
  const double t_star = (kPi - std::atan(0.2)) / 5.0;
  CHECK(m.joint[1].overshoot_pct == Approx(100.0 * std::exp(-t_star) * std::cos(kPi - 5.0 * t_star)).epsilon(1e-4));
  CHECK(m.joint[1].overshoot_pct > 50.0);
  CHECK(m.joint[1].settled);
  CHECK(m.joint[0].overshoot_pct == 0.0);
}

TEST_CASE("torque metrics of τ = 2 sin 2πt over 5 periods", "[sim][metrics]") {
  const Metrics m = compute_metrics(synthetic(), Vec3<double>(0.3, 0.3, 0.3));
  const JointMetrics& j = m.joint[0];
  CHECK(j.peak_torque == Approx(2.0).epsilon(1e-5));
  CHECK(j.control_energy == Approx(10.0).epsilon(1e-4));  // ∫ 4 sin² = 2 per second
  CHECK(j.rms_torque == Approx(std::sqrt(2.0)).epsilon(1e-4));
  CHECK(j.chattering == Approx(40.0).epsilon(1e-4));  // total variation 4·amplitude per period
  CHECK(m.joint[1].chattering == 0.0);                // constant torque: no variation
}

TEST_CASE("a response that never settles or reaches is NaN with its flag down, not a number", "[sim][metrics]") {
  const Metrics m = compute_metrics(synthetic(), Vec3<double>(0.3, 0.3, 0.3));
  const JointMetrics& j = m.joint[2];
  CHECK_FALSE(j.settled);
  CHECK(std::isnan(j.settling_time));
  CHECK(std::isnan(j.max_error_after_settling));
  CHECK_FALSE(j.reached);  // s = 1.5 for ever: outside the layer, no sign change
  CHECK(std::isnan(j.reaching_time));
  CHECK(j.steady_state_error == Approx(0.5));
}

TEST_CASE("a sign change of s counts as reaching even with φ = 0", "[sim][metrics]") {
  const Metrics m = compute_metrics(synthetic(), Vec3<double>::Zero());
  // Joint 2's s = 3e^{−t}cos 5t first changes sign after 5t = π/2.
  REQUIRE(m.joint[1].reached);
  CHECK(m.joint[1].reaching_time == Approx(kPi / 10.0).margin(1e-3));
  CHECK_FALSE(m.joint[0].reached);  // never 0, never changes sign
}

TEST_CASE("V increases are counted outside the boundary layer only", "[sim][metrics]") {
  SimulationResult r = synthetic();
  // Joint 3's constant s = 1.5 keeps every sample outside a layer of 0.3; V from synthetic() is
  // non-increasing only where joint 2's oscillation does not pump it: count those increases.
  const Metrics m = compute_metrics(r, Vec3<double>(0.3, 0.3, 0.3));
  CHECK(m.lyapunov_intervals_outside == 5000);
  CHECK(m.lyapunov_increases > 0);
  CHECK_FALSE(m.lyapunov_monotone());
  // A strictly decreasing V has none.
  for (std::size_t k = 0; k < r.series.size(); ++k) r.series[k].V = 10.0 - 1e-3 * static_cast<double>(k);
  const Metrics d = compute_metrics(r, Vec3<double>(0.3, 0.3, 0.3));
  CHECK(d.lyapunov_increases == 0);
  CHECK(d.lyapunov_monotone());
  // Inside a wide layer nothing is counted, whatever V does.
  const Metrics w = compute_metrics(synthetic(), Vec3<double>(100.0, 100.0, 100.0));
  CHECK(w.lyapunov_intervals_outside == 0);
}

TEST_CASE("metrics of a failed or empty run are incomplete", "[sim][metrics]") {
  SimulationResult r = synthetic();
  r.status = RunStatus::Diverged;
  const Metrics m = compute_metrics(r, Vec3<double>(0.3, 0.3, 0.3));
  CHECK_FALSE(m.complete);
  CHECK(m.status == "diverged");
  SimulationResult empty;
  const Metrics e = compute_metrics(empty, Vec3<double>(0.3, 0.3, 0.3));
  CHECK_FALSE(e.complete);
  CHECK(std::isnan(e.joint[0].iae));
  CHECK(compute_metrics(synthetic(), Vec3<double>(0.3, 0.3, 0.3)).complete);
}
