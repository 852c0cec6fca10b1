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
#include "tuning/tuning_config.hpp"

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

// What the gate asks of each scenario run of the controller under test, beyond running to its end.
struct GateConfig {
  // The final tracking error (mean |e_i| over the last 10 % of the run) must be at most this times the
  // boundary-layer bound phi_i / lambda_min (at least 1e-3), the bound the claims table uses.
  double final_error_factor = 1.0;
  // Constant-target scenarios: every joint must settle into its 2 % band before the scenario ends.
  bool require_settling = true;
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
  GateConfig gate;
  tuning::TuningConfig tuning;  // `afsmc tune`: the search over the parameters the paper leaves unstated
};

// Equal when every configured value is equal, compared through the canonical serialisation to_toml(),
// which writes every field exactly (shortest round-trip decimal for doubles).
bool operator==(const Study& a, const Study& b);

}  // namespace afsmc::study
