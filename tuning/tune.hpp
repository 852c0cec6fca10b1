#pragma once
// What `afsmc tune` computes on a study: the search for the AFSMC and, under the same actuator limits and
// requirements, for the constant-λ SMC and the computed-torque PD (so that "better than conventional methods"
// is judged at equal torque); the one-at-a-time sensitivity around the study's tuning; and the facts that make
// a requirement impossible whatever the tuning (a holding torque above the actuator limit).
#include <optional>
#include <string>
#include <vector>

#include "tuning/pareto.hpp"
#include "tuning/search.hpp"
#include "tuning/sweep.hpp"

namespace afsmc::tuning {

struct HoldingTorque {  // constant-target scenarios without disturbance: |τ| needed to rest at the target
  std::string scenario;
  Vec3<double> torque = Vec3<double>::Zero();  // |inverse dynamics at (target, 0, 0)| [N·m, N, N]
};

struct ControllerTuning {
  control::ControllerKind kind = control::ControllerKind::Afsmc;
  SearchResult search;
  std::array<std::vector<ParetoPoint>, 3> pareto;
};

struct TuneResult {
  Requirements requirements;
  Vec3<double> limit = Vec3<double>::Zero();  // the actuator limit every controller ran under
  std::vector<HoldingTorque> holding;
  std::vector<ControllerTuning> controllers;  // afsmc, smc, ctc
  std::optional<Sensitivity> sensitivity;
  int evaluations() const;  // closed-loop evaluations in all (searches, verifications, sweeps)
};

struct TuneOptions {
  std::optional<int> budget;  // replaces tuning.evaluations (and caps latin_hypercube at it)
  int threads = 0;
  bool baselines = true;  // also search SMC and CTC
  bool sensitivity = true;
};

// Throws InputError for a study the components refuse.
TuneResult tune(const study::Study& s, const Requirements& req, const TuneOptions& o);

// The study with a controller's best verified tuning applied (controller kind, parameters, the actuator limit
// as plant.torque_limit): what the ready TOML holds. Empty when none was found.
std::optional<study::Study> tuned_study(const study::Study& s, const ControllerTuning& c);

}  // namespace afsmc::tuning
