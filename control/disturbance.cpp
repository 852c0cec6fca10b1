#include "control/disturbance.hpp"

#include <cmath>

#include "common/rng.hpp"

namespace afsmc::control {

Disturbance::Disturbance(const DisturbanceConfig& c) : c_(c) {
  if (c.kind != DisturbanceKind::Noise) return;
  for (int i = 0; i < 3; ++i) {
    Rng rng(derive_seed(c.seed, static_cast<std::uint64_t>(i)));
    double total = 0.0;
    for (int k = 0; k < c.components; ++k) {
      Sinusoid s;
      s.amplitude = rng.uniform();
      s.omega = kTwoPi * rng.uniform(0.0, c.bandwidth);
      s.phase = rng.uniform(0.0, kTwoPi);
      total += s.amplitude;
      noise_[i].push_back(s);
    }
    for (Sinusoid& s : noise_[i]) s.amplitude = total > 0 ? std::abs(c.amplitude[i]) * s.amplitude / total : 0.0;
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
