#pragma once
// A small layer over Ipopt for the worst-case searches of the proof obligations: a smooth problem is n
// box-bounded variables, an objective and m constraints g_lo ≤ g(x) ≤ g_hi, written ONCE on AutoDiff, so
// values, gradients and the dense Jacobian come from the same code. The Hessian is left to Ipopt's
// limited-memory quasi-Newton approximation (exact Hessians by finite differences of the AutoDiff gradient
// were measured: 7x fewer evaluations on the smooth searches, but 16x the time and non-convergence on the
// switching ones; proofs/README.md). Maximisation is minimisation of −f.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "common/rng.hpp"
#include "common/scalar.hpp"

namespace afsmc::proofs {

// Ipopt's ApplicationReturnStatus, plus NotRun (no solve happened, e.g. the start could not be evaluated).
enum class SolveStatus {
  Succeeded,
  AcceptableLevel,
  Infeasible,
  SearchDirectionTooSmall,
  Diverging,
  UserStop,
  FeasiblePointFound,
  MaxIterations,
  RestorationFailed,
  ErrorInStepComputation,
  CpuTimeExceeded,
  NotEnoughDegreesOfFreedom,
  InvalidProblemDefinition,
  InvalidOption,
  InvalidNumber,
  UnrecoverableException,
  NonIpoptException,
  InsufficientMemory,
  InternalError,
  NotRun,
};
const char* to_string(SolveStatus s);
// Succeeded or solved to Ipopt's acceptable level: a local optimum to the requested tolerances. Everything
// else (infeasible, iteration limit, restoration failure, ...) is not a converged search.
bool converged(SolveStatus s);

enum class Sense { Minimize, Maximize };

// The one function of a problem: f(x) and g(x) on AutoDiff. `g` arrives sized m. Return false where the
// problem cannot be evaluated (Ipopt then shortens its step).
template <class AD>
using SmoothFunctionOn = std::function<bool(const std::vector<AD>& x, AD& f, std::vector<AD>& g)>;
using SmoothFunction = SmoothFunctionOn<AutoDiff>;

struct SmoothProblem {
  std::vector<double> x_lower, x_upper;  // n = size() ≤ kMaxDerivatives; equal bounds fix a variable
  std::vector<double> g_lower, g_upper;  // m = constraints(); equal bounds make an equality
  Sense sense = Sense::Minimize;
  SmoothFunction evaluate;
  // Optional: the same function on NarrowAutoDiff. Used where at most kNarrowDerivatives variables are free;
  // the fixed ones then enter as constants and their (unused) gradient entries are 0. Ipopt treats fixed
  // variables as parameters (its default fixed_variable_treatment), so its iterates do not change.
  SmoothFunctionOn<NarrowAutoDiff> evaluate_narrow;

  int size() const { return static_cast<int>(x_lower.size()); }
  int constraints() const { return static_cast<int>(g_lower.size()); }
};

// The value (no derivatives) of f and g at x, through the same AutoDiff function. NaN f if not evaluable.
double evaluate_value(const SmoothProblem& p, const std::vector<double>& x, std::vector<double>* g = nullptr);
// The largest violation of the bounds on g at x (0 when feasible; +inf when not evaluable).
double constraint_violation(const SmoothProblem& p, const std::vector<double>& x);

// The linear solver of Ipopt's KKT systems: the dense Bunch–Kaufman factorisation (proofs/dense_ldlt.hpp,
// through Ipopt's MA27 interface) or MUMPS (Ipopt's own, whose per-call set-up dominates on these sizes).
enum class LinearSolver { Dense, Mumps };

struct SolverOptions {
  LinearSolver linear_solver = LinearSolver::Dense;
  int max_iterations = 300;                 // Ipopt max_iter
  double tolerance = 1e-8;                  // Ipopt tol
  double constraint_tolerance = 1e-8;       // Ipopt constr_viol_tol; also the feasibility test of a result
  int print_level = 0;                      // Ipopt print_level (0: silent)
  bool derivative_test = false;             // Ipopt derivative_test = first-order at the starting point
  double derivative_test_tolerance = 1e-4;  // Ipopt derivative_test_tol
  double derivative_test_perturbation = 1e-8;
  // Scale f by 1/max(1, |f(x0)|, ‖∇f(x0)‖∞) so that `tolerance` acts relative to the objective's size
  // (Ipopt's tol is absolute on the scaled problem).
  bool normalise_objective = true;
  double acceptable_tolerance = 1e-6;  // Ipopt acceptable_tol: "solved to acceptable level" after
  int acceptable_iterations = 5;       // acceptable_iter consecutive iterations within it
  // Ipopt limited_memory_aug_solver: true "extended" (the quasi-Newton update as extra rows of the KKT
  // system: one factorisation and one solve per step), false "sherman-morrison" (Ipopt's default: a solve
  // per update vector, each paying MUMPS's fixed cost on these small systems).
  bool extended_quasi_newton_system = true;
  // Ipopt limited_memory_update_type: false BFGS (Ipopt's default), true SR1. BFGS skips every update where
  // the curvature sᵀy is not positive, so along a direction in which f is linear it keeps its initial
  // scaled identity and crawls by a constant step to max_iter (measured on the (10) gap search with K x 1.5:
  // 4 of 56 starts); SR1 takes those updates. Neither is better on every problem: the searches retry a
  // start that did not converge with the other (search.hpp).
  bool sr1_update = false;
  // Answer Ipopt's getrusage calls from the monotonic clock during the solve (proofs/ipopt_clock.hpp);
  // false: the real system call (the same iterates and results, only slower).
  bool substitute_clock = true;
};

struct SolveResult {
  SolveStatus status = SolveStatus::NotRun;
  std::vector<double> x;                                        // the final point (the start when not run)
  double objective = std::numeric_limits<double>::quiet_NaN();  // f(x) in the problem's own sense
  double violation = std::numeric_limits<double>::infinity();   // constraint_violation at x
  int iterations = 0;
  std::size_t evaluations = 0;    // distinct points at which f, g and derivatives were computed
  int derivative_errors = -1;     // errors the derivative checker reported (-1: not run)
  std::string derivative_report;  // the checker's output
  bool feasible(double tol) const { return violation <= tol; }
};

SolveResult solve(const SmoothProblem& p, const std::vector<double>& x0, const SolverOptions& options);

// A start for the multi-start design; drawn from `rng`, which is seeded per start.
using StartGenerator = std::function<std::vector<double>(Rng& rng)>;
// Uniform in the box of the problem.
std::vector<double> uniform_start(const SmoothProblem& p, Rng& rng);

struct MultiStartResult {
  std::vector<SolveResult> runs;  // one per start, in order
  int best = -1;                  // the run with the best objective among those ending feasible; -1: none
  std::size_t evaluations = 0;    // summed over runs
  bool all_converged() const;
  std::vector<std::string> statuses() const;
};

// `starts` solves; start k drawn from Rng(derive_seed(seed, k)) by `generator` (uniform_start if empty).
MultiStartResult multi_start(const SmoothProblem& p, int starts, std::uint64_t seed, const SolverOptions& options,
                             const StartGenerator& generator = {});

}  // namespace afsmc::proofs
