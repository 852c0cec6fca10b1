// O9: the constants of eq. (9) over the region and whether V̇ ≤ RHS(9) holds:
//   V̇ ≤ −Σ K_i s_i sw(s_i) + β2 μ ‖s‖‖e‖ + ½ β1 ‖s‖²,  β1 = sup‖Ṁ‖, β2 = sup‖λ̇‖, μ = sup‖M‖.
#include <cmath>
#include <sstream>

#include "proofs/objectives.hpp"
#include "proofs/obligations.hpp"

namespace afsmc::proofs {

namespace {

// The searches of β1 and β2 and the constants (with O5's μ) they give.
struct ConstantSearches {
  SearchOutcome b1, b2;
  Constants constants;
  bool reliable = false;
};

ConstantSearches search_constants(const ProofSystem& sys, const SearchSettings& search, double mu, bool mu_reliable) {
  ConstantSearches c;
  c.b1 = worst_case_search(sys, spectral_norm_objective(sys, "beta1 = sup ||Mdot||", false, PlantMassRate{}), search);
  c.b2 = diagonal_norm_search(sys, "beta2 = sup ||lambdadot||", LambdaRate{}, search);
  c.constants = Constants{c.b1.best(), c.b2.best(), mu, 1e-2 * std::max(1e-9, sys.region.e_max.maxCoeff())};
  c.reliable = search_reliable(c.b1) && search_reliable(c.b2) && mu_reliable && std::isfinite(c.constants.beta1) &&
               std::isfinite(c.constants.beta2) && std::isfinite(mu);
  return c;
}

}  // namespace

O9Result prove_o9_constants(const ProofSystem& sys, const SearchSettings& search, double mu, bool mu_reliable) {
  const ConstantSearches c = search_constants(sys, search, mu, mu_reliable);
  O9Result r;
  r.constants = c.constants;
  r.reliable = c.reliable;
  return r;
}

O9Result prove_o9(const ProofSystem& sys, const SearchSettings& search, double mu, bool mu_reliable) {
  O9Result r;
  const ConstantSearches c = search_constants(sys, search, mu, mu_reliable);
  const SearchOutcome& b1 = c.b1;
  const SearchOutcome& b2 = c.b2;
  r.constants = c.constants;
  r.reliable = c.reliable;

  Evidence e;
  e.id = "O9.bound";
  e.equation = "eq. (9)";
  e.paper_items = {PaperItem::Eq9};
  e.claim =
      "dV/dt <= -sum K_i s_i sw(s_i) + beta2 mu ||s|| ||e|| + 1/2 beta1 ||s||^2 over the region, with "
      "beta1 = sup||Mdot||, beta2 = sup||lambdadot||, mu = sup||M|| finite";
  e.region = describe_region(sys.region) + "; " + describe_domain(sys);
  e.seed = search.seed;
  e.figures["beta1"] = r.constants.beta1;
  e.figures["beta2"] = r.constants.beta2;
  e.figures["mu"] = mu;
  record_search(e, b1, "beta1 = sup ||Mdot||_2 (max u^T Mdot v over unit u, v; re-evaluated by SVD)", "beta1.");
  record_search(e, b2, "beta2 = sup ||lambdadot||_2 = max_i |lambdadot_i| (max of +-lambdadot_i, six smooth searches)",
                "beta2.");
  if (sys.controller.kind == control::ControllerKind::Afsmc) {
    for (int i = 0; i < 3; ++i) {
      e.figures["fuzzy_slope_bound_e_" + std::to_string(i + 1)] = control::fuzzy_slope_bound_e(sys.controller.fuzzy, i);
      e.figures["fuzzy_slope_bound_ed_" + std::to_string(i + 1)] =
          control::fuzzy_slope_bound_ed(sys.controller.fuzzy, i);
    }
  }
  e.notes.push_back(
      "beta1 depends on the velocity bound qd_max and the joint strokes (lagrangian: 2 m3 |q3 + c3| |q3dot|), "
      "not on K or phi");
  e.notes.push_back(
      "beta2 depends on the fuzzy slopes (|lambdadot_i| <= slope_e |ed_i| + slope_ed |edd_i|), on ed_max and "
      "on edd, hence on K (through M^-1 K sw(s)), phi, qdd_des, f_ext and the model: it grows with K");
  e.notes.push_back("mu = sup||M|| from O5 (depends on the q3 stroke and the masses)");

  Constants k = r.constants;
  const Objective bound = vdot_minus_rhs9_objective(sys, k);
  const SearchOutcome o = worst_case_search(sys, bound, search);
  // Judged with a rounding allowance relative to the size of the terms at the worst point.
  double tol = 0.0;
  if (o.found()) {
    const ClosedLoopPoint<double> c = closed_loop(sys, unpack_point(o.best_point()));
    const double ns = c.u.s.norm(), den = ns * ns + ns * c.u.e.norm();
    tol = sys.config.identity_tolerance * (std::abs(c.Vdot) + switching_power(sys, c) + rhs_eq10(k, c)) / den;
    e.figures["dVdt_minus_rhs9_at_worst"] = c.Vdot - rhs_eq9(sys, k, c);
    e.figures["dVdt_at_worst"] = c.Vdot;
  }
  fill_from_search(e, o, tol, "max (dV/dt - RHS(9)) / (|s|^2 + |s||e|) (dV/dt along the closed loop by dual numbers)");
  if (!r.reliable) {
    e.verdict = combine(e.verdict, Verdict::Inconclusive);
    e.notes.push_back("a constant's search did not converge on every start: the constants are not reliable");
  }
  r.evidence.push_back(e);
  return r;
}

}  // namespace afsmc::proofs
