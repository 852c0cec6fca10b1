#pragma once
// Data only: the [tuning] table of a study. Which of the parameters the paper leaves unstated `afsmc tune`
// varies, over which ranges, with which actuator limit and budget. Here, not in tuning/: the search reads
// whole studies (tuning/ includes study/), so its table lives with the study's data; the search is
// tuning/search.hpp.
#include <cstdint>
#include <string>
#include <vector>

#include "common/scalar.hpp"

namespace afsmc::tuning {

// The names `[tuning] vary` accepts (tuning/parameter_space.hpp says what each sets).
inline const std::vector<std::string>& parameter_names() {
  static const std::vector<std::string> names{
      "K", "phi", "lambda_scale", "e_universe", "ed_universe", "gaussian_width", "sample_time", "omega", "zeta"};
  return names;
}

struct TuningConfig {
  std::uint64_t seed = 1;
  int evaluations = 160;     // budget per controller (AFSMC, SMC, CTC): closed-loop evaluations of every scenario
  int latin_hypercube = 48;  // of which the seeded Latin hypercube takes this many; the pattern search the rest
  int sweep_points = 9;      // one-at-a-time sensitivity: points per parameter across its range
  Vec3<double> torque_limit{5000.0, 5000.0, 5000.0};  // actuator limit per joint [N·m, N, N] of every controller
  // The parameters varied (names of parameter_space.hpp); the others stay at the study's values.
  std::vector<std::string> vary{"K",     "phi", "lambda_scale", "e_universe", "ed_universe", "gaussian_width",
                                "omega", "zeta"};
  // Ranges [min, max] (all > 0; searched on a log scale; min = max fixes a parameter).
  Vec3<double> K_min{1.0, 1.0, 1.0}, K_max{10000.0, 10000.0, 10000.0};  // switching gains [N·m, N, N]
  Vec3<double> phi_min{0.005, 0.005, 0.005}, phi_max{5.0, 5.0, 5.0};    // boundary layers [rad/s, m/s, m/s]
  double lambda_scale_min = 0.25, lambda_scale_max = 8.0;               // × the singletons (AFSMC), × λ (SMC)
  Vec3<double> e_universe_min{0.1, 0.1, 0.1}, e_universe_max{10.0, 10.0, 10.0};    // [rad or m]
  Vec3<double> ed_universe_min{0.2, 0.2, 0.2}, ed_universe_max{20.0, 20.0, 20.0};  // [rad/s or m/s]
  double gaussian_width_min = 0.1, gaussian_width_max = 1.0;                       // σ on the normalised axis
  double sample_time_min = 5e-4, sample_time_max = 2e-3;                           // Ts [s]
  Vec3<double> omega_min{1.0, 1.0, 1.0}, omega_max{100.0, 100.0, 100.0};           // CTC: kp = ω², kd = 2ζω [rad/s]
  Vec3<double> zeta_min{0.5, 0.5, 0.5}, zeta_max{3.0, 3.0, 3.0};                   // CTC damping ratio
};

}  // namespace afsmc::tuning
