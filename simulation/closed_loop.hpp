#pragma once
// Closed-loop simulation of a plant model::Model<double> (its own variant and parameters) with any
// controller given as a callback. Two modes (IntegratorConfig::mode):
//   sampled-data (default): the controller runs at t_k = k·Ts on the measured state, its torque is held
//     (zero-order hold) and the integrator restarts at every sample because τ jumps there;
//   continuous: the controller is evaluated inside the right-hand side (smooth controllers only).
// A run ends with a status. It stops at the first failure and keeps the samples taken before it; a
// failure is never a trajectory of garbage numbers.
#include <functional>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "model/model.hpp"
#include "simulation/ode.hpp"
#include "simulation/simulation_config.hpp"

namespace afsmc::sim {

enum class RunStatus {
  Ok,
  MassMatrixSingular,    // plant M(q) singular: q̈ undefined
  MassMatrixIndefinite,  // plant M(q) + Mᵀ has an eigenvalue ≤ 0: kinetic energy not positive
  MassMatrixNonFinite,
  Diverged,         // |q_i| or |q̇_i| beyond IntegratorConfig::divergence_bound at a sample
  IntegratorError,  // the integrator gave up (flag name in the message)
  NonFinite,        // the controller or the disturbance produced NaN/inf, or the metrics overflowed
  Exception,        // the run threw (a bug or resource exhaustion): nothing is known about the loop
};
const char* to_string(RunStatus s);

using ControllerFn = std::function<control::ControlOutput<double>(
    double t, const Vec3<double>& q, const Vec3<double>& qd, const control::Reference<double>& ref)>;
using ReferenceFn = std::function<control::Reference<double>(double t)>;
using DisturbanceFn = std::function<Vec3<double>(double t, const Vec3<double>& q, const Vec3<double>& qd)>;

struct ClosedLoopSystem {
  explicit ClosedLoopSystem(model::Model<double> plant_model) : plant(std::move(plant_model)) {}

  model::Model<double> plant;
  ControllerFn controller;
  ReferenceFn reference;
  DisturbanceFn disturbance;  // f_ext(t, q, q̇) acting on the plant (eq. 1); empty = none
  Vec3<double> q0 = Vec3<double>::Zero();
  Vec3<double> qd0 = Vec3<double>::Zero();
  double duration = 5.0;
  IntegratorConfig integrator;
  // Continuous mode refuses a discontinuous controller (sign switching): CVODE's error control
  // assumes a smooth right-hand side. Set by run_scenario() from the controller configuration.
  bool controller_discontinuous = false;
};

// One row of the output, at each sample t_k (sampled-data) or output time (continuous).
struct Sample {
  using V3 = Vec3<double>;
  double t = 0.0;
  V3 q = V3::Zero(), qd = V3::Zero();                      // plant state
  V3 q_des = V3::Zero(), qd_des = V3::Zero();              // reference
  V3 e = V3::Zero(), s = V3::Zero(), lambda = V3::Zero();  // controller output at the sample
  V3 tau = V3::Zero();    // torque applied from t on (held until the next sample in sampled-data mode)
  V3 f_ext = V3::Zero();  // disturbance at (t, q, q̇)
  double V = 0.0;         // ½ sᵀ M_plant(q) s (eq. 5, with the plant's M)
};

struct SimulationResult {
  RunStatus status = RunStatus::Ok;
  std::string message;    // "ok", or what went wrong, at which time, with the integrator flag name
  double end_time = 0.0;  // the last sample's time, or the time of the failure
  Vec3<double> end_q = Vec3<double>::Zero(), end_qd = Vec3<double>::Zero();  // the plant state at end_time
  std::string flag_name;    // the integrator flag behind an IntegratorError or a refused right-hand side
  bool torque_held = true;  // sampled-data: τ is constant over each interval [t_k, t_k+1)
  std::vector<Sample> series;
  IntegratorStats stats;
  bool ok() const { return status == RunStatus::Ok; }
};

// Throws InputError naming the field for a bad configuration (non-positive sample time, duration,
// tolerances, divergence bound; continuous mode with a discontinuous controller). Everything that
// happens while running is reported in the result, not thrown.
SimulationResult simulate_closed_loop(const ClosedLoopSystem& loop);

// The least pivot of the LDLᵀ factorisation of (M + Mᵀ)/2 (−1 for a non-finite M): positive exactly
// when that matrix is positive definite (Sylvester's criterion). The root the simulator watches.
double definiteness_margin(const Mat3<double>& M);

}  // namespace afsmc::sim
