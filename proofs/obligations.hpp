#pragma once
// The proof obligations O5-O10 of the paper's stability argument (eqs. 5-10), each returning evidence.
// prove.hpp runs them in the order of obligation_registry() and shares the constants between them.
#include <functional>
#include <string>
#include <vector>

#include "common/evidence.hpp"
#include "proofs/paper_terms.hpp"
#include "proofs/search.hpp"

namespace afsmc::proofs {

// O5: V = ½ sᵀMs is a Lyapunov candidate over the region: M symmetric ("O5.symmetric") and positive
// definite with finite bounds m_min ≤ λ_min, sup ‖M‖ ("O5.positive_definite"). Also returns sup ‖M‖ (μ).
struct O5Result {
  std::vector<Evidence> evidence;
  double mu = 0.0;  // sup ‖M‖₂ over the region (the worse of Ipopt and sampling)
  bool mu_reliable = false;
};
O5Result prove_o5(const ProofSystem& sys, const SearchSettings& search);

// O6, O7: eqs. (6), (7) against the true V̇ and ṡ along the closed loop (sampled identities).
std::vector<Evidence> prove_o6_o7(const ProofSystem& sys);

// O8: identity (8) for the law under test with the exact nominal model and no disturbance
// ("O8.nominal"), then with the region's disturbance and model mismatch ("O8.perturbed").
std::vector<Evidence> prove_o8(const ProofSystem& sys);

// O9: the constants of eq. (9) and whether V̇ ≤ RHS(9) holds ("O9.bound").
struct O9Result {
  std::vector<Evidence> evidence;
  Constants constants;
  bool reliable = false;  // every search converged
};
O9Result prove_o9(const ProofSystem& sys, const SearchSettings& search, double mu, bool mu_reliable);
// Only O9's constants and their reliability, the same as prove_o9's, without the search of (9) itself
// (evidence empty): for callers that need only the constants, e.g. the O10 steps.
O9Result prove_o9_constants(const ProofSystem& sys, const SearchSettings& search, double mu, bool mu_reliable);

// O10: the gain condition (10): soundness, adequacy, decrease, and the gain scale it needs.
std::vector<Evidence> prove_o10(const ProofSystem& sys, const SearchSettings& search, const Constants& k,
                                bool constants_reliable);
// Steps of prove_o10 alone, for callers that need only them: {O10.soundness, O10.decrease}, O10.adequacy.
std::vector<Evidence> prove_o10_decrease(const ProofSystem& sys, const SearchSettings& search, const Constants& k,
                                         bool constants_reliable);
Evidence prove_o10_adequacy(const ProofSystem& sys, const SearchSettings& search, const Constants& k,
                            bool constants_reliable);

// OA: the argument a registered law states for itself (control/law.hpp), in place of O8-O10: "OA.vdot" its V̇
// (sampled identity, exact model, no disturbance), "OA.decrease" V̇ < 0 over the region (searched).
Evidence prove_own_vdot(const ProofSystem& sys);
Evidence prove_own_decrease(const ProofSystem& sys, const SearchSettings& search);

// What the obligations pass along, in registry order: O5's μ feeds O9, O9's constants feed O10.
struct ProofContext {
  const ProofSystem& sys;
  const SearchSettings& search;
  double mu = 0.0;
  bool mu_reliable = false;
  Constants constants;
  bool constants_reliable = false;
};

// One entry of the registry: a new obligation is a file with its run() and one line in
// obligation_registry() (prove.cpp).
struct Obligation {
  std::string step;      // the progress line, e.g. "O9: bound (9)"
  std::string equation;  // the equations its evidence checks, e.g. "eq. (9)"
  std::function<std::vector<Evidence>(ProofContext&)> run;
  bool (*applies)(control::ControllerKind) = nullptr;  // the laws whose argument has this step (nullptr: every law)
};
// In dependency order; prove_all runs them so.
const std::vector<Obligation>& obligation_registry();

// Fills verdict, worst, counterexample, solver runs, statuses and the Ipopt-versus-sampling figures of
// `e` from a search. A violation (worst beyond `tolerance` in the bad direction: above for maximised
// objectives, below for minimised ones) is a FAIL; otherwise INCONCLUSIVE unless every Ipopt start
// converged and every sampled point could be evaluated; otherwise PASS.
void fill_from_search(Evidence& e, const SearchOutcome& o, double tolerance, const std::string& worst_label);
// Adds the figures (names prefixed), statuses and notes of an auxiliary search, without a verdict.
void record_search(Evidence& e, const SearchOutcome& o, const std::string& label, const std::string& prefix);
// Every start converged, every sampled point was evaluated, something was found.
bool search_reliable(const SearchOutcome& o);

}  // namespace afsmc::proofs
