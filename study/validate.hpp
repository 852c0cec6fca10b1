#pragma once
// Range and consistency checks of a whole study. Throws InputError naming the full key path
// ("region.q_lo[1]", "scenarios[2].name") and the reason. The controller, trajectory and disturbance
// are checked by control/validate.hpp and the parameters by model::validate; this adds the rest
// (integrator, scenarios and their names, Monte Carlo and its scenario reference, region, proof, properties).
// Data only: the ids of [gate] require_certified are checked against the certificate registry where a
// study meets it (certify::validate_certificate_ids; the CLI on loading, cli/load_study.hpp).
#include "study/study.hpp"

namespace afsmc::study {

void validate(const Study& s);

// The [tuning] table (study/validate_tuning.cpp); part of validate(s).
void validate_tuning(const Study& s);

}  // namespace afsmc::study
