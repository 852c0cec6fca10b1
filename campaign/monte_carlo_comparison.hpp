#pragma once
// Section 5's comparison over the Monte Carlo campaign: every compared controller (campaign/collect.hpp:
// compared_kinds) run on the same draws (initial state, plant parameters, disturbance: the draw of run i depends
// on the seed and i only), and the controller under test's IAE against each baseline's, paired run by run.
#include <array>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "study/study.hpp"

namespace afsmc::campaign {

struct MonteCarloComparison {
  std::string baseline;
  int paired = 0;  // draws where both runs ended ok (only those are compared)
  int failed = 0;  // draws where either did not
  // Per joint, IAE over the paired runs: the means, the mean difference (under test − baseline) and the half
  // width of its 95 % confidence interval (1.96 s/√n, normal approximation; NaN for n < 2).
  std::array<double, 3> mean_under_test{}, mean_baseline{}, mean_difference{}, half_width{};
  std::array<int, 3> wins{};  // paired runs where the controller under test's IAE is the lower
};

// One entry per baseline, in compared_kinds order; empty when the campaign has no runs.
std::vector<MonteCarloComparison> compare_over_monte_carlo(const study::Study& s, const model::Model<double>& plant);

}  // namespace afsmc::campaign
