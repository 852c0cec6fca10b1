#pragma once
// Data only: how a closed loop is simulated, and the scenarios of a study.
#include <cstdint>
#include <string>
#include <vector>

#include "control/controller_config.hpp"
#include "control/signal_config.hpp"

namespace afsmc::sim {

enum class Mode { SampledData, Continuous };
// CVODE (BDF, error control) or classical RK4 at a fixed step Ts / rk4_substeps (no error control;
// sampled-data at one step per sample it is 8-10x cheaper than CVODE and exact to 2e-11 on the constant
// scenario, because the held-torque dynamics are smooth over a sample: simulation/README.md). The study's
// default is RK4 (study/default_study.cpp, configs/default.toml); this struct's stays CVODE, the integrator
// with error control, for code that builds a loop by hand (tests, benchmarks, P.numerics' cross-check).
enum class Method { Cvode, Rk4 };

struct IntegratorConfig {
  Method method = Method::Cvode;
  int rk4_substeps = 1;  // RK4 steps per sample interval (method = rk4)
  Mode mode = Mode::SampledData;
  double sample_time = 1e-3;  // Ts of the digital controller [s] (sampled-data; also the output grid)
  double rtol = 1e-8;
  double atol = 1e-10;
  double max_step = 0.0;          // CVODE hmax; 0 = no limit
  long max_steps = 100000;        // CVODE mxstep per output interval
  double divergence_bound = 1e3;  // |q_i| or |q̇_i| beyond this ends the run as diverged
};

// A named closed-loop experiment: plant, reference, disturbance, initial state and duration.
struct Scenario {
  std::string name = "constant";
  std::string description;
  double duration = 5.0;              // [s]
  Vec3<double> q0{0.01, 0.01, 0.01};  // Section 4 initial state
  Vec3<double> qd0{0.0, 0.0, 0.0};
  control::TrajectoryConfig trajectory;
  control::DisturbanceConfig disturbance;
};

// Seeded random perturbations around a scenario; run i uses derive_seed(seed, i).
struct MonteCarloConfig {
  std::string scenario = "constant";  // the named Scenario of the study whose runs are perturbed
  int runs = 64;
  std::uint64_t seed = 7;
  Vec3<double> q0_spread{0.1, 0.1, 0.1};  // uniform ± about the scenario's q0
  double parameter_deviation = 0.2;       // plant masses and inertia uniform in ×(1 ± this)
  bool random_disturbance = true;         // noise disturbance with the scenario's amplitude
  int threads = 0;                        // 0 = hardware concurrency
};

}  // namespace afsmc::sim
