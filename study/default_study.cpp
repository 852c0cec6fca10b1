// The built-in default study. It must equal configs/default.toml key for key
// (tests/test_study_default.cpp): change both together.
#include "study/load.hpp"

namespace afsmc::study {

namespace {

// Section 4, Figures 3-4: from q0 = [0.01, 0.01, 0.01], q̇0 = 0 to the constant target [π/3, π/2, π].
sim::Scenario constant_scenario() {
  sim::Scenario s;
  s.name = "constant";
  s.description = "Section 4, Figures 3-4: constant target [pi/3, pi/2, pi] from q0 = [0.01, 0.01, 0.01], "
                  "no disturbance";
  s.duration = 5.0;
  s.q0 = {0.01, 0.01, 0.01};
  s.qd0 = {0.0, 0.0, 0.0};
  s.trajectory.kind = control::TrajectoryKind::Constant;
  s.disturbance.kind = control::DisturbanceKind::None;
  return s;
}

// Section 4, Figures 5-6: the paper's "uncertain desired trajectory" with disturbances, which it does
// not define; ours is the seeded perturbed sinusoid of control/trajectory.hpp plus band-limited noise.
sim::Scenario uncertain_scenario() {
  sim::Scenario s = constant_scenario();
  s.name = "uncertain";
  s.description = "Section 4, Figures 5-6: uncertain desired trajectory (seeded perturbation of a sinusoid about "
                  "the Section 4 target) with band-limited noise disturbance";
  s.trajectory.kind = control::TrajectoryKind::Uncertain;
  s.disturbance.kind = control::DisturbanceKind::Noise;
  s.disturbance.seed = 2;  // not the trajectory's seed: both draw with derive_seed(seed, joint)
  return s;
}

}  // namespace

Study default_study() {
  Study s;  // every other field: the documented defaults of the component structs
  s.name = "default";
  s.description = "Default study: Table 1 plant on the consistent (lagrangian) model, AFSMC with the derived law, "
                  "sat switching and the Figure 2 rule table; the two scenarios of Section 4.";
  s.scenarios = {constant_scenario(), uncertain_scenario()};
  return s;
}

}  // namespace afsmc::study
