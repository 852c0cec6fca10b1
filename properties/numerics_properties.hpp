#pragma once
// Numerics layer: CVODE (as configured) against the fixed-step RK4 reference (SuiteConfig::rk4_substeps) on
// random short closed loops: the same plant, controller, reference, disturbance and sample grid.
#include <vector>

#include "properties/property.hpp"
#include "properties/suite_config.hpp"

namespace afsmc::properties {

// Horizons from 10 samples up to SuiteConfig::numerics_horizon; no step disturbances (the integrators do not
// stop at the step time, and across a jump inside a step RK4 is only first-order: no reference there).
rc::Gen<NumericsCase> numerics_case(const SuiteConfig& c);

// max over samples and joints of |x_cvode − x_rk4| / max(1, |x_rk4|), x = q and q̇, ≤ rk4_tolerance; both
// runs must end with the same status at the same sample (a shared failure is not evaluable).
Observation eval_numerics_cvode_vs_rk4(const SuiteConfig& c, const NumericsCase& x);

std::vector<Property> numerics_properties(const SuiteConfig& c);

}  // namespace afsmc::properties
