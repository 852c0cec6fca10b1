#pragma once
// Desired trajectories q_d(t), q̇_d(t), q̈_d(t), all with analytic derivatives (exact, no differencing).
//
//   constant    q_d = target (Section 4: [π/3, π/2, π]); q̇_d = q̈_d = 0.
//   quintic     start → target in `duration` T: q_d = start + (target − start)·σ(t/T),
//               σ(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (zero velocity and acceleration at both ends); holds start
//               for t < 0 and target for t > T.
//   sinusoidal  q_d = target + A∘sin(2πf t) (about the target).
//   uncertain   Our definition of the paper's unspecified "uncertain desired trajectory": the sinusoidal
//               path plus, per joint i, a seeded perturbation p_i(t) = Σ_k a_ik sin(2π ν_ik t + φ_ik)
//               with k = 1..components, drawn with Rng(derive_seed(seed, i)): weights u_k ~ U[0,1),
//               frequencies ν_ik ~ U[0, perturbation_bandwidth), phases φ_ik ~ U[0, 2π), amplitudes
//               a_ik = P_i u_k / Σ_k u_k, so Σ_k a_ik = P_i = perturbation_amplitude_i and |p_i| ≤ P_i.
//
// Bounds a proof can use (exact suprema over t for constant/quintic; sums of the component bounds,
// hence sound, for the sums of sinusoids):
//   |q̇_d,i| ≤ qd_bound:   quintic 15/8·|Δ_i|/T; sinusoidal A_i ω_i; uncertain A_i ω_i + Σ_k a_ik 2πν_ik
//   |q̈_d,i| ≤ qdd_bound:  quintic 10/√3·|Δ_i|/T²; sinusoidal A_i ω_i²; uncertain A_i ω_i² + Σ_k a_ik (2πν_ik)²
//   (ω_i = 2π f_i; constant: 0).
#include <numbers>
#include <vector>

#include "control/controller.hpp"
#include "control/signal_config.hpp"

namespace afsmc::control {

inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

// One sinusoid a·sin(ω t + φ) of the uncertain trajectory's perturbation.
struct Sinusoid {
  double amplitude = 0.0;
  double omega = 0.0;  // [rad/s]
  double phase = 0.0;
};

// The trajectory with its random components drawn once (cheap to evaluate in a simulation loop).
class Trajectory {
 public:
  explicit Trajectory(const TrajectoryConfig& c);
  Reference<double> at(double t) const;
  double qd_bound(int joint) const;
  double qdd_bound(int joint) const;
  const std::vector<Sinusoid>& perturbation(int joint) const { return perturbation_[joint]; }

 private:
  TrajectoryConfig c_;
  std::vector<Sinusoid> perturbation_[3];  // empty unless kind == Uncertain
};

Reference<double> desired(const TrajectoryConfig& c, double t);
double qd_bound(const TrajectoryConfig& c, int joint);
double qdd_bound(const TrajectoryConfig& c, int joint);

}  // namespace afsmc::control
