#pragma once
// The branch-and-bound problems of the certificates: each a function of the region variables over the
// region's box, written once on the generic model, controller and closed loop (proofs/), enclosed by
// certify/region_enclosure.hpp. Maximised; a minimum is certified as the sup of its negative.
#include "certify/branch_bound.hpp"
#include "proofs/paper_terms.hpp"

namespace afsmc::certify {

// −λ_min((M + Mᵀ)/2) of the plant over the whole box (so λ_min > 0 ⇔ sup < 0).
Problem mass_lambda_min_problem(const proofs::ProofSystem& sys);
// ‖M‖₂ of the plant over the whole box.
Problem mass_norm_problem(const proofs::ProofSystem& sys);
// ‖Ṁ‖₂ of the plant over the whole box.
Problem mass_rate_norm_problem(const proofs::ProofSystem& sys);
// |λ̇_joint| along the closed loop: enclosed over the whole box (an upper bound over box ∩ D), attained at
// points of D (D: sliding_domain), as the searches do.
Problem lambda_rate_problem(const proofs::ProofSystem& sys, int joint);
// RHS(10) − LHS(10) with the constants k, over the box ∩ D: K satisfies (10) where < 0.
Problem adequacy_problem(const proofs::ProofSystem& sys, const proofs::Constants& k);
// V̇ along the closed loop (dual numbers), over the box ∩ D.
Problem decrease_problem(const proofs::ProofSystem& sys);
// The same as decrease_problem for a registered law's C.OA.decrease, under the definition the checker re-derives
// with its floor of the switching power over D ("loop.vdot_floored", check/definitions.cpp).
Problem own_decrease_problem(const proofs::ProofSystem& sys);
// V̇ − RHS(9) with the constants k, over the box ∩ D: (9) holds where ≤ 0.
Problem bound_problem(const proofs::ProofSystem& sys, const proofs::Constants& k);

// Eq. (10) reduced to s (certify/problems_reduced.cpp): the hull S of s over the region, proven per joint
// by branch-and-bound on ±s_i (the law alone), to the relative width kSurfaceTolerance (any width is sound).
inline constexpr double kSurfaceTolerance = 1e-3;
struct SurfaceHull {
  bool ok = false;
  std::array<Interval, 3> s;
  std::size_t boxes = 0;
};
SurfaceHull surface_hull(const proofs::ProofSystem& sys, const Budget& b);
// e*_i = the largest |e_i| of the region box: ‖e‖ ≤ ‖e*‖ at every region point.
Vec3<double> largest_error(const proofs::Region& r);
// RHS(10) − LHS(10) at (s, e*) over s ∈ hull ∩ D (3 variables). Below 0 on it ⇒ (10) over the region ∩ D
// (a relaxation: it can fail where the 22-variable problem holds, never the other way round).
Problem adequacy_reduced_problem(const proofs::ProofSystem& sys, const proofs::Constants& k, const SurfaceHull& hull);

// The corrected theorem under a disturbance (proofs/paper_terms.hpp, eqs. 9′ and 10′). F bounds the structured
// loop's force f = f_ext + w (proofs/structured_loop.hpp) joint by joint.
// sign · f_joint over the whole box; undefined (NaN) where the loop has no structured force (premise of 9′).
Problem force_problem(const proofs::ProofSystem& sys, int joint, double sign);
// V̇ − RHS(9′) over the box ∩ D (the cross-check of the composed (9′), and its branch-and-bound otherwise).
Problem robust_bound_problem(const proofs::ProofSystem& sys, const proofs::Constants& k, const Vec3<double>& force);
// RHS(10′) − LHS(10′) over the box ∩ D.
Problem robust_adequacy_problem(const proofs::ProofSystem& sys, const proofs::Constants& k, const Vec3<double>& force);
// (10′) at (s, e*) over s ∈ hull ∩ D, as adequacy_reduced_problem.
Problem robust_adequacy_reduced_problem(const proofs::ProofSystem& sys, const proofs::Constants& k,
                                        const Vec3<double>& force, const SurfaceHull& hull);

}  // namespace afsmc::certify
