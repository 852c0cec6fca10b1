#pragma once
// The terms of the paper's stability argument, eqs. (6)-(10), evaluated at a closed-loop point, on any
// scalar. Each is written as printed where the print is a formula, and in its correct form beside it.
#include "proofs/closed_loop.hpp"

namespace afsmc::proofs {

// The constants of eq. (9): β1 ≥ ‖Ṁ‖, β2 ≥ ‖λ̇‖ and μ ≥ ‖M‖ over the region (spectral norms).
struct Constants {
  double beta1 = 0.0;
  double beta2 = 0.0;
  double mu = 0.0;
  // For the optimiser only: ‖e‖ is replaced by sqrt(‖e‖² + ε²) so that the sups at e = 0 are smooth
  // points (O9 sets ε = 1% of max e_max: the optimiser's RHS(10) is then at most β2 μ ‖s‖ ε larger);
  // every reported value is re-evaluated with the plain norm.
  double e_smoothing = 1e-12;
};

template <class T>
T dot3(const Vec3<T>& a, const Vec3<T>& b) {
  return T(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}
template <class T>
T quad3(const Vec3<T>& a, const Mat3<T>& m, const Vec3<T>& b) {
  return dot3(a, mat_vec(m, b));
}
// ‖v‖, for the optimiser kept differentiable at v = 0 by sqrt(‖v‖² + ε²); the double re-evaluation and
// the enclosures (which must contain the plain norm) use the plain norm.
template <class T>
T norm3(const Vec3<T>& v, double eps = 1e-12) {
  using std::sqrt;
  if constexpr (std::is_same_v<T, double>) return std::sqrt(dot3(v, v));
  else if constexpr (is_enclosure_v<T>) return enclosure_norm(v);
  else return T(sqrt(T(dot3(v, v) + eps * eps)));
}

// Σ K_i s_i sw(s_i): the paper's Σ K_i |s_i| (eq. 8) for sign; for sat/tanh the same term with sw in place
// of sign, which is what the law actually supplies (written K_i |s_i| |sw(s_i)|: structured_loop.hpp).
template <class T>
T switching_power(const ProofSystem& sys, const ClosedLoopPoint<T>& c) {
  return switching_power_of(sys.controller.switching, c.u.s, c.sw);
}

// eq. (6) as printed: V̇ = sᵀṀs + ½ sᵀṀs.
template <class T>
T vdot_eq6_printed(const ClosedLoopPoint<T>& c) {
  return T(1.5 * quad3(c.u.s, c.Mdot, c.u.s));
}
// eq. (6) corrected (symmetric M): V̇ = sᵀMṡ + ½ sᵀṀs, with ṡ from eq. (7).
template <class T>
T vdot_eq6_correct(const ClosedLoopPoint<T>& c) {
  return T(quad3(c.u.s, c.M, c.sdot) + 0.5 * quad3(c.u.s, c.Mdot, c.u.s));
}
// eq. (7) as printed, "Ṁs = M(ë + λ̇e + λė)": the residual Ṁs − M(ë + λ̇e + λė).
template <class T>
Vec3<T> eq7_printed_residual(const ClosedLoopPoint<T>& c) {
  return mat_vec(c.Mdot, c.u.s) - mat_vec(c.M, c.sdot);
}
// eq. (7) corrected, "Mṡ = M(ë + λ̇e + λė)": the residual M(ṡ_true − (ë + λ̇e + λė)).
template <class T>
Vec3<T> eq7_correct_residual(const ClosedLoopPoint<T>& c) {
  return mat_vec(c.M, Vec3<T>(c.sdot_true - c.sdot));
}
// sᵀ λ̇ M e as printed in eq. (8) (λ̇ diagonal).
template <class T>
T lambda_rate_term(const ClosedLoopPoint<T>& c) {
  return dot3(Vec3<T>(c.u.s.cwiseProduct(c.lambda_rate)), mat_vec(c.M, c.u.e));
}
// eq. (8): V̇ = −Σ K_i s_i sw(s_i) + sᵀλ̇Me + ½ sᵀṀs.
template <class T>
T vdot_eq8(const ProofSystem& sys, const ClosedLoopPoint<T>& c) {
  return T(-switching_power(sys, c) + lambda_rate_term(c) + 0.5 * quad3(c.u.s, c.Mdot, c.u.s));
}
// What τ lacks relative to the law that makes eq. (8) exact ON THE PLANT: the derived law of eq. (3)
// evaluated on the plant (with the controller's λ), minus τ: w = M_p(q̈_d + λė) + h_p + F_p + G_p + K sw(s) − τ.
// Zero for the derived law with the exact model; with model mismatch it is the mismatch term; for the
// printed law it contains 2 M λ ė. With it, V̇ = eq. (8) + sᵀw + sᵀf_ext (symmetric M).
template <class T>
Vec3<T> law_residual(const ProofSystem& sys, const ClosedLoopPoint<T>& c) {
  const model::Model<T> plant = deviated_plant(sys.plant, c.x.dev);
  const control::ControlOutput<T> on_plant = control::sliding_mode_law(
      control::Law::Derived, sys.controller.switching, plant, c.x.q, c.x.qd, reference_at(c.x), c.u.lambda);
  return on_plant.tau - c.u.tau;
}
// eq. (10): the right-hand side β2 μ ‖s‖‖e‖ + ½ β1 ‖s‖²; the left-hand side is switching_power.
template <class T>
T rhs_eq10(const Constants& k, const ClosedLoopPoint<T>& c) {
  const T ns = norm3(c.u.s);
  return T(k.beta2 * k.mu * ns * norm3(c.u.e, k.e_smoothing) + 0.5 * k.beta1 * ns * ns);
}
// RHS(10) − LHS(10) as a function of s and e alone (it depends on the point only through them): a closed
// loop that carries s, sw(s) and e.
template <class T>
T eq10_gap_at(const ProofSystem& sys, const Constants& k, const Vec3<T>& s, const Vec3<double>& e) {
  ClosedLoopPoint<T> c;
  c.u.s = s;
  for (int i = 0; i < 3; ++i) {
    c.u.e[i] = T(e[i]);
    c.sw[i] = control::switching_function(sys.controller.switching.kind, s[i], sys.controller.switching.phi[i]);
  }
  return T(rhs_eq10(k, c) - switching_power(sys, c));  // eq. (10)
}
// eq. (9): V̇ ≤ −Σ K_i s_i sw(s_i) + β2 μ ‖s‖‖e‖ + ½ β1 ‖s‖².
template <class T>
T rhs_eq9(const ProofSystem& sys, const Constants& k, const ClosedLoopPoint<T>& c) {
  return T(-switching_power(sys, c) + rhs_eq10(k, c));
}
// V̇ − RHS(9). Where the enclosure has V̇ = drift − Σ K_i s_i sw(s_i) (closed_loop.hpp, structured_vdot), the
// switching terms cancel exactly: V̇ − RHS(9) = drift − RHS(10). Otherwise (double, AutoDiff) the direct
// difference.
template <class T>
T vdot_minus_rhs_eq9(const ProofSystem& sys, const Constants& k, const ClosedLoopPoint<T>& c) {
  if (c.structured_vdot) return T(c.Vdot_drift - rhs_eq10(k, c));
  return T(c.Vdot - rhs_eq9(sys, k, c));
}

// ---- The corrected theorem under a disturbance (control/DERIVATION.md, step 9) ----
// With the structured loop's force f = f_ext + w (w the mismatch force of a deviated plant) bounded by
// |f_i| ≤ F_i over the region, its term sᵀf in V̇ is at most Σ F_i |s_i|, so
//   (9′)  V̇ ≤ RHS(9) + Σ F_i |s_i|,   (10′)  Σ K_i s_i sw(s_i) > RHS(10) + Σ F_i |s_i|  on D,
// and (9′) with (10′) give V̇ < 0 on D. F = 0 is the paper's (9) and (10).
template <class T>
T force_power(const Vec3<double>& F, const Vec3<T>& s) {
  T p(0.0);
  for (int i = 0; i < 3; ++i) p += T(F[i] * sabs(s[i]));
  return p;
}
// RHS(10′) − LHS(10′) at (s, e), as eq10_gap_at.
template <class T>
T eq10_robust_gap_at(const ProofSystem& sys, const Constants& k, const Vec3<double>& F, const Vec3<T>& s,
                     const Vec3<double>& e) {
  return T(eq10_gap_at(sys, k, s, e) + force_power(F, s));  // eq. (10′)
}
// RHS(10′) − LHS(10′) at a closed-loop point.
template <class T>
T eq10_robust_gap(const ProofSystem& sys, const Constants& k, const Vec3<double>& F, const ClosedLoopPoint<T>& c) {
  return T(rhs_eq10(k, c) - switching_power(sys, c) + force_power(F, c.u.s));  // eq. (10′)
}
// V̇ − RHS(9′) = V̇ − RHS(9) − Σ F_i |s_i|.
template <class T>
T vdot_minus_rhs_eq9_robust(const ProofSystem& sys, const Constants& k, const Vec3<double>& F,
                            const ClosedLoopPoint<T>& c) {
  return T(vdot_minus_rhs_eq9(sys, k, c) - force_power(F, c.u.s));  // eq. (9′)
}

}  // namespace afsmc::proofs
