#pragma once
// The fuzzy λ tuner's configuration with Gaussian memberships (smooth in e and ė), for the fuzzy tests.
#include "control/fuzzy_tuner.hpp"

namespace afsmc::test {

inline control::FuzzyConfig gaussian_fuzzy() {
  control::FuzzyConfig c;
  c.membership = control::Membership::Gaussian;
  return c;
}

}  // namespace afsmc::test
