#include "tuning/evaluate.hpp"

#include <algorithm>
#include <cmath>

#include "common/special_values.hpp"
#include "simulation/run_scenario.hpp"

namespace afsmc::tuning {
namespace {

// A run that tells nothing about the loop: the integrator gave up, a NaN, an exception.
bool unknown_status(sim::RunStatus s) {
  return s == sim::RunStatus::IntegratorError || s == sim::RunStatus::NonFinite ||
         s == sim::RunStatus::MassMatrixNonFinite || s == sim::RunStatus::Exception;
}

std::string joint_text(int i) { return "joint " + std::to_string(i + 1); }

}  // namespace

Evaluation evaluate(const study::Study& tuned, const Requirements& req, bool screen_rk4) {
  Evaluation ev;
  const model::Model<double> plant(tuned.plant.variant, tuned.plant.params);
  sim::IntegratorConfig integrator = tuned.integrator;
  if (screen_rk4) integrator.method = sim::Method::Rk4;
  const Vec3<double> limit = tuned.plant.torque_limit;
  const Vec3<double> phi = sim::boundary_layer(tuned.controller);

  bool all_ok = true, any_unknown = false;
  std::string first_failure;
  double violation = 0.0;
  ev.settling.setZero();
  ev.peak_torque.setZero();
  ev.overshoot_pct = 0.0;
  bool iae_set = false, iae_from_constant = false;
  for (const sim::Scenario& sc : tuned.scenarios) {
    sim::SimulationResult run = sim::run_scenario(plant, tuned.controller, sc, integrator, limit);
    ScenarioOutcome out;
    out.scenario = sc.name;
    out.constant_target = sc.trajectory.kind == control::TrajectoryKind::Constant;
    out.metrics = sim::compute_metrics_or_fail(run, phi);
    out.status = sim::to_string(run.status);
    const bool ok = run.ok() && out.metrics.complete;
    if (!ok) {
      all_ok = false;
      any_unknown = any_unknown || unknown_status(run.status);
      if (first_failure.empty()) first_failure = "scenario " + sc.name + ": " + run.message;
    } else {
      for (int i = 0; i < 3; ++i) {
        const sim::JointMetrics& j = out.metrics.joint[static_cast<std::size_t>(i)];
        const double ts = j.settled ? j.settling_time : kInf;
        ev.settling[i] = std::max(ev.settling[i], ts);
        ev.peak_torque[i] = std::max(ev.peak_torque[i], j.peak_torque);
        // How far from the limit, in units of the limit; a joint that never settled counts the whole run.
        violation += std::max(0.0, (j.settled ? ts : sc.duration + req.settling_limit) - req.settling_limit) /
                     req.settling_limit;
        if (out.constant_target) {
          ev.overshoot_pct = std::max(ev.overshoot_pct, j.overshoot_pct);
          violation += std::max(0.0, j.overshoot_pct - req.overshoot_limit_pct) / 10.0;  // 10 % of the step ~ 1
        }
        if (first_failure.empty()) {
          if (!j.settled) first_failure = "scenario " + sc.name + ": " + joint_text(i) + " never settled";
          else if (ts > req.settling_limit)
            first_failure = "scenario " + sc.name + ": " + joint_text(i) + " settles at " + std::to_string(ts) + " s";
          else if (out.constant_target && j.overshoot_pct > req.overshoot_limit_pct)
            first_failure =
                "scenario " + sc.name + ": " + joint_text(i) + " overshoots " + std::to_string(j.overshoot_pct) + " %";
          else if (!(j.peak_torque <= limit[i]))
            first_failure = "scenario " + sc.name + ": " + joint_text(i) + " torque beyond the actuator limit";
        }
      }
      if (!iae_set || (out.constant_target && !iae_from_constant)) {
        for (int i = 0; i < 3; ++i) ev.iae[i] = out.metrics.joint[static_cast<std::size_t>(i)].iae;
        iae_set = true;
        iae_from_constant = out.constant_target;
      }
    }
    ev.runs.push_back(std::move(out));
  }
  if (!all_ok) {
    ev.outcome = any_unknown ? Outcome::Unknown : Outcome::Infeasible;
    ev.reason = first_failure;
    ev.settling.setConstant(std::numeric_limits<double>::quiet_NaN());
    ev.peak_torque.setConstant(std::numeric_limits<double>::quiet_NaN());
    ev.iae.setConstant(std::numeric_limits<double>::quiet_NaN());
    ev.overshoot_pct = std::numeric_limits<double>::quiet_NaN();
    ev.cost = kInf;
    return ev;
  }
  ev.peak_ratio = ev.peak_torque.cwiseQuotient(limit).maxCoeff();
  ev.outcome = first_failure.empty() ? Outcome::Feasible : Outcome::Infeasible;
  ev.reason = first_failure;
  ev.cost = ev.outcome == Outcome::Feasible ? ev.peak_ratio : 2.0 + violation;
  return ev;
}

}  // namespace afsmc::tuning
