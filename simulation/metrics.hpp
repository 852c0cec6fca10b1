#pragma once
// Performance metrics of one closed-loop run, per joint, computed on the sample grid.
// Integrals of e use the trapezoid rule; integrals of τ use the left rectangle, which is exact for a
// held (zero-order-hold) torque and first-order otherwise. A quantity that does not exist for the run
// (never settled, never reached the layer) is NaN with its flag false — never a made-up number.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "simulation/closed_loop.hpp"

namespace afsmc::sim {

struct JointMetrics {
  double iae = 0.0;        // ∫|e| dt
  double ise = 0.0;        // ∫e² dt
  double itae = 0.0;       // ∫t|e| dt
  double step_size = 0.0;  // |q_d(end) − q(0)|: the reference of the 2 % band and the overshoot
  bool settled = false;
  double settling_time = 0.0;             // first t after which |e| ≤ 2 % of step_size for good; NaN if never
  double overshoot_pct = 0.0;             // max over the run of the travel past q_d, in % of step_size (≥ 0)
  double steady_state_error = 0.0;        // mean |e| over the last 10 % of the run
  double max_error_after_settling = 0.0;  // max |e| for t ≥ settling_time; NaN if never settled
  bool reached = false;
  double reaching_time = 0.0;   // first |s| ≤ φ, or first sign change of s; NaN if neither
  double peak_torque = 0.0;     // max |τ|
  double rms_torque = 0.0;      // sqrt(∫τ² / T)
  double control_energy = 0.0;  // ∫τ² dt
  double chattering = 0.0;      // total variation Σ|τ_k+1 − τ_k|
};

struct Metrics {
  bool complete = false;  // false when the run did not end ok (the numbers cover a partial run only) or a
                          // metric is not finite
  std::string status;     // the run's status
  std::string nonfinite;  // the first metric that is not finite ("control_energy[1] = inf"), or empty
  double duration = 0.0;  // time covered by the series
  std::array<JointMetrics, 3> joint;
  // V = ½ sᵀMs between consecutive samples where the first is outside the boundary layer (some
  // |s_i| > φ_i): how often it increased, out of how many such intervals.
  int lyapunov_increases = 0;
  int lyapunov_intervals_outside = 0;
  bool lyapunov_monotone() const { return lyapunov_increases == 0; }
};

// `phi`: the boundary layer φ_i (0 for sign switching: only the sign change counts as reaching).
// A metric that overflows (∫τ² of a huge but finite torque) or is NaN where it should be defined makes
// the metrics incomplete and is named in `nonfinite`: such numbers are never reported as a result.
Metrics compute_metrics(const SimulationResult& run, const Vec3<double>& phi);

// compute_metrics(), and a run that ended ok but whose metrics are not finite is not ok either: its
// status becomes NonFinite with the metric in its message. For every caller that reports a run.
Metrics compute_metrics_or_fail(SimulationResult& run, const Vec3<double>& phi);

// The per-joint metrics by name, for tables, JSON and Monte Carlo statistics (one list, one order).
struct JointMetricField {
  const char* name;
  double JointMetrics::*value;
};
const std::vector<JointMetricField>& joint_metric_fields();

}  // namespace afsmc::sim
