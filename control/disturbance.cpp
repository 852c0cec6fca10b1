#include "control/disturbance.hpp"

#include <cmath>

#include "common/rng.hpp"

namespace afsmc::control {

Disturbance::Disturbance(const DisturbanceConfig& c) : c_(c) {
  if (c.kind != DisturbanceKind::Noise) return;
  for (int i = 0; i < 3; ++i) {
    noise_[i] = random_sinusoids(c.seed, i, c.components, c.bandwidth, std::abs(c.amplitude[i]));
    noise_sum_[i] = SumOfSines(noise_[i]);
  }
}

Vec3<double> Disturbance::at(double t, const Vec3<double>& /*q*/, const Vec3<double>& /*qd*/) const {
  Vec3<double> f = Vec3<double>::Zero();
  switch (c_.kind) {
    case DisturbanceKind::None: break;
    case DisturbanceKind::Constant: f = c_.amplitude; break;
    case DisturbanceKind::Sinusoidal:
      for (int i = 0; i < 3; ++i) f[i] = c_.amplitude[i] * std::sin(kTwoPi * c_.frequency[i] * t);
      break;
    case DisturbanceKind::Noise:
      for (int i = 0; i < 3; ++i) f[i] = noise_sum_[i].at(t);
      break;
    case DisturbanceKind::Step:
      if (t >= c_.step_time) f = c_.amplitude;
      break;
  }
  return f;
}

Vec3<double> Disturbance::bound() const {
  if (c_.kind == DisturbanceKind::None) return Vec3<double>::Zero();
  return c_.amplitude.cwiseAbs();
}

Vec3<double> disturbance(const DisturbanceConfig& c, double t, const Vec3<double>& q, const Vec3<double>& qd) {
  return Disturbance(c).at(t, q, qd);
}
Vec3<double> disturbance_bound(const DisturbanceConfig& c) { return Disturbance(c).bound(); }

}  // namespace afsmc::control
