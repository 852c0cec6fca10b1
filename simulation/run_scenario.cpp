#include "simulation/run_scenario.hpp"

#include <cmath>
#include <memory>
#include <string>

#include "common/errors.hpp"

#include "control/compute_control.hpp"
#include "control/disturbance.hpp"
#include "control/trajectory.hpp"
#include "control/validate.hpp"
#include "model/parameters.hpp"
#include "simulation/time_disturbance.hpp"

namespace afsmc::sim {

ClosedLoopSystem make_closed_loop(const model::Model<double>& plant, const control::ControllerConfig& controller,
                                  const Scenario& scenario, const IntegratorConfig& integrator,
                                  const Vec3<double>& torque_limit) {
  for (int i = 0; i < 3; ++i)
    if (!(torque_limit[i] > 0))  // NaN too
      throw InputError("plant.torque_limit[" + std::to_string(i) + "]", "must be > 0 (inf: no limit)");
  model::validate(plant.parameters(), "plant");
  control::validate(controller, "controller");
  control::validate(scenario.trajectory, "scenario.trajectory");
  control::validate(scenario.disturbance, "scenario.disturbance");

  // Random components are drawn once, here, and shared by the callbacks (read-only).
  auto trajectory = std::make_shared<const control::Trajectory>(scenario.trajectory);
  auto nominal = std::make_shared<const model::Model<double>>(control::nominal_model(controller));
  ClosedLoopSystem loop(plant);
  const bool limited = std::isfinite(torque_limit.maxCoeff()) || std::isfinite(torque_limit.minCoeff());
  loop.controller = [cfg = controller, nominal, limited, torque_limit](
                        double, const Vec3<double>& q, const Vec3<double>& qd, const control::Reference<double>& ref) {
    control::ControlOutput<double> out = control::compute_control(cfg, *nominal, q, qd, ref);
    if (limited) out.tau = out.tau.cwiseMax(-torque_limit).cwiseMin(torque_limit);  // actuator saturation
    return out;
  };
  loop.reference = [trajectory](double t) { return trajectory->at(t); };
  if (scenario.disturbance.kind != control::DisturbanceKind::None) {
    auto dist = std::make_shared<const control::Disturbance>(scenario.disturbance);
    loop.disturbance = TimeOnlyDisturbance{dist};  // PlantOde evaluates it once per distinct time
  }
  loop.q0 = scenario.q0;
  loop.qd0 = scenario.qd0;
  loop.duration = scenario.duration;
  loop.integrator = integrator;
  loop.controller_discontinuous =
      controller.kind != control::ControllerKind::Ctc && controller.switching.kind == control::Switching::Sign;
  return loop;
}

SimulationResult run_scenario(const model::Model<double>& plant, const control::ControllerConfig& controller,
                              const Scenario& scenario, const IntegratorConfig& integrator,
                              const Vec3<double>& torque_limit) {
  return simulate_closed_loop(make_closed_loop(plant, controller, scenario, integrator, torque_limit));
}

Vec3<double> boundary_layer(const control::ControllerConfig& controller) {
  if (controller.kind != control::ControllerKind::Ctc && controller.switching.kind == control::Switching::Sign) {
    return Vec3<double>::Zero();
  }
  return controller.switching.phi;
}

}  // namespace afsmc::sim
