#pragma once
// Control-law layer: the law under test at random points of the region, through the proofs' closed loop
// (proofs/closed_loop.hpp: the controller's torque from its nominal model, the plant's acceleration, and
// the TRUE V̇ of V = ½ sᵀMs along the motion by dual numbers, with λ̇ computed from the ë the control
// produces) and the proofs' terms of eqs. (8)-(10) (proofs/paper_terms.hpp).
//
// The condition of eq. (10) is tested with the constants of eq. (9) taken at the point itself
// (β1 = ‖Ṁ‖, β2 = ‖λ̇‖ = max|λ̇_i|, μ = ‖M‖, spectral norms): the region-wide suprema O9 computes are at least
// these, so the condition with the suprema implies the condition tested here, and "(10) ⇒ V̇ < 0" tested
// pointwise is the stronger statement.
#include <vector>

#include "proofs/closed_loop.hpp"
#include "proofs/paper_terms.hpp"
#include "properties/property.hpp"
#include "properties/suite_config.hpp"

namespace afsmc::properties {

// The proof system of a suite: plant, controller, region. With `exact_nominal`, the controller's nominal
// model is replaced by the plant (variant and parameters): the setting in which eq. (8) is claimed.
proofs::ProofSystem proof_system(const SuiteConfig& c, bool exact_nominal);

// Some |s_i| ≥ φ_i (sign switching: s ≠ 0): where K_adequate claims V̇ < 0.
bool outside_layer(const control::SwitchingConfig& sw, const Vec3<double>& s);

// eq. (9) constants at one point (see the header comment).
proofs::Constants local_constants(const proofs::ClosedLoopPoint<double>& cl);

// eq. (8) for the law under test, exact nominal model, no disturbance: V̇_true = eq. (8).
Observation eval_law_identity8(const SuiteConfig& c, const LawCase& x);
// The decomposition with disturbance and model mismatch (any law): V̇_true = eq. (8) + sᵀw + sᵀf_ext, where
// w = law_residual (what τ lacks against the law that makes eq. (8) exact on the plant). Needs symmetric M.
Observation eval_law_decomposition(const SuiteConfig& c, const LawCase& x);
// O10 soundness: where Σ K_i s_i sw(s_i) > β2 μ‖s‖‖e‖ + ½β1‖s‖² (exact nominal, no disturbance), V̇ < 0.
Observation eval_law_decrease_where_eq10(const SuiteConfig& c, const LawCase& x);
// The paper's conclusion "V̇ < 0 for all s ≠ 0" over the region with the configured K (exact nominal, no
// disturbance): V̇ < 0 at every point outside the boundary layer (some |s_i| ≥ φ_i; sign switching: s ≠ 0).
Observation eval_law_k_adequate(const SuiteConfig& c, const LawCase& x);
// A disturbance within its bound d: where Σ K_i s_i sw(s_i) − Σ d_i|s_i| > β2 μ‖s‖‖e‖ + ½β1‖s‖² (λ̇ and β2
// under the disturbance), V̇ < 0. Cases draw |f_i| ≤ fext_scale·d_i.
Observation eval_law_disturbance(const SuiteConfig& c, const LawCase& x);

// `fext_scale` > 1 draws disturbances beyond the bound the condition assumes (for tests that show the
// property failing).
std::vector<Property> law_properties(const SuiteConfig& c, double fext_scale = 1.0);

}  // namespace afsmc::properties
