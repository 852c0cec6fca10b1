#pragma once
// A whole study: everything one TOML file describes (plant, controller with its nominal model, integrator,
// named scenarios, Monte Carlo, the proof region and settings, the property suite). Data only; reading,
// writing and checking live in study/load.hpp. The built-in default is default_study() and equals
// configs/default.toml (tests/test_study_default.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "certify/certify_config.hpp"
#include "control/controller_config.hpp"
#include "model/model.hpp"
#include "model/parameters.hpp"
#include "proofs/region.hpp"
#include "simulation/simulation_config.hpp"

namespace afsmc::study {

// The manipulator that is simulated and checked (the controller's nominal model is separate:
// ControllerConfig::nominal_variant / nominal).
struct PlantConfig {
  model::Variant variant = model::Variant::Lagrangian;  // the consistent model; "printed" = eq. (2) verbatim
  model::Parameters<double> params;                     // Table 1 and the text under eq. (2)
};

// The rapidcheck property suite (issue 6): how many cases per property and the base seed.
struct PropertyConfig {
  int cases = 100;
  std::uint64_t seed = 42;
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
};

// Equal when every configured value is equal, compared through the canonical serialisation to_toml(),
// which writes every field exactly (shortest round-trip decimal for doubles).
bool operator==(const Study& a, const Study& b);

}  // namespace afsmc::study
