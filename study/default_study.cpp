// The built-in default study. It must equal configs/default.toml key for key
// (tests/test_study_default.cpp): change both together.
#include "study/load.hpp"

namespace afsmc::study {

namespace {

// Section 4, Figures 3-4: from q0 = [0.01, 0.01, 0.01], q̇0 = 0 to the constant target [π/3, π/2, π].
sim::Scenario constant_scenario() {
  sim::Scenario s;
  s.name = "constant";
  s.description =
      "Section 4, Figures 3-4: constant target [pi/3, pi/2, pi] from q0 = [0.01, 0.01, 0.01], "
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
  s.description =
      "Section 4, Figures 5-6: uncertain desired trajectory (seeded perturbation of a sinusoid about "
      "the Section 4 target) with band-limited noise disturbance";
  s.trajectory.kind = control::TrajectoryKind::Uncertain;
  s.disturbance.kind = control::DisturbanceKind::Noise;
  s.disturbance.seed = 2;  // not the trajectory's seed: both draw with derive_seed(seed, joint)
  return s;
}

// The region where the searches find no counterexample for the default K (proofs/README.md; certified only
// where the report says so): the Section 4 target ± 0.5 in q, errors
// |e| ≤ 0.02, |ė| ≤ 0.2, slow motion, no disturbance (the paper's nominal argument). Measured: e_max 0.05
// makes O10.adequacy FAIL, so does ė_max 0.5 with q̇_max 1 (configs/workspace.toml: the whole workspace).
proofs::Region section4_neighbourhood() {
  proofs::Region r;
  const Vec3<double> target(1.0471975511965976, 1.5707963267948966, 3.141592653589793);
  r.q_lo = target - Vec3<double>::Constant(0.5);
  r.q_hi = target + Vec3<double>::Constant(0.5);
  r.qd_max = Vec3<double>::Constant(0.5);
  r.e_max = Vec3<double>::Constant(0.02);
  r.ed_max = Vec3<double>::Constant(0.2);
  r.qdd_des_max = Vec3<double>::Constant(0.5);
  return r;
}

}  // namespace

Study default_study() {
  Study s;  // every other field: the documented defaults of the component structs
  s.name = "default";
  s.description =
      "Default study: Table 1 plant on the consistent (lagrangian) model, AFSMC with the derived law, "
      "sat switching and the Figure 2 rule table; the two scenarios of Section 4.";
  s.scenarios = {constant_scenario(), uncertain_scenario()};
  // Smooth memberships: the paper gives no shapes, and the kinks of triangular sets leave the Ipopt searches
  // of O9/O10 INCONCLUSIVE (configs/workspace.toml keeps them).
  s.controller.fuzzy.membership = control::Membership::Gaussian;
  s.controller.switching.K = {30.0, 300.0, 200.0};  // configs/default.toml says why
  // RK4 at one step per sample: exact to 2e-11 in q on the constant scenario (the held-torque dynamics are
  // smooth over a sample) at an eighth of the CPU time of CVODE, whose restart at every sample costs more
  // than the integration (simulation/README.md). CVODE stays the cross-check (P.numerics).
  s.integrator.method = sim::Method::Rk4;
  s.region = section4_neighbourhood();
  s.proof.starts = 2;
  s.proof.tolerance = 1e-6;
  // Every certificate: the default K achieves all eleven on this region (configs/default.toml).
  s.gate.require_certified = {"C.O5.lambda_min", "C.O5.mu",        "C.O9.beta1",     "C.O9.beta2",
                              "C.O9.bound",      "C.O10.adequacy", "C.O10.decrease", "R.reaching",
                              "R.invariant",     "R.settling",     "R.sampled"};
  s.certify.constant_slack = 0.01;  // (9) has no margin at e = 0 with the exact suprema (configs/default.toml)
  return s;
}

}  // namespace afsmc::study
