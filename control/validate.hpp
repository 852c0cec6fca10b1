#pragma once
// Range checks of the controller, trajectory and disturbance configurations. Each throws InputError
// naming the key path under `path` (e.g. "controller.switching.phi[1]") and the reason; the parser
// (study/) calls them after reading a file, and so does any code handed a hand-built configuration.
#include <optional>
#include <string>

#include "control/controller_config.hpp"
#include "control/signal_config.hpp"

namespace afsmc::control {

void validate(const FuzzyConfig& c, const std::string& path = "controller.fuzzy");
void validate(const SwitchingConfig& c, const std::string& path = "controller.switching");
void validate(const ControllerConfig& c, const std::string& path = "controller");
void validate(const TrajectoryConfig& c, const std::string& path = "trajectory");
void validate(const DisturbanceConfig& c, const std::string& path = "disturbance");

// The controller configuration of `kind` with every other setting of `base` (the comparison baselines).
ControllerConfig with_kind(const ControllerConfig& base, ControllerKind kind);
// Why a registered baseline cannot run with the settings of `c` (its validate()'s error), or nullopt.
std::optional<std::string> baseline_refused(const ControllerConfig& c, ControllerKind kind);

}  // namespace afsmc::control
