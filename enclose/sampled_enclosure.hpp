#pragma once
// A validated enclosure of the sampled-data closed loop from t = 0 to the end of a run: at every sample
// t_k = k·Ts (the simulator's grid, simulation/closed_loop.hpp) a box that holds the true state x = [q, q̇]
// of every run the inputs allow, and the controller's e, s, λ and τ over it.
//
// One sample is the map x_k → x_{k+1} = Φ(x_k, u(x_k)) + δ_k: Φ the plant's flow over the sample with the
// torque held (enclose/plant_flow.hpp), u the controller (control::compute_control, evaluated on sets), δ_k
// the deviation an unknown disturbance |f_ext,i| ≤ W_i can cause within the sample. Wrapping is held off
// by Lohner's method: the set is x̂_k + A_k r_k (A_k orthogonal, r_k an interval vector; under a bounded
// disturbance + G_k g, a zonotope part that takes δ_k without wrapping it into r_k: lohner.hpp), mapped in
// mean-value form x̂ + J (x − x̂), J the interval Jacobian of the whole sample map over the set (the flow's
// variational equation and the controller's derivative, both from Dual<Interval>: no derivative typed),
// and A_{k+1} from a QR factorisation of mid(J A_k), so that the loop's own contraction keeps the widths. On
// sets wider than a point run's, J = J_x + J_τ ∂τ/∂x is taken factored: the controller's spread over the set
// enters the zonotope part along the torque's columns J_τ instead of being wrapped into r.
//
// What the enclosure covers (its scope): the plant model of the study with m1, m2, m3, Iz constant anywhere in
// ×(1 ± parameter_deviation) — coordinates of the set, carried from sample to sample, so parameters that vary
// between samples are not covered; the initial state anywhere in q0 ± x0_radius, q̇0 ± x0_radius; f_ext zero, the
// scenario's own signal, or any measurable signal with |f_ext,i| ≤ W_i (a differential inclusion, which
// contains the scenario's own); the controller, the reference and the signal evaluated exactly (real
// arithmetic, exact sin/exp), not the floating-point simulation.
#include <functional>
#include <string>
#include <vector>

#include "control/controller_config.hpp"
#include "enclose/plant_flow.hpp"
#include "simulation/simulation_config.hpp"

namespace afsmc::enclose {

// The closed loop to enclose (the study's plant, controller, scenario and sample time).
struct LoopSpec {
  model::Model<double> plant{model::Variant::Lagrangian, model::Parameters<double>{}};
  control::ControllerConfig controller;
  sim::Scenario scenario;
  double sample_time = 1e-3;
  Vec3<double> torque_limit = Vec3<double>::Constant(std::numeric_limits<double>::infinity());
};

struct EnclosureOptions {
  double x0_radius = 0.0;            // q0 ± this, q̇0 ± this [rad, m, rad/s, m/s] (≥ 0)
  double parameter_deviation = 0.0;  // plant m1, m2, m3, Iz within ×(1 ± this), in [0, 1)
  // f_ext: none; the scenario's own signal (its known function of time, in exact arithmetic); or any signal
  // with |f_ext,i| ≤ disturbance_bound_i (a differential inclusion: unknown, only bounded).
  enum class Force { None, Signal, Bound };
  Force force = Force::None;
  Vec3<double> disturbance_bound = Vec3<double>::Zero();  // W, for Force::Bound
  double blowup_width = 100.0;                            // a state component wider than this ends the enclosure (> 0)
  // Negative control for the soundness tests only: > 0 drops the Taylor remainder and keeps the series
  // through h^cut_order (explicit Taylor of that order taken as exact): the enclosure is then unsound.
  int cut_order = 0;
};

// One sample: the enclosure of the state at t and of the controller's output over it.
struct SampleEnclosure {
  double t = 0.0;
  IVec6 x;  // [q, q̇]
  Vec3<Interval> e, ed, s, lambda, tau;
};

struct EnclosureResult {
  bool complete = false;                 // reached the end of the run
  long failed_sample = -1;               // the sample at which it stopped (−1: none)
  std::string failure;                   // why it stopped
  std::vector<SampleEnclosure> samples;  // 0 .. the last enclosed sample
  long qr_fallbacks = 0;                 // samples whose QR coordinate change failed its inverse check (boxes used)
};

// Throws InputError naming the field for a bad option (negative radius, deviation outside [0, 1), a
// non-positive blow-up width, a negative disturbance bound). `progress(k, n)` after each sample (may be empty).
EnclosureResult enclose_run(const LoopSpec& loop, const EnclosureOptions& options,
                            const std::function<void(long, long)>& progress = {});

// The number of sample intervals of the run (the simulator's count).
long sample_count(double duration, double sample_time);

}  // namespace afsmc::enclose
