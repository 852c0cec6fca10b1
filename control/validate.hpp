#pragma once
// Range checks of the controller, trajectory and disturbance configurations. Each throws InputError
// naming the key path under `path` (e.g. "controller.switching.phi[1]") and the reason; the parser
// (study/) calls them after reading a file, and so does any code handed a hand-built configuration.
#include <string>

#include "control/controller_config.hpp"
#include "control/signal_config.hpp"

namespace afsmc::control {

void validate(const FuzzyConfig& c, const std::string& path = "controller.fuzzy");
void validate(const SwitchingConfig& c, const std::string& path = "controller.switching");
void validate(const ControllerConfig& c, const std::string& path = "controller");
void validate(const TrajectoryConfig& c, const std::string& path = "trajectory");
void validate(const DisturbanceConfig& c, const std::string& path = "disturbance");

}  // namespace afsmc::control
