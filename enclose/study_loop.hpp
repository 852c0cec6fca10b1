#pragma once
// The closed loop a study defines for one scenario, as the enclosures take it.
#include "enclose/sampled_enclosure.hpp"
#include "study/study.hpp"

namespace afsmc::enclose {

inline LoopSpec loop_spec(const study::Study& s, const sim::Scenario& scenario) {
  LoopSpec loop;
  loop.plant = model::Model<double>(s.plant.variant, s.plant.params);
  loop.controller = s.controller;
  loop.scenario = scenario;
  loop.sample_time = s.integrator.sample_time;
  loop.torque_limit = s.plant.torque_limit;
  return loop;
}

}  // namespace afsmc::enclose
