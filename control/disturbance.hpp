#pragma once
// External disturbances f_ext(t, q, q̇) of eq. (1), each with the stated bound |f_ext,i| ≤ amplitude_i
// (disturbance_bound), for every t, q, q̇. All kinds are deterministic in t (same seed, same f).
//
//   none        0
//   constant    amplitude
//   sinusoidal  amplitude∘sin(2π frequency t)
//   noise       band-limited noise: per joint i, f_i = Σ_k c_ik sin(2π ν_ik t + φ_ik), k = 1..components,
//               the terms of random_sines(seed, i, components, bandwidth, amplitude_i) (trajectory.hpp):
//               Σ_k c_ik = amplitude_i bounds |f_i|. No frequency above `bandwidth`.
//   step        amplitude for t ≥ step_time, 0 before.
// None depends on q or q̇ today; the signature admits state-dependent kinds later.
#include <vector>

#include "control/signal_config.hpp"
#include "control/sum_of_sines.hpp"
#include "control/trajectory.hpp"

namespace afsmc::control {

// The disturbance with its random components drawn once.
class Disturbance {
 public:
  explicit Disturbance(const DisturbanceConfig& c);
  Vec3<double> at(double t, const Vec3<double>& q, const Vec3<double>& qd) const;
  // The same signal in exact arithmetic on any scalar T of time (Interval, Taylor series in t: the enclosures
  // of a run, enclose/): libm-free, term by term, so it differs from at() by at most the sines' error (at()
  // takes SLEEF's 3.5-ulp sines for the noise, control/sum_of_sines.hpp). Not for kind "step", which jumps
  // in t (smooth_in_time() is false; callers use bound()).
  template <class T>
  Vec3<T> signal(const T& t) const;
  bool smooth_in_time() const { return c_.kind != DisturbanceKind::Step; }
  Vec3<double> bound() const;
  const std::vector<Sinusoid>& components(int joint) const { return noise_[joint]; }

 private:
  DisturbanceConfig c_;
  std::vector<Sinusoid> noise_[3];  // empty unless kind == Noise
  SumOfSines noise_sum_[3];         // the same terms, evaluated
};

template <class T>
Vec3<T> Disturbance::signal(const T& t) const {
  using std::sin;
  Vec3<T> f = Vec3<T>::Constant(T(0.0));
  switch (c_.kind) {
    case DisturbanceKind::None:
    case DisturbanceKind::Step: break;  // Step: not smooth in t (smooth_in_time)
    case DisturbanceKind::Constant:
      for (int i = 0; i < 3; ++i) f[i] = T(c_.amplitude[i]);
      break;
    case DisturbanceKind::Sinusoidal:
      for (int i = 0; i < 3; ++i) f[i] = T(c_.amplitude[i] * sin(T(kTwoPi * c_.frequency[i] * t)));
      break;
    case DisturbanceKind::Noise:
      for (int i = 0; i < 3; ++i)
        for (const Sinusoid& s : noise_[i]) f[i] += T(s.amplitude * sin(T(s.omega * t + s.phase)));
      break;
  }
  return f;
}

Vec3<double> disturbance(const DisturbanceConfig& c, double t, const Vec3<double>& q, const Vec3<double>& qd);
// Componentwise sup over t, q, q̇ of |f_ext,i| (attained for constant, step and sinusoidal; an upper bound
// for noise).
Vec3<double> disturbance_bound(const DisturbanceConfig& c);

}  // namespace afsmc::control
