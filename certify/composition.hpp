#pragma once
// Eqs. (9) and (10) proven by composing certificates, the paper's own argument made sound: no branch-and-bound
// of their own (a short one only attains values and cross-checks).
//
// (9) from the constants. Where the closed loop has the structure of structured_loop.hpp over the whole
// region box (plant ≡ nominal, M proven symmetric) with the derived law (σ = 1) and f_ext ≡ 0,
//   V̇ − RHS(9) = drift − RHS(10),  drift = sᵀM(λ̇∘e) + ½ sᵀṀs,
// and, where λ̇ is the true rate that C.O9.beta2 bounds (λ̇ with the ë of the control),
//   sᵀM(λ̇∘e) ≤ ‖s‖ ‖M‖₂ max_i |λ̇_i| ‖e‖ ≤ μ_p β2_p ‖s‖‖e‖,   ½ sᵀṀs ≤ ½ β1_p ‖s‖²   (Cauchy–Schwarz),
// with μ_p, β1_p, β2_p the proven upper ends of C.O5.mu, C.O9.beta1, C.O9.beta2 over the region. So
//   V̇ − RHS(9) ≤ (μ_p β2_p − μ β2) ‖s‖‖e‖ + ½ (β1_p − β1) ‖s‖² ≤ ½ (β1_p − β1) t_min²  on D
// for constants μ ≥ μ_p, β1 ≥ β1_p, β2 ≥ β2_p (D: some |s_i| ≥ t_i, so ‖s‖ ≥ t_min). Each premise is decided on
// the data of the root box; where one fails (the printed law, a disturbance, model mismatch, a λ̇ without
// the control's ë, constants below the proven ends) the composition says which, and the caller falls back to
// the 22-variable branch-and-bound.
//
// (9′) likewise: drift = sᵀM(λ̇∘e) + sᵀf + ½ sᵀṀs with |f_i| ≤ F_i, so V̇ − RHS(9′) = V̇ − RHS(9) − Σ F_i |s_i|
// has the same bound ½ (β1_p − β1) t_min² on D.
//
// (10) decrease from (9) and adequacy. RHS(9) = −(LHS(10) − RHS(10)) identically, so on D
//   V̇ = (V̇ − RHS(9)) + (RHS(10) − LHS(10)) ≤ sup(V̇ − RHS(9)) + sup(RHS(10) − LHS(10)),
// which is < 0 when both are certified with the same constants and the sum of their proven sups is < 0; the
// same from (9′) and (10′) (RHS(9′) = −(LHS(10′) − RHS(10′)) with the same F).
#include <string>
#include <vector>

#include "proofs/closed_loop.hpp"
#include "proofs/paper_terms.hpp"

namespace afsmc::certify {

// The premises of the composition for (9): each one unmet, named (empty: all hold). With `robust`, those of
// (9′) (proofs/paper_terms.hpp): the same but for f_ext and the mismatch force, whose sᵀf term (9′) bounds by
// Σ F_i |s_i| with F ≥ the proven sup |f_i| (the caller's to ensure: certify.cpp uses C.O9.force's ends).
std::vector<std::string> bound_premises_unmet(const proofs::ProofSystem& sys, const proofs::Constants& used,
                                              const proofs::Constants& proven, bool robust = false);

// The proven upper bound of sup (V̇ − RHS(9)) over the region ∩ D, outward-rounded: ½ (β1_p − β1) t_min²
// (≤ 0). Only meaningful when bound_premises_unmet is empty.
double composed_bound_upper(const proofs::ProofSystem& sys, const proofs::Constants& used,
                            const proofs::Constants& proven);

// sup V̇ over D ≤ a + b (outward-rounded), from sup (V̇ − RHS(9)) ≤ a and sup (RHS(10) − LHS(10)) ≤ b.
double composed_decrease_upper(double bound_upper, double adequacy_upper);

}  // namespace afsmc::certify
