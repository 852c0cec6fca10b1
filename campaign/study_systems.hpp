#pragma once
// A study's inputs to the proofs and certificates: the proof system (plant, controller, region, proof
// settings) and what the trajectory certificates take beyond it (the controller's sample time, whether it
// holds τ at all: R.sampled). Here, above study/ (data only) and proofs/, certify/ (which do not read studies).
#include "certify/reaching.hpp"
#include "proofs/closed_loop.hpp"
#include "study/study.hpp"

namespace afsmc::campaign {

inline proofs::ProofSystem proof_system(const study::Study& s) {
  return proofs::ProofSystem{model::Model<double>(s.plant.variant, s.plant.params), s.controller, s.region, s.proof};
}

inline certify::TrajectoryOptions trajectory_options(const study::Study& s) {
  certify::TrajectoryOptions o;
  o.sample_time = s.integrator.sample_time;
  o.continuous = s.integrator.mode == sim::Mode::Continuous;
  return o;
}

}  // namespace afsmc::campaign
