#pragma once
// An explicit ODE y' = f(t, y) on raw arrays, the form both integrators (CVODE and RK4) consume.
// Return values follow CVODE's convention so a refusal travels through the C library intact:
// 0 = success, > 0 = recoverable (the integrator may retry with a smaller step), < 0 = unrecoverable.
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace afsmc::sim {

using RhsFunction = std::function<int(double t, const double* y, double* ydot)>;
// g_j(t, y), j < num_roots; the integrator stops where one of them changes sign.
using RootFunction = std::function<int(double t, const double* y, double* g)>;

// J = ∂f/∂y, dense column-major: jac[i + j·size] = ∂f_i/∂y_j. Optional; CVODE falls back to difference
// quotients. An approximate J only slows Newton's convergence; the error test still controls accuracy.
using JacobianFunction = std::function<int(double t, const double* y, double* jac)>;

struct OdeSystem {
  int size = 0;
  RhsFunction rhs;
  int num_roots = 0;
  RootFunction roots;         // required when num_roots > 0
  JacobianFunction jacobian;  // optional (CVODE only)
};

// Eigen views of the raw arrays, for right-hand sides written with vectors.
using ConstStateMap = Eigen::Map<const Eigen::VectorXd>;
using StateMap = Eigen::Map<Eigen::VectorXd>;

// Adapts f(t, Map<const VectorXd> y, Map<VectorXd> ydot) -> int to the raw-array form.
template <class F>
RhsFunction eigen_rhs(int size, F f) {
  return [size, f = std::move(f)](double t, const double* y, double* ydot) {
    return f(t, ConstStateMap(y, size), StateMap(ydot, size));
  };
}

// The outcome of integrating to an output time.
enum class AdvanceStatus { Reached, Root, Failed };

struct AdvanceResult {
  AdvanceStatus status = AdvanceStatus::Reached;
  double t = 0.0;                // t_out, the root, or the last time the integrator reached
  int flag = 0;                  // the integrator's return flag (CVODE's, or the RHS value for RK4)
  std::string flag_name;         // its name
  std::string message;           // CVODE's own error text when it failed
  bool rhs_failed = false;       // the failure is the right-hand side's refusal (CV_*RHSFUNC*)
  std::vector<int> roots_found;  // CVodeGetRootInfo() when status == Root (±1: direction of crossing)
};

// Work counters, summed over every reset() (CVODE's own counters restart at each CVodeReInit).
struct IntegratorStats {
  long steps = 0;
  long rhs_evals = 0;  // including the difference-quotient Jacobians
  long root_evals = 0;
  long resets = 0;
};

}  // namespace afsmc::sim
