#pragma once
// Range and consistency checks of a whole study. Throws InputError naming the full key path
// ("region.q_lo[1]", "scenarios[2].name") and the reason. The controller, trajectory and disturbance
// are checked by control/validate.hpp and the parameters by model::validate; this adds the rest
// (integrator, scenarios and their names, Monte Carlo and its scenario reference, region, proof, properties).
#include "study/study.hpp"

namespace afsmc::study {

void validate(const Study& s);

// The [tuning] table (study/validate_tuning.cpp); part of validate(s).
void validate_tuning(const Study& s);

// Each id a certificate id (certify::certificate_ids(), certify::trajectory_certificate_ids()), none twice;
// the error names path[i].
void validate_required_certificates(const std::vector<std::string>& ids, const std::string& path);

}  // namespace afsmc::study
