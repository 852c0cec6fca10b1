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
#include <cstdint>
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

// `components` sinusoids of joint `joint` drawn from `seed` (amplitude U[0, 1), ω = 2π U[0, bandwidth),
// φ U[0, 2π), in that order), scaled so that their amplitudes sum to `amplitude`: the random sums of the
// uncertain trajectory and of the noise disturbance.
std::vector<Sinusoid> random_sinusoids(std::uint64_t seed, int joint, int components, double bandwidth,
                                       double amplitude);

// The trajectory with its random components drawn once (cheap to evaluate in a simulation loop).
class Trajectory {
 public:
  explicit Trajectory(const TrajectoryConfig& c);
  // The reference at t on any scalar T (double for the simulator, Interval for the enclosures of a run,
  // enclose/): one expression for every T, so the double bits are those of the plain formulas.
  template <class T = double>
  Reference<T> at(double t) const;
  double qd_bound(int joint) const;
  double qdd_bound(int joint) const;
  const std::vector<Sinusoid>& perturbation(int joint) const { return perturbation_[joint]; }

 private:
  TrajectoryConfig c_;
  std::vector<Sinusoid> perturbation_[3];  // empty unless kind == Uncertain
};

template <class T>
Reference<T> Trajectory::at(double t) const {
  using std::cos;
  using std::sin;
  const auto lift = [](const Vec3<double>& v) { return Vec3<T>(v.unaryExpr([](double x) { return T(x); })); };
  Reference<T> r;
  switch (c_.kind) {
    case TrajectoryKind::Constant: r.q = lift(c_.target); break;
    case TrajectoryKind::Quintic: {
      const double T_ = c_.duration;
      const T tau = sclamp(T(T(t) / T_), 0.0, 1.0);
      const bool moving = t > 0 && t < T_;
      const T sigma = T(tau * tau * tau * T(10.0 + tau * T(-15.0 + 6.0 * tau)));
      const T dsigma = moving ? T(30.0 * tau * tau * T(1.0 - tau) * T(1.0 - tau) / T_) : T(0.0);
      const T ddsigma = moving ? T(60.0 * tau * T(1.0 - tau) * T(1.0 - 2.0 * tau) / (T_ * T_)) : T(0.0);
      const Vec3<T> delta = lift(c_.target - c_.start);
      r.q = lift(c_.start) + sigma * delta;
      r.qd = dsigma * delta;
      r.qdd = ddsigma * delta;
      break;
    }
    case TrajectoryKind::Sinusoidal:
    case TrajectoryKind::Uncertain:
      for (int i = 0; i < 3; ++i) {
        const double w = kTwoPi * c_.frequency[i], a = c_.amplitude[i];
        const T wt = T(w * T(t));
        r.q[i] = T(c_.target[i] + a * sin(wt));
        r.qd[i] = T(a * w * cos(wt));
        r.qdd[i] = T(-a * w * w * sin(wt));
        for (const Sinusoid& s : perturbation_[i]) {
          const T arg = T(s.omega * T(t) + s.phase);
          r.q[i] += T(s.amplitude * sin(arg));
          r.qd[i] += T(s.amplitude * s.omega * cos(arg));
          r.qdd[i] -= T(s.amplitude * s.omega * s.omega * sin(arg));
        }
      }
      break;
  }
  return r;
}

Reference<double> desired(const TrajectoryConfig& c, double t);
double qd_bound(const TrajectoryConfig& c, int joint);
double qdd_bound(const TrajectoryConfig& c, int joint);

}  // namespace afsmc::control
