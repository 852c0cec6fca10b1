#pragma once
// A whole study: everything one TOML file describes (plant, controller with its nominal model, integrator,
// named scenarios, Monte Carlo, the proof region and settings, the property suite). Data only; reading,
// writing and checking live in study/load.hpp. The built-in default is default_study() and equals
// configs/default.toml (tests/test_study_default.cpp).
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "certify/certify_config.hpp"
#include "control/controller_config.hpp"
#include "model/model.hpp"
#include "model/parameters.hpp"
#include "proofs/region.hpp"
#include "simulation/simulation_config.hpp"
#include "study/tuning_config.hpp"

namespace afsmc::study {

// The manipulator that is simulated and checked (the controller's nominal model is separate:
// ControllerConfig::nominal_variant / nominal).
struct PlantConfig {
  model::Variant variant = model::Variant::Lagrangian;  // the consistent model; "printed" = eq. (2) verbatim
  model::Parameters<double> params;                     // Table 1 and the text under eq. (2)
  // Actuator limits |tau_i| <= torque_limit_i [N·m, N, N], applied to every controller's torque in the
  // simulations (not in the proofs, which assume no saturation); +inf = none (the paper states none).
  Vec3<double> torque_limit = Vec3<double>::Constant(std::numeric_limits<double>::infinity());
};

// The rapidcheck property suite: how many cases per property and the base seed.
struct PropertyConfig {
  int cases = 100;
  std::uint64_t seed = 42;
};

// What a scenario run of the controller under test must deliver, per joint [joint 1, joint 2, joint 3]:
// fixed numbers of the study, never derived from the controller's own K, phi or lambda, so that a change
// of the controller cannot loosen what it is judged against. inf: not required.
struct Requirement {
  Vec3<double> final_error = Vec3<double>::Constant(1e-3);   // mean |e_i| over the last 10 % of the run [rad, m, m]
  Vec3<double> settling_time = Vec3<double>::Constant(3.0);  // 2 % settling [s]; constant targets only
  Vec3<double> overshoot = Vec3<double>::Constant(1.0);      // travel past the target [% of the step]; constant
                                                             // targets only
  Vec3<double> peak_torque = Vec3<double>(2700.0, 2000.0, 700.0);  // max |tau_i| [N·m, N, N]
};

// A scenario whose requirement differs from the study's: its keys start from [requirements].
struct ScenarioRequirement {
  std::string scenario;  // names one of Study::scenarios
  Requirement limits;
};

// [requirements]: one Requirement for every scenario, and the scenarios where it differs.
struct RequirementsConfig {
  Requirement all;
  std::vector<ScenarioRequirement> scenarios;
};

// What the gate requires beyond the scenario requirements.
struct GateConfig {
  // Certificates (certify/certify.hpp ids) the full gate requires to be PASS with strength certified;
  // `gate --quick` does not run certificates and says so. Empty: none required.
  std::vector<std::string> require_certified;
};

struct Study {
  std::string name = "default";
  std::string description;  // free text, shown in reports
  PlantConfig plant;
  control::ControllerConfig controller;
  sim::IntegratorConfig integrator;
  std::vector<sim::Scenario> scenarios;  // unique names; default_study() has "constant" and "uncertain"
  sim::MonteCarloConfig monte_carlo;     // monte_carlo.scenario names one of `scenarios`
  proofs::Region region;
  proofs::ProofConfig proof;
  certify::CertifyConfig certify;  // budget of the certified enclosures (afsmc prove)
  PropertyConfig properties;
  RequirementsConfig requirements;
  GateConfig gate;
  tuning::TuningConfig tuning;  // `afsmc tune`: the search over the parameters the paper leaves unstated
};

// Equal when every configured value is equal, compared through the canonical serialisation to_toml(),
// which writes every field exactly (shortest round-trip decimal for doubles).
bool operator==(const Study& a, const Study& b);

}  // namespace afsmc::study
