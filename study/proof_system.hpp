#pragma once
// The proof system of a study: its plant, controller, region and proof settings, the input of proofs/ and
// certify/.
#include "proofs/closed_loop.hpp"
#include "study/study.hpp"

namespace afsmc::study {

inline proofs::ProofSystem proof_system(const Study& s) {
  return proofs::ProofSystem{model::Model<double>(s.plant.variant, s.plant.params), s.controller, s.region, s.proof};
}

}  // namespace afsmc::study
