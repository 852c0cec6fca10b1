#pragma once
// The closed loop of a configuration: a plant (its own variant and parameters), a controller
// configuration (with its own nominal model, control::nominal_model), and a scenario (desired
// trajectory, disturbance, initial state, duration).
#include <limits>

#include "control/controller_config.hpp"
#include "model/model.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/metrics.hpp"
#include "simulation/simulation_config.hpp"

namespace afsmc::sim {

// No actuator limit: every component +inf.
inline Vec3<double> no_torque_limit() { return Vec3<double>::Constant(std::numeric_limits<double>::infinity()); }

// Validates the configurations (InputError naming the field) and wires control::compute_control,
// control::Trajectory and control::Disturbance into a ClosedLoopSystem; the caller may still change the
// method (RK4) before simulating. `torque_limit`: the actuators saturate the controller's torque at
// ±torque_limit_i (the plant.torque_limit of a study; applied to whatever controller runs).
ClosedLoopSystem make_closed_loop(const model::Model<double>& plant, const control::ControllerConfig& controller,
                                  const Scenario& scenario, const IntegratorConfig& integrator,
                                  const Vec3<double>& torque_limit = no_torque_limit());

SimulationResult run_scenario(const model::Model<double>& plant, const control::ControllerConfig& controller,
                              const Scenario& scenario, const IntegratorConfig& integrator,
                              const Vec3<double>& torque_limit = no_torque_limit());

// The boundary layer the metrics use: the controller's φ, or 0 with sign switching (then only a sign
// change of s counts as reaching). CTC has no switching term; it is judged with the same φ.
Vec3<double> boundary_layer(const control::ControllerConfig& controller);

}  // namespace afsmc::sim
