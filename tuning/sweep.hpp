#pragma once
// One-at-a-time sensitivity around the study's own tuning: each dimension of its controller's parameter space
// swept over tuning.sweep_points points evenly spaced on the log scale of its range, every other parameter at
// the study's value (clamped into its range), under the same actuator limit and screening as the search.
#include <vector>

#include "tuning/evaluate.hpp"
#include "tuning/parameter_space.hpp"

namespace afsmc::tuning {

struct Sweep {
  Dimension dim;
  std::vector<Evaluation> points;  // ascending value
};

struct Sensitivity {
  ParameterSpace space;
  Evaluation at_start;  // the study's own point
  std::vector<Sweep> sweeps;
  int evaluations = 0;
};

Sensitivity one_at_a_time(const study::Study& s, const Requirements& req, int threads);

}  // namespace afsmc::tuning
