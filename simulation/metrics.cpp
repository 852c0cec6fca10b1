#include "simulation/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/special_values.hpp"

namespace afsmc::sim {

namespace {

constexpr double kSettlingBand = 0.02;   // 2 % settling
constexpr double kSteadyFraction = 0.1;  // steady state: the last 10 % of the run
// V counts as increased when it grows by more than rounding: relative 1e-12 of its size.
constexpr double kLyapunovRelTol = 1e-12;

JointMetrics joint_metrics(const std::vector<Sample>& x, int i, double phi, bool torque_held) {
  JointMetrics m;
  const std::size_t n = x.size();
  const double t_end = x.back().t;
  const double target = x.back().q_des[i];
  m.step_size = std::abs(target - x.front().q[i]);
  const double direction = target >= x.front().q[i] ? 1.0 : -1.0;

  double tau_sq = 0.0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double dt = x[k + 1].t - x[k].t;
    const double a0 = std::abs(x[k].e[i]), a1 = std::abs(x[k + 1].e[i]);
    m.iae += 0.5 * dt * (a0 + a1);
    m.ise += 0.5 * dt * (a0 * a0 + a1 * a1);
    m.itae += 0.5 * dt * (x[k].t * a0 + x[k + 1].t * a1);
    const double u0 = x[k].tau[i], u1 = x[k + 1].tau[i];
    tau_sq += dt * (torque_held ? u0 * u0 : 0.5 * (u0 * u0 + u1 * u1));
    m.chattering += std::abs(u1 - u0);
  }
  m.control_energy = tau_sq;
  m.rms_torque = t_end > x.front().t ? std::sqrt(tau_sq / (t_end - x.front().t)) : std::abs(x.front().tau[i]);

  double overshoot = 0.0;
  for (const Sample& s : x) {
    m.peak_torque = std::max(m.peak_torque, std::abs(s.tau[i]));
    overshoot = std::max(overshoot, -direction * s.e[i]);  // e = q_d − q: past the target is −direction·e > 0
  }
  m.overshoot_pct = m.step_size > 0.0 ? 100.0 * overshoot / m.step_size : kNaN;

  // Settling: the last sample outside the band; settled from the next one on (needs the run's end inside).
  const double band = kSettlingBand * m.step_size;
  std::size_t last_out = n;  // n = none outside
  for (std::size_t k = n; k-- > 0;) {
    if (!(std::abs(x[k].e[i]) <= band)) {
      last_out = k;
      break;
    }
  }
  m.settled = m.step_size > 0.0 && last_out != n - 1;
  if (m.settled) {
    const std::size_t first_in = last_out == n ? 0 : last_out + 1;
    m.settling_time = x[first_in].t;
    m.max_error_after_settling = 0.0;
    for (std::size_t k = first_in; k < n; ++k)
      m.max_error_after_settling = std::max(m.max_error_after_settling, std::abs(x[k].e[i]));
  } else {
    m.settling_time = kNaN;
    m.max_error_after_settling = kNaN;
  }

  const double t_steady = t_end - kSteadyFraction * (t_end - x.front().t);
  double sum = 0.0;
  int count = 0;
  for (const Sample& s : x) {
    if (s.t >= t_steady) {
      sum += std::abs(s.e[i]);
      ++count;
    }
  }
  m.steady_state_error = count > 0 ? sum / count : kNaN;

  m.reaching_time = kNaN;
  for (std::size_t k = 0; k < n; ++k) {
    const bool inside = std::abs(x[k].s[i]) <= phi;
    const bool sign_change = k > 0 && x[k].s[i] * x[k - 1].s[i] < 0.0;
    if (inside || sign_change) {
      m.reached = true;
      m.reaching_time = x[k].t;
      break;
    }
  }
  return m;
}

// NaN is a metric's "does not exist" only where its flag says so; inf never is.
bool may_be_undefined(const JointMetrics& m, double JointMetrics::*field) {
  if (field == &JointMetrics::settling_time || field == &JointMetrics::max_error_after_settling) return !m.settled;
  if (field == &JointMetrics::reaching_time) return !m.reached;
  if (field == &JointMetrics::overshoot_pct) return !(m.step_size > 0.0);
  return field == &JointMetrics::steady_state_error;
}

std::string first_nonfinite(const std::array<JointMetrics, 3>& joints) {
  for (std::size_t j = 0; j < joints.size(); ++j) {
    for (const JointMetricField& f : joint_metric_fields()) {
      const double v = joints[j].*f.value;
      if (std::isinf(v) || (std::isnan(v) && !may_be_undefined(joints[j], f.value)))
        return std::string(f.name) + "[" + std::to_string(j) + "] = " +
               (std::isnan(v) ? "nan"
                : v > 0       ? "inf"
                              : "-inf");
    }
  }
  return {};
}

}  // namespace

Metrics compute_metrics_or_fail(SimulationResult& run, const Vec3<double>& phi) {
  Metrics m = compute_metrics(run, phi);
  if (run.ok() && !m.nonfinite.empty()) {
    run.status = RunStatus::NonFinite;
    run.message =
        std::string(to_string(run.status)) + ": the run ended, but its metrics are not finite (" + m.nonfinite + ")";
    m.status = to_string(run.status);
  }
  return m;
}

Metrics compute_metrics(const SimulationResult& run, const Vec3<double>& phi) {
  Metrics out;
  out.complete = run.ok();
  out.status = to_string(run.status);
  const std::vector<Sample>& x = run.series;
  if (x.empty()) {
    for (JointMetrics& j : out.joint) {
      for (const JointMetricField& f : joint_metric_fields()) j.*f.value = kNaN;
    }
    out.complete = false;
    return out;
  }
  out.duration = x.back().t - x.front().t;
  for (int i = 0; i < 3; ++i) out.joint[static_cast<std::size_t>(i)] = joint_metrics(x, i, phi[i], run.torque_held);
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    bool outside = false;
    for (int i = 0; i < 3; ++i) outside = outside || std::abs(x[k].s[i]) > phi[i];
    if (!outside) continue;
    ++out.lyapunov_intervals_outside;
    if (x[k + 1].V > x[k].V + kLyapunovRelTol * std::abs(x[k].V)) ++out.lyapunov_increases;
  }
  out.nonfinite = first_nonfinite(out.joint);
  if (!out.nonfinite.empty()) out.complete = false;
  return out;
}

const std::vector<JointMetricField>& joint_metric_fields() {
  static const std::vector<JointMetricField> fields{
      {"iae", &JointMetrics::iae},
      {"ise", &JointMetrics::ise},
      {"itae", &JointMetrics::itae},
      {"step_size", &JointMetrics::step_size},
      {"settling_time", &JointMetrics::settling_time},
      {"overshoot_pct", &JointMetrics::overshoot_pct},
      {"steady_state_error", &JointMetrics::steady_state_error},
      {"max_error_after_settling", &JointMetrics::max_error_after_settling},
      {"reaching_time", &JointMetrics::reaching_time},
      {"peak_torque", &JointMetrics::peak_torque},
      {"rms_torque", &JointMetrics::rms_torque},
      {"control_energy", &JointMetrics::control_energy},
      {"chattering", &JointMetrics::chattering},
  };
  return fields;
}

}  // namespace afsmc::sim
