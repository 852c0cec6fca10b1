// Ipopt's derivative checker (derivative_test = first-order) on every objective of the proof searches:
// the AutoDiff gradients and Jacobians of the one templated model/controller code agree with finite
// differences. Run on a smooth configuration (Gaussian memberships, tanh switching) with disturbance and
// parameter deviations switched on, so that every variable enters.
#include <catch2/catch.hpp>

#include "proofs/objectives.hpp"
#include "test_proofs_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::proofs;

namespace {

ProofSystem smooth_system() {
  Region r;
  r.q_lo = {-1.0, 0.2, 0.5};
  r.q_hi = {1.0, 1.5, 2.0};
  r.fext_max = {2.0, 3.0, 2.0};
  r.parameter_deviation = 0.1;
  return test::gaussian_system(control::Switching::Tanh, r);
}

// The checker's verdict at `points` starts of the objective, in different cells.
void check_derivatives(const ProofSystem& sys, const Objective& o, int points = 3, double perturbation = 1e-6) {
  SolverOptions opt;
  opt.derivative_test = true;
  opt.max_iterations = 0;
  opt.derivative_test_tolerance = 1e-4;
  opt.derivative_test_perturbation = perturbation;  // 1e-6: objectives reach 1e4, a 1e-8 step drowns in rounding
  const std::vector<Cell> cells = o.per_cell ? search_cells(sys) : std::vector<Cell>{Cell{}};
  for (int k = 0; k < points; ++k) {
    const Cell& cell = cells[(static_cast<std::size_t>(k) * 13) % cells.size()];
    Rng rng(derive_seed(7, static_cast<std::uint64_t>(k)));
    const SmoothProblem p = make_problem(sys, o, cell);
    const SolveResult r = solve(p, draw_start(sys, o, cell, rng), opt);
    INFO(o.name << " in " << to_string(cell) << "\n" << r.derivative_report);
    CHECK(r.derivative_errors == 0);
    CHECK(r.derivative_report.find("No errors detected by derivative checker") != std::string::npos);
  }
}

}  // namespace

TEST_CASE("derivative checker: norm and eigenvalue objectives of O5 and O9") {
  const ProofSystem sys = smooth_system();
  check_derivatives(sys, spectral_norm_objective(sys, "sup ||M||", false, PlantMass{}));
  check_derivatives(sys, spectral_norm_objective(sys, "sup ||M - M^T||", false, PlantMassAsymmetry{}));
  check_derivatives(sys, mass_min_eigenvalue_objective(sys));
  check_derivatives(sys, spectral_norm_objective(sys, "sup ||Mdot||", false, PlantMassRate{}));
  check_derivatives(sys, spectral_norm_objective(sys, "sup ||lambdadot||", true, LambdaRate{}));
  ProofSystem zero = sys;
  zero.controller.switching.K.setZero();
  check_derivatives(sys, spectral_norm_objective(sys, "b", true, LambdaRateFromGain{&zero}));
}

TEST_CASE("derivative checker: closed-loop objectives of O9 and O10", "[ipopt]") {
  const ProofSystem sys = smooth_system();
  const Constants k{300.0, 50.0, 120.0};
  check_derivatives(sys, vdot_objective(sys));
  // The O9 objective divides by ||s||^2 + ||s|| ||e||_eps with eps = 1e-2 e_max = 5e-3: its curvature in e
  // is ~1/eps, so the checker's forward difference errs by ~h/eps relative. Measured: 1.33e-4 at h = 1e-6
  // in grad_f[7], against the tolerance 1e-4; at h = 1e-7 no entry exceeds it (a gradient error would not
  // shrink with h).
  check_derivatives(sys, vdot_minus_rhs9_objective(sys, k), 3, 1e-7);
  check_derivatives(sys, eq10_gap_objective(sys, k));
  check_derivatives(sys, soundness_objective(sys, k));
  check_derivatives(sys, growth_objective(sys, k, 2.0));
  check_derivatives(sys, sufficient_scale_objective(sys, k, 0.01, 5.0));
  check_derivatives(sys, coverage_objective(sys, k));
}

TEST_CASE("derivative checker on the printed model and law (the variants under suspicion)") {
  ProofSystem sys = smooth_system();
  sys.plant = model::Model<double>(model::Variant::Printed, model::Parameters<double>{});
  sys.controller.nominal_variant = model::Variant::Printed;
  sys.controller.law = control::Law::Printed;
  // Where the printed M is positive definite the closed loop is defined: q1 near π/2 makes A11, A33 > 0.
  sys.region.q_lo = {1.2, 0.2, 0.5};
  sys.region.q_hi = {1.6, 1.5, 2.0};
  check_derivatives(sys, spectral_norm_objective(sys, "sup ||M - M^T||", false, PlantMassAsymmetry{}));
  check_derivatives(sys, vdot_objective(sys));
}
