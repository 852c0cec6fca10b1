#pragma once
// The space `afsmc tune` searches: the parameters the paper leaves unstated, as scalar dimensions with a
// range each, for one controller kind. Every dimension is positive and searched on a log scale: the unit
// coordinate u in [0, 1] maps to min · (max/min)^u.
//
//   name            applies to      sets
//   K               afsmc, smc      controller.switching.K (per joint)
//   phi             afsmc, smc      controller.switching.phi (per joint)
//   lambda_scale    afsmc, smc      the singletons controller.fuzzy.output (afsmc) or controller.lambda (smc),
//                                   times this (one factor: their ratios stay the study's)
//   e_universe      afsmc           controller.fuzzy.e_universe (per joint)
//   ed_universe     afsmc           controller.fuzzy.ed_universe (per joint)
//   gaussian_width  afsmc           controller.fuzzy.gaussian_width (Gaussian sets only)
//   sample_time     all             integrator.sample_time
//   omega, zeta     ctc             controller.kp = ω², controller.kd = 2ζω (per joint)
#include <string>
#include <vector>

#include "control/controller_config.hpp"
#include "study/study.hpp"

namespace afsmc::tuning {

struct Dimension {
  std::string name;       // "K.joint1", "lambda_scale", ...
  std::string parameter;  // the [tuning] name it belongs to ("K")
  int joint = -1;         // 0..2 for a per-joint parameter, -1 otherwise
  double min = 0, max = 0;
  double start = 0;  // the study's own value, clamped into [min, max]
};

struct ParameterSpace {
  control::ControllerKind kind = control::ControllerKind::Afsmc;
  std::vector<Dimension> dims;  // varied and applicable to `kind`, min < max, in the order of the table above
};

// The space for `kind` from study.tuning. A parameter in `vary` that does not apply to `kind` (or whose
// range is a single point) is not a dimension.
ParameterSpace parameter_space(const study::Study& s, control::ControllerKind kind);

double to_value(const Dimension& d, double u);  // u in [0, 1] -> [min, max], log scale
double to_unit(const Dimension& d, double value);

// The study with the controller of `space.kind` at `values` (one per dimension) and every actuator limited to
// tuning.torque_limit (and the plant's own limit where lower). Nothing else changes.
study::Study apply(const study::Study& base, const ParameterSpace& space, const std::vector<double>& values);

// The actuator limit a tuning runs under: min(plant.torque_limit, tuning.torque_limit) per joint.
Vec3<double> actuator_limit(const study::Study& s);

}  // namespace afsmc::tuning
