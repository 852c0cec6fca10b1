#pragma once
// Certified enclosures of the stability argument (eqs. 5, 9, 10) over the proof region: one entry point for
// `afsmc prove`, the report and the gate. Evidence ids (in this order):
//   C.O5.lambda_min  λ_min((M + Mᵀ)/2) > 0 over the region       figures: proven_lower, attained, searched
//   C.O5.mu          μ = sup ‖M‖₂ bracketed                       figures: searched, attained, proven_upper,
//   C.O9.beta1       β1 = sup ‖Ṁ‖₂ bracketed                        relative_width (and per joint for β2)
//   C.O9.beta2       β2 = sup ‖λ̇‖₂ = max_i sup |λ̇_i| over D bracketed
//   C.O9.bound       V̇ ≤ −Σ K_i s_i sw(s_i) + β2 μ ‖s‖‖e‖ + ½ β1 ‖s‖² over D, with the proven constants
//   C.O10.adequacy   Σ K_i s_i sw(s_i) > β2 μ ‖s‖‖e‖ + ½ β1 ‖s‖² over D, with the proven constants
//   C.O9.force       F_i = sup |f_ext,i + w_i| over the region, bracketed per joint (w: a deviated plant's
//                    mismatch force, proofs/structured_loop.hpp)        figures: proven_upper.jointN, ...
//   C.O9.bound.robust      (9′): V̇ ≤ RHS(9) + Σ F_i |s_i| over D        figures: force.jointN (F used)
//   C.O10.adequacy.robust  (10′): Σ K_i s_i sw(s_i) > RHS(10) + Σ F_i |s_i| over D
//   C.O10.decrease   V̇ < 0 over D: composed from (9) and (10), else from (9′) and (10′) (composition.robust)
//   C.OA.decrease    a registered law's own argument (control/law.hpp): V̇ < 0 over D by branch-and-bound of
//                    the loop's V̇; for such a law only C.O5.lambda_min and this one are made
// The three of the corrected theorem (proofs/paper_terms.hpp, control/DERIVATION.md step 9) only where the
// region has a force the paper's (9) leaves out (f_ext ≢ 0 or a plant that is not the nominal model).
// D is the sliding domain of certify/region_enclosure.hpp (outside the boundary layer for sat/tanh).
// Strength::Certified only for a PASS with every box closed (constants: the bracket within its tolerance)
// and for a FAIL on a certified violation box; a FAIL at a point (double) is Searched, and so is an
// INCONCLUSIVE run (budget, time cap, a box that could not be enclosed), which still reports the proven
// upper bound and the proven volume fraction.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "certify/certify_config.hpp"
#include "certify/proof_log.hpp"
#include "common/evidence.hpp"
#include "common/progress.hpp"
#include "proofs/closed_loop.hpp"
#include "proofs/search_ledger.hpp"

namespace afsmc::certify {

// The constants the searches attained (NaN where not available): the lower ends of the brackets.
struct SearchedConstants {
  double m_min = std::numeric_limits<double>::quiet_NaN();
  double mu = std::numeric_limits<double>::quiet_NaN();
  double beta1 = std::numeric_limits<double>::quiet_NaN();
  double beta2 = std::numeric_limits<double>::quiet_NaN();
  // The region point (22 variables) of O10.decrease's counterexample when that search FAILed: C.O10.decrease
  // re-evaluates its own direct problem there when its branch-and-bound does not close (empty: none).
  std::vector<double> decrease_point;
};
// From the searched evidence of proofs::prove_all (O5.positive_definite: m_min, sup_norm_M; O9.bound:
// beta1, beta2, mu; O10.decrease: its counterexample).
SearchedConstants searched_constants(const std::vector<Evidence>& searched);

using Progress = std::function<void(const std::string&)>;

// All in the order above (certificate_registry.hpp); `only` (ids) restricts the evidence returned, and the runs to
// those and the constants they need (C.O9.bound and C.O10.adequacy need C.O5.mu, C.O9.beta1, C.O9.beta2; their (9′),
// (10′) C.O9.force too; C.O10.decrease all of them). Throws InputError (certify_config.hpp: validate) for a budget out
// of range or an unknown id in `only`. `ledger`: a campaign shared by N shards (certify/shared_run.hpp); while any of
// its runs is pending the evidence is incomplete and only the ledger's new entries count. `recorder`: every run's proof
// log, under its certificate's id (certify/proof_log.hpp; unsharded runs only).
std::vector<Evidence> certify_obligations(const proofs::ProofSystem& sys, const CertifyConfig& config,
                                          const SearchedConstants& searched, const Progress& progress = {},
                                          const std::vector<std::string>& only = {}, const ProgressFn& boxes = {},
                                          proofs::SearchLedger* ledger = nullptr, ProofRecorder* recorder = nullptr);

// The region has a force the print's (9) leaves out (f_ext ≢ 0, or a plant that is not the nominal model):
// the corrected theorem's certificates are made.
bool region_has_force(const proofs::ProofSystem& sys);

}  // namespace afsmc::certify
