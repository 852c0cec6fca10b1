#pragma once
// What the property suite runs against: the plant, the controller under test (with its own nominal
// model), the region every generator is bounded by, and the simulation settings of the closed-loop and
// numerics layers. Independent of study/ except for the one conversion suite_config(Study).
#include "control/controller_config.hpp"
#include "model/model.hpp"
#include "model/structural_checks.hpp"
#include "proofs/region.hpp"
#include "simulation/simulation_config.hpp"

namespace afsmc::study {
struct Study;
}

namespace afsmc::properties {

struct SuiteConfig {
  model::Model<double> plant{model::Variant::Lagrangian, model::Parameters<double>{}};
  control::ControllerConfig controller;
  proofs::Region region;
  // q̈ and τ bounds of the model properties (round trip, energy balance); q and q̇ come from `region`.
  model::StateBox box;
  // The disturbance bound of the law and closed-loop properties: componentwise the larger of
  // region.fext_max and every scenario's stated disturbance bound (the region's default 0 would make
  // "the effect of a disturbance within its bound" vacuous).
  Vec3<double> fext_max = Vec3<double>::Zero();
  sim::IntegratorConfig integrator;
  // How the closed-loop properties (P.loop.*) simulate: suite_config() makes it the study's integrator
  // with RK4 at one step per sample when the study runs sampled-data on CVODE. The torque is held over a
  // sample, so the dynamics there are smooth and RK4 at h = Ts is within 4e-11 of a converged reference
  // (simulation/README.md), against CVODE's 1e-5 at rtol 1e-8, at a tenth of the cost. A step disturbance
  // inside an RK4 step is a jump in the right-hand side: loop_of then takes kStepSubsteps steps per sample
  // (loop_properties.cpp). Continuous mode keeps the study's integrator (RK4's order collapses on the kinks
  // of sat() there). P.numerics checks CVODE against RK4 whatever this is.
  sim::IntegratorConfig loop_integrator;
  double horizon = 1.0;           // closed-loop horizon [s]: short, so the suite stays fast
  double numerics_horizon = 0.5;  // longest random horizon of the CVODE-vs-RK4 comparison [s]
  int rk4_substeps = 10;          // RK4 reference steps per sample interval (h = 1e-4 s at Ts = 1 ms)
  // Agreement asked of CVODE against RK4: max |Δq|, |Δq̇| relative to max(1, |x|). suite_config() sets it to
  // 1e4·rtol, the agreement the simulation states for itself (tests/test_simulation_closed_loop.cpp: < 1e-4 at rtol
  // 1e-8, < 1e-6 at rtol 1e-10, on 1 s). CVODE controls the local error only and the sampled-data loop
  // restarts it at every sample, so its global error grows with the restarts (measured on a default loop:
  // 4e-7 after 0.1 s, 1.7e-6 after 0.6 s, 2.4e-5 after 1 s at rtol 1e-8, scaling with rtol; RK4 at h = 1e-4
  // is converged to 1e-13 there).
  double rk4_tolerance = 1e-4;
};

// The suite configuration of a study: plant, controller, region and integrator as configured; fext_max as
// documented above; the horizons at their defaults.
SuiteConfig suite_config(const study::Study& s);

// One line describing what the generators cover.
std::string describe(const SuiteConfig& c);

}  // namespace afsmc::properties
