#pragma once
// Fuzzy layer: the λ tuner of eq. (4) of the controller under test, at inputs from inside to far outside
// its universes: a positive weight sum, λ ∈ [S, L], continuity (tiny steps at and off the set centres),
// and the Lipschitz bounds fuzzy_slope_bound_e/_ed, which are the constants O9 uses for β2:
// |λ̇_i| ≤ slope_e |ė_i| + slope_ed |ë_i|.
#include <functional>
#include <vector>

#include "properties/property.hpp"
#include "properties/suite_config.hpp"

namespace afsmc::properties {

// Inputs within ±10 universes, a second point within ±20 universes, ë within ±100·ed_universe, each on
// every scale down to 1e-2 (inputs), 1e-6 (steps), 1e-3 (ë) of that.
rc::Gen<FuzzyCase> fuzzy_case(const control::FuzzyConfig& f);
// e and ė at a set centre (or anywhere), the second point within ±1e-6 universes of it.
rc::Gen<FuzzyCase> fuzzy_step_case(const control::FuzzyConfig& f);

Observation eval_fuzzy_weight_sum(const control::FuzzyConfig& f, const FuzzyCase& x);
Observation eval_fuzzy_lambda_range(const control::FuzzyConfig& f, const FuzzyCase& x);
Observation eval_fuzzy_continuity(const control::FuzzyConfig& f, const FuzzyCase& x);
Observation eval_fuzzy_lipschitz(const control::FuzzyConfig& f, const FuzzyCase& x);
Observation eval_fuzzy_rate_bound(const control::FuzzyConfig& f, const FuzzyCase& x);

// The same judgements with the parts injected, so tests can show them failing on a wrong slope bound or
// a discontinuous λ (the configured tuner has neither).
Observation eval_fuzzy_lipschitz(const control::FuzzyConfig& f, const FuzzyCase& x, double slope_e, double slope_ed);
Observation eval_fuzzy_rate_bound(const control::FuzzyConfig& f, const FuzzyCase& x, double slope_e, double slope_ed);
// |λ(e + de, ė + dė) − λ(e, ė)| ≤ 1e-3·spread + 1e-12·scale for λ = `lambda` (spread: range of λ's values).
Observation continuity_of(const std::function<double(double e, double ed)>& lambda, double spread, double scale,
                          const FuzzyCase& x);

// The properties of the configured tuner (controller.fuzzy).
std::vector<Property> fuzzy_properties(const SuiteConfig& c);

}  // namespace afsmc::properties
