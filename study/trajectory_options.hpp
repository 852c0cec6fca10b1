#pragma once
// What the trajectory certificates (certify/reaching.hpp) take from a study beyond the proof system: the
// controller's sample time and whether it holds τ at all (R.sampled).
#include "certify/reaching.hpp"
#include "study/study.hpp"

namespace afsmc::study {

inline certify::TrajectoryOptions trajectory_options(const Study& s) {
  certify::TrajectoryOptions o;
  o.sample_time = s.integrator.sample_time;
  o.continuous = s.integrator.mode == sim::Mode::Continuous;
  return o;
}

}  // namespace afsmc::study
