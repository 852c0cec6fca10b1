#pragma once
// The paper's claims of Sections 3-4, judged on the numbers the components produced (scenario metrics,
// Monte Carlo statistics, the obligations' verdicts). The thresholds come from the paper's words or, where
// it gives none ("low error"), from the controller's own boundary-layer bound, stated in each evidence.
#include <vector>

#include "campaign/results.hpp"
#include "common/scalar.hpp"
#include "study/study.hpp"

namespace afsmc::campaign {

struct ClaimSettings {
  double settling_limit = 0.5;       // [s] Section 4: "errors approaching zero in under 0.5 seconds"
  double overshoot_limit_pct = 0.1;  // "There is no overshoot": at most this % of the step (numerical floor)
  // Ultimate tracking-error bound per joint: inside the boundary layer |s_i| ≤ φ_i, so |e_i| → ≤ φ_i/λ_min
  // (λ_min: the least fuzzy singleton, or the constant λ); floored at 1e-3 for sign switching (φ unused).
  Vec3<double> error_bound{1e-3, 1e-3, 1e-3};
};

// The settings for a study (error_bound from its switching φ and its λ).
ClaimSettings claim_settings(const study::Study& s);

// One evidence per claim, ids "claim.*" (equation "Section 3" / "Section 4" / "Section 5"). Uses the AFSMC
// runs (the paper's controller) whatever the controller under test is, and the "obligations" group.
std::vector<Evidence> judge_claims(const Results& r, const ClaimSettings& c);

}  // namespace afsmc::campaign
