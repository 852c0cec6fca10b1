#pragma once
// The proof systems of the proofs/ tests: the Lagrangian plant with its default parameters under the default
// controller with Gaussian memberships (smooth), switching as asked, over a region of the test's choosing.
#include "proofs/objectives.hpp"

namespace afsmc::test {

inline proofs::ProofSystem gaussian_system(control::Switching switching, const proofs::Region& region,
                                           const proofs::ProofConfig& config = {}) {
  control::ControllerConfig c;
  c.fuzzy.membership = control::Membership::Gaussian;
  c.switching.kind = switching;
  return proofs::ProofSystem{model::Model<double>(model::Variant::Lagrangian, model::Parameters<double>{}), c, region,
                             config};
}

}  // namespace afsmc::test
