#pragma once
// What one evaluation of a property on one case found (property.hpp builds them: at_most, below, ...).
#include <limits>
#include <string>

#include "properties/cases.hpp"

namespace afsmc::properties {

enum class Outcome {
  Holds,          // evaluated, the claim holds here
  Violated,       // evaluated, the claim is false here: a counterexample
  NotApplicable,  // the claim says nothing here (its precondition is false): discarded, not counted
  NotEvaluable,   // the claim could not be evaluated here (NaN, refused M, failed run): fail closed
};
const char* to_string(Outcome o);

struct Observation {
  Outcome outcome = Outcome::NotEvaluable;
  double value = std::numeric_limits<double>::quiet_NaN();  // the measured quantity (Property::worst_label)
  double limit = std::numeric_limits<double>::quiet_NaN();  // the bound it is held to in this case
  std::string detail;                                       // one line: what was measured, why it fails
  Counterexample state;                                     // the case's named parts (filled by the runner)
};

}  // namespace afsmc::properties
