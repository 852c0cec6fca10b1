#pragma once
// The Pareto front of settling time against peak torque, per joint, over a search's evaluations: the
// evaluations whose runs all ended ok and in which the joint settled in every scenario, not dominated in
// (peak torque / actuator limit, settling time), both minimised.
#include <array>
#include <vector>

#include "tuning/evaluate.hpp"

namespace afsmc::tuning {

struct ParetoPoint {
  int evaluation = 0;       // index into the search's evaluations
  double torque_ratio = 0;  // peak |τ_j| / limit_j over the scenarios
  double settling = 0;      // the joint's largest settling time over the scenarios [s]
};

// Per joint, sorted by torque_ratio (settling strictly decreasing along the front).
std::array<std::vector<ParetoPoint>, 3> pareto_fronts(const std::vector<Evaluation>& evaluations,
                                                      const Vec3<double>& limit);

}  // namespace afsmc::tuning
