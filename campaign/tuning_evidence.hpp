#pragma once
// The tuning search (tuning/tune.hpp) as evidence, group "tuning" (not gating: it is about the paper's
// claims over the parameters the paper leaves unstated, not about the study's own tuning):
//   tuning.<controller>  PASS: the search found a tuning meeting Section 4's claims under the actuator limit,
//                        confirmed with the study's integrator; FAIL: none in the searched space with this budget
//                        (simulated: a statement about the search), or none can exist (fact: a holding torque
//                        above the limit); INCONCLUSIVE: no evaluation completed, or the study's integrator did
//                        not confirm what the screening found.
//   tuning.sensitivity   the one-at-a-time sweep around the study's tuning (PASS when every point ran).
#include <string>

#include "campaign/results.hpp"
#include "tuning/tune.hpp"

namespace afsmc::campaign {

// The requirements of the search: the claims table's thresholds (claim_settings).
tuning::Requirements tuning_requirements(const study::Study& s);

// `budget`: how the budget was set, for the evidence's region ("tuning.evaluations = 160", "--budget 40").
EvidenceGroup tuning_group(const tuning::TuneResult& t, const std::string& budget);

// "K.joint1 = 30, ..." of a search's best (or any) evaluation.
std::string tuning_text(const tuning::ParameterSpace& space, const std::vector<double>& values);
// "K in [1, 1e4] (log), ..." of a space.
std::string space_text(const tuning::ParameterSpace& space);

}  // namespace afsmc::campaign
