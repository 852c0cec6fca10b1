#pragma once
// The plant's equations of motion as the integrator sees them: y' = [q̇, M⁻¹(τ − f_ext − h − F − G)]
// (eq. 1, model::Model::acceleration), with either the held torque or the controller in the loop, plus a
// root that stops the run where (M + Mᵀ)/2 stops being positive definite (the plant's kinetic energy stops
// being positive). The right-hand side is evaluated wherever M is invertible, even past that boundary, so
// CVODE can step across it and locate the crossing; the run ends at the located root, so no state past it
// reaches the output. Its own file so that tests can compare it with model::Model::forward_dynamics.
#include <limits>
#include <string>

#include "simulation/closed_loop.hpp"
#include "simulation/ode.hpp"
#include "simulation/time_disturbance.hpp"

namespace afsmc::sim {

inline constexpr int kStateSize = 6;  // y = [q, q̇]

class PlantOde {
 public:
  explicit PlantOde(const ClosedLoopSystem& loop);

  Vec3<double> held_tau = Vec3<double>::Zero();

  struct Refusal {
    RunStatus status = RunStatus::Ok;
    double t = 0.0;
    std::string what;
  };
  const Refusal& last_refusal() const { return refusal_; }
  void clear_refusal() { refusal_ = Refusal{}; }

  // 0, or > 0 (recoverable: the integrator may be probing a trial state) with the reason in last_refusal().
  int rhs(double t, const double* y, double* ydot);
  // ∂f/∂y for the held torque, by forward-mode AutoDiff through the plant model. The disturbance is
  // treated as independent of the state here (an approximate Jacobian only slows Newton, never the
  // accuracy, which CVODE's error test controls).
  int jacobian(double t, const double* y, double* jac) const;
  // f_ext(t, q, q̇) of the loop (zero without one). A TimeOnlyDisturbance is evaluated once per distinct
  // t (exactly equal doubles; the last two kept): the same values, fewer sines.
  Vec3<double> disturbance(double t, const Vec3<double>& q, const Vec3<double>& qd) const;
  // g = definiteness_margin(M): crosses 0 where λ_min((M + Mᵀ)/2) does, at a fraction of an
  // eigen-solve's cost. The status at the root is then judged by model::check_mass_matrix.
  int roots(double t, const double* y, double* g) const;

 private:
  int refuse(RunStatus s, double t, const char* what);

  const ClosedLoopSystem& loop_;
  model::Model<AutoDiffN<kStateSize>> plant_ad_;
  Refusal refusal_;
  const TimeOnlyDisturbance* time_only_;  // loop_.disturbance when it is one, else null
  mutable double cached_t_[2] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  mutable Vec3<double> cached_f_[2];
  mutable int next_slot_ = 0;
};

// The integrator's view of `ode`; the analytic Jacobian only when the torque is held (sampled-data).
OdeSystem make_system(PlantOde& ode, bool sampled);

// The same for BasicRk4Integrator (rk4.hpp), which needs no Jacobian: `ode` called directly, not through
// OdeSystem's std::function (four right-hand sides and two roots per step).
struct PlantSystem {
  static constexpr int size = kStateSize;
  static constexpr int num_roots = 1;
  PlantOde* ode;
  int rhs(double t, const double* y, double* ydot) const { return ode->rhs(t, y, ydot); }
  int roots(double t, const double* y, double* g) const { return ode->roots(t, y, g); }
};

}  // namespace afsmc::sim
