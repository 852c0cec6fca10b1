#pragma once
// The fixed experiments that decide the errata on the scope of the paper's own statements, whatever
// region the study asks its proofs about. Each returns evidence in the non-gating group "errata":
//
//   errata.eq2.printed_simulation   the paper as printed (plant and nominal eq. 2, law eq. 3, sign) on the
//                                   constant-target scenario: where the printed M stops the run
//   errata.eq3.<law>_law.O8         identity (8) for the printed and the derived law (O8.nominal)
//   errata.eq3.<law>_law.simulation both laws on the consistent plant, constant target
//   errata.eq9.disturbance          a constructed point (e = 0, f_ext = f_max sign(s), small |s|) where
//                                   dV/dt exceeds RHS(9) for any finite beta1: eq. (9) lacks -s^T f_ext
//   errata.eq10.global              "(10) ensures dV/dt < 0 for all s != 0": (10) along a growing-|s| ray
//                                   with beta1 bounded below over the model workspace, and a sampled search
//                                   for dV/dt >= 0 outside the boundary layer over the paper-scope region
//   errata.k_scaling                beta2 = sup |lambdadot| and (10) for K scaled by 1, 10, 100 (sampled)
#include <vector>

#include "common/evidence.hpp"
#include "proofs/region.hpp"
#include "study/study.hpp"

namespace afsmc::campaign {

// The region the paper's statements are read on when they say "for all": the model workspace box, with
// the bounds on errors, velocities and accelerations of proofs::Region's defaults (fixed in code, so that
// no study can shrink it), no disturbance, the exact model, outside the boundary layer.
proofs::Region paper_scope_region();

// Along s = rho (1, 1, 1)/sqrt(3) with e = 0, LHS(10) <= rho sum K_i / sqrt(3) and RHS(10) >= 1/2 beta1 rho^2:
// (10) fails for every rho beyond this radius (infinite when beta1 = 0, a constant M).
double eq10_crossing_radius(double sum_K, double beta1);

// The experiments that need nothing from the study's own obligations.
std::vector<Evidence> errata_experiments(const study::Study& s);

// The experiments that use the study's searched constants (beta1 from O9); `obligations` may be null (then
// they are INCONCLUSIVE, saying why).
std::vector<Evidence> errata_experiments_with_constants(const study::Study& s,
                                                        const std::vector<Evidence>* obligations);

}  // namespace afsmc::campaign
