#pragma once
// Data only: desired trajectories and external disturbances (behaviour in trajectory.hpp and
// disturbance.hpp). The paper names a constant target and an "uncertain desired trajectory" with
// disturbances, without defining either; these are our definitions, documented in README.
#include <cstdint>

#include "common/scalar.hpp"

namespace afsmc::control {

enum class TrajectoryKind { Constant, Quintic, Sinusoidal, Uncertain };

struct TrajectoryConfig {
  TrajectoryKind kind = TrajectoryKind::Constant;
  Vec3<double> target{1.0471975511965976, 1.5707963267948966, 3.141592653589793};  // Section 4: [π/3, π/2, π]
  Vec3<double> start{0.01, 0.01, 0.01};   // quintic: from here to `target` in `duration`
  double duration = 1.0;                  // quintic travel time [s]
  Vec3<double> amplitude{0.2, 0.1, 0.1};  // sinusoidal / uncertain: about `target`
  Vec3<double> frequency{0.5, 0.5, 0.5};  // [Hz]
  // Uncertain: the sinusoidal path plus a seeded sum of `components` random sinusoids of frequency
  // ≤ perturbation_bandwidth whose amplitudes SUM to perturbation_amplitude (so the perturbation is
  // bounded by it); smooth, so q̇_d, q̈_d exist (definition in trajectory.hpp).
  Vec3<double> perturbation_amplitude{0.05, 0.03, 0.03};
  double perturbation_bandwidth = 2.0;  // [Hz]
  int components = 5;
  std::uint64_t seed = 1;
};

enum class DisturbanceKind { None, Constant, Sinusoidal, Noise, Step };

struct DisturbanceConfig {
  DisturbanceKind kind = DisturbanceKind::None;
  Vec3<double> amplitude{5.0, 10.0, 5.0};  // [N·m or N]; the stated bound |f_ext,i| ≤ amplitude_i holds for every kind
  Vec3<double> frequency{1.0, 1.0, 1.0};  // sinusoidal [Hz]
  double bandwidth = 5.0;                 // noise: band limit [Hz]
  int components = 16;                    // noise: number of random-phase sinusoids summed
  double step_time = 1.0;                 // step: switch-on time [s]
  std::uint64_t seed = 1;
};

}  // namespace afsmc::control
