// O5: eq. (5), V = ½ sᵀ M s, is a Lyapunov candidate over the region: M(q) symmetric and positive
// definite, with m_min ≤ λ_min(M) and sup ‖M‖ finite, so that ½ m_min ‖s‖² ≤ V ≤ ½ sup‖M‖ ‖s‖².
#include <cmath>

#include "proofs/objectives.hpp"
#include "proofs/obligations.hpp"

namespace afsmc::proofs {

O5Result prove_o5(const ProofSystem& sys, const SearchSettings& search) {
  O5Result r;
  const std::string region = describe_region(sys.region) + "; plant " + model::to_string(sys.plant.variant());

  const SearchOutcome norm =
      worst_case_search(sys, spectral_norm_objective(sys, "sup ||M||", false, PlantMass{}), search);
  const SearchOutcome asym =
      worst_case_search(sys, spectral_norm_objective(sys, "sup ||M - M^T||", false, PlantMassAsymmetry{}), search);
  const SearchOutcome eig = worst_case_search(sys, mass_min_eigenvalue_objective(sys), search);
  r.mu = norm.best();  // the larger of Ipopt's and the sampling's (NaN when neither found a point)
  r.mu_reliable = search_reliable(norm) && std::isfinite(r.mu);

  auto o5_evidence = [&](std::string id, std::string claim) {
    Evidence e = make_evidence(std::move(id), "eq. (5)", {PaperItem::Eq5}, std::move(claim));
    e.region = region;
    e.seed = search.seed;
    return e;
  };

  Evidence sym =
      o5_evidence("O5.symmetric", "M(q) = M(q)^T over the region (needed for dV/dt = s^T M sdot + 1/2 s^T Mdot s)");
  // Judged relative to sup ||M||: rounding in a symmetric M gives exactly 0 here.
  fill_from_search(sym, asym, 1e-12 * (std::isfinite(r.mu) ? r.mu : 1.0),
                   "sup ||M - M^T||_2 (spectral norm: max u^T (M - M^T) v over unit u, v; re-evaluated by SVD)");
  record_search(sym, norm, "sup ||M||_2", "mu.");
  sym.figures["sup_norm_M"] = r.mu;
  sym.figures["relative_asymmetry"] = sym.worst / r.mu;
  r.evidence.push_back(sym);

  Evidence pd = o5_evidence("O5.positive_definite",
                            "M(q) positive definite over the region: m_min = min lambda_min((M + M^T)/2) > 0, "
                            "sup ||M|| finite");
  fill_from_search(pd, eig, 0.0,
                   "min lambda_min((M + M^T)/2) (min u^T M u over unit u; re-evaluated by eigen-decomposition)");
  record_search(pd, norm, "sup ||M||_2", "mu.");
  pd.figures["m_min"] = pd.worst;
  pd.figures["sup_norm_M"] = r.mu;
  // A zero least eigenvalue is not positive definite: the judge fails only below 0, so check 0 itself.
  if (pd.verdict != Verdict::Fail && std::isfinite(pd.worst) && pd.worst <= 0.0) pd.verdict = Verdict::Fail;
  if (!std::isfinite(r.mu)) pd.verdict = combine(pd.verdict, Verdict::Inconclusive);
  else if (!r.mu_reliable) pd.verdict = combine(pd.verdict, Verdict::Inconclusive);
  if (pd.verdict != Verdict::Fail && std::isfinite(r.mu)) {
    pd.notes.push_back("V bounds over the region: 1/2 m_min ||s||^2 <= V <= 1/2 sup||M|| ||s||^2 with m_min = " +
                       std::to_string(pd.worst) + ", sup||M|| = " + std::to_string(r.mu));
  }
  r.evidence.push_back(pd);
  return r;
}

}  // namespace afsmc::proofs
