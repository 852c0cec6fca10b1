#pragma once
// What part of the input space a case covers, as RC_CLASSIFY tags: rapidcheck counts the passing cases
// per class (PropertyRun::classes; printed under Catch2 by test::prop_holds). Called inside a property
// only: outside one the tags go nowhere.
#include "properties/cases.hpp"
#include "properties/suite_config.hpp"

namespace afsmc::properties {

// At rest or moving; nominal or deviated plant.
void classify_model_case(const ModelCase& x);
// Joint; e and ė inside their universes or beyond (saturated); for the step cases, at a set centre.
void classify_fuzzy_case(const control::FuzzyConfig& f, const FuzzyCase& x);
void classify_fuzzy_step_case(const control::FuzzyConfig& f, const FuzzyCase& x);
// The sign cell of s (the orthants the O10 searches split the region into), s inside or outside the
// boundary layer, with or without f_ext.
void classify_law_case(const SuiteConfig& c, const LawCase& x);
// Reference and disturbance kinds; for a controller with a sliding surface, on how many joints s(0)
// starts outside the boundary layer and on how many the reaching bound applies (η_i > 0).
void classify_loop_case(const SuiteConfig& c, const LoopCase& x);
// Reference and disturbance kinds of the integrator comparison.
void classify_numerics_case(const NumericsCase& x);

// "(+, -, 0)": the signs of the components.
std::string sign_cell(const Vec3<double>& v);

}  // namespace afsmc::properties
