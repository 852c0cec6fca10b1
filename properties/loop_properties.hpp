#pragma once
// Closed-loop layer: short simulations (SuiteConfig::horizon, sampled-data CVODE as configured) of the
// controller under test on the plant, from random initial errors, references, disturbances within their
// bound and plant deviations within the region's.
//
// The analytic bounds, per joint i, from the sliding argument for the derived law with the exact nominal
// model and a diagonal plant M (the lagrangian model): M_ii ṡ_i = −K_i sw(s_i) + f_i + M_ii λ̇_i e_i, so
// outside the boundary layer d|s_i|/dt ≤ −η_i with
//   η_i = (K_i − d_i) / M̄_ii − Λ̇_i Ē_i,
//   Ē_i = max(|e_i(0)|, |s_i(0)| / λ_min)             (|e_i| while |s_i| ≤ |s_i(0)|: ė = s − λe),
//   Ė_i = |s_i(0)| + λ_max Ē_i,  Ë_i = (K_i + d_i) / M_ii,min + λ_max Ė_i   (ë_i = (f_i − K_i sw)/M_ii − λ_i ė_i),
//   Λ̇_i = slope_e Ė_i + slope_ed Ë_i                 (0 for a constant λ),
// M̄_ii and M_ii,min being the plant's extreme diagonal entries over the region's q box enlarged by e_max.
// Where η_i > 0: reaching time t_r,i ≤ (|s_i(0)| − φ_i)⁺ / η_i ≤ |s_i(0)|/η_i, and after it
// |e_i(t)| ≤ φ_i/λ_min + Ē_i e^{−λ_min (t − t_r,i)} (the layer is invariant). These formulas are what the
// paper's argument promises for ANY configuration; the simulation decides whether the configured one
// keeps the promise (the printed law and the printed model do not satisfy the assumptions, and fail).
#include <optional>
#include <vector>

#include "properties/property.hpp"
#include "properties/suite_config.hpp"
#include "simulation/closed_loop.hpp"

namespace afsmc::properties {

rc::Gen<LoopCase> loop_case(const SuiteConfig& c, double fext_scale = 1.0, bool allow_step = true);

// The closed loop of a case for `controller` (the suite's, or a baseline), ready to simulate.
sim::ClosedLoopSystem loop_of(const SuiteConfig& c, const control::ControllerConfig& controller, const LoopCase& x,
                              double horizon);

// η_i of the header comment for a case (NaN where undefined), and the λ range of a controller.
struct ReachingBound {
  Vec3<double> eta, s0, e_bar, t_reach;  // t_reach = (|s0| − φ)⁺/η where η > 0, else +inf
  double lambda_min = 0.0, lambda_max = 0.0;
};
ReachingBound reaching_bound(const SuiteConfig& c, const LoopCase& x);

Observation eval_loop_bounded(const SuiteConfig& c, const LoopCase& x);
Observation eval_loop_lyapunov(const SuiteConfig& c, const LoopCase& x);
// The cheap precondition of eval_loop_reaching (not applicable), decided without simulating.
std::optional<Observation> screen_loop_reaching(const SuiteConfig& c, const LoopCase& x);
Observation eval_loop_reaching(const SuiteConfig& c, const LoopCase& x);
std::optional<Observation> screen_loop_ultimate(const SuiteConfig& c, const LoopCase& x);
Observation eval_loop_ultimate(const SuiteConfig& c, const LoopCase& x);
// The AFSMC (the suite's controller with kind afsmc) against a baseline (smc or ctc) with everything else
// equal: same plant, nominal model, law, switching, K, φ, initial state, reference, disturbance, sampling.
// Holds when the AFSMC's IAE summed over the joints is at most the baseline's (+1 %).
Observation eval_loop_versus(const SuiteConfig& c, const LoopCase& x, control::ControllerKind baseline);

// Only the properties that apply to the configured controller kind (the s-based ones need a sliding
// surface: not for ctc).
std::vector<Property> loop_properties(const SuiteConfig& c, double fext_scale = 1.0);

}  // namespace afsmc::properties
