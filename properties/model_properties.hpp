#pragma once
// Model layer: the structural identities of eq. (1) at random states of the configured plant variant
// (with random parameter deviations within the region's), through model/structural_checks.hpp on a
// one-point sample set, so the property and `afsmc model` judge with the same code and tolerances.
#include <vector>

#include "properties/property.hpp"
#include "properties/suite_config.hpp"

namespace afsmc::properties {

rc::Gen<ModelCase> model_case(const SuiteConfig& c);

Observation eval_model_symmetry(const SuiteConfig& c, const ModelCase& x);
Observation eval_model_positive_definite(const SuiteConfig& c, const ModelCase& x);
// (Ṁ − 2C) + (Ṁ − 2C)ᵀ = 0 where the variant defines C. The printed eq. (2) gives the velocity terms h, not
// C; there the checkable consequence q̇ᵀ(Ṁ − 2C)q̇ = q̇ᵀṀq̇ − 2q̇ᵀh = 0 is tested instead.
Observation eval_model_skew_symmetry(const SuiteConfig& c, const ModelCase& x);
Observation eval_model_christoffel(const SuiteConfig& c, const ModelCase& x);
Observation eval_model_energy_balance(const SuiteConfig& c, const ModelCase& x);
Observation eval_model_round_trip(const SuiteConfig& c, const ModelCase& x);

std::vector<Property> model_properties(const SuiteConfig& c);

}  // namespace afsmc::properties
