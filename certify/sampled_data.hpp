#pragma once
// R.sampled: the sliding condition over the certified set B survives the controller's zero-order hold.
//
// The proofs are continuous-time; the controller holds τ(t_k) for Ts. Within a sample the applied torque is
// τ(t) + Δτ(t), Δτ = τ(t_k) − τ(t), so (eq. 1) q̈ gains M⁻¹Δτ, ë loses it, and with λ̇ = ∂λ/∂e ė + ∂λ/∂ė ë
// (eq. 7) ṡ_i changes by −(1 + e_i ∂λ_i/∂ė_i)(M⁻¹Δτ)_i. While the state is in B's covering box X and
// |Δτ_j| ≤ Ts T_j, T_j ≥ sup_X |τ̇_j| (τ̇ along the sampled motion: q̈ with the hold's M⁻¹Δτ, q⃛_d = 0), so
//   sign(s_i) ṡ_i ≤ −η_i^B + Ts ρ_i,   ρ_i = (1 + ε_i L_i) Σ_j |M⁻¹|_ij T_j,   L_i ≥ sup_X |∂λ_i/∂ė_i|,
// with η^B the proven sliding rate over B (R.settling). If η_i^B > Ts ρ_i for every joint, the s-faces of B
// stay inward under the hold (the e-faces do not depend on τ: ė = s − λ∘e), so a trajectory sampled from B
// cannot leave it: at a first exit the path had been in B ⊆ X, where the bounds hold. The a-priori bound is
// closed by self-consistency: T is computed with |Δτ| ≤ Ts T_guess, T_guess = 2 T_continuous, and must come
// out ≤ T_guess (else INCONCLUSIVE). The largest Ts is the linear estimate min_i η_i^B/ρ_i, then checked.
// Scope: B's trajectory class (references with q⃛_d = 0: at the largest scale, constant targets), the plant
// ≡ the nominal model where the structured loop applies, |f_ext| within the region's bound held constant over
// a sample (its rate is not bounded here: f_ext = 0 on the default region).
#include "certify/reaching.hpp"

namespace afsmc::certify {

// `sample_time` is the controller's Ts; `continuous` true when the study's controller has no hold; `boxes`
// reports each branch-and-bound run's boxes (may be empty); `ledger`: as certify_trajectory_sets's.
Evidence sampled_data_certificate(const proofs::ProofSystem& sys, const CertifyConfig& config,
                                  const TrajectorySets& sets, double sample_time, bool continuous,
                                  const ProgressFn& boxes = {}, proofs::SearchLedger* ledger = nullptr,
                                  ProofRecorder* recorder = nullptr);

}  // namespace afsmc::certify
