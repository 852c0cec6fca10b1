#include "control/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "common/rng.hpp"

namespace afsmc::control {

std::vector<Sinusoid> random_sinusoids(std::uint64_t seed, int joint, int components, double bandwidth,
                                       double amplitude) {
  Rng rng(derive_seed(seed, static_cast<std::uint64_t>(joint)));
  std::vector<Sinusoid> out;
  double total = 0.0;
  for (int k = 0; k < components; ++k) {
    Sinusoid s;
    s.amplitude = rng.uniform();
    s.omega = kTwoPi * rng.uniform(0.0, bandwidth);
    s.phase = rng.uniform(0.0, kTwoPi);
    total += s.amplitude;
    out.push_back(s);
  }
  for (Sinusoid& s : out) s.amplitude = total > 0 ? amplitude * s.amplitude / total : 0.0;
  return out;
}

Trajectory::Trajectory(const TrajectoryConfig& c) : c_(c) {
  if (c.kind != TrajectoryKind::Uncertain) return;
  for (int i = 0; i < 3; ++i)
    perturbation_[i] = random_sinusoids(c.seed, i, c.components, c.perturbation_bandwidth, c.perturbation_amplitude[i]);
}

double Trajectory::qd_bound(int i) const {
  switch (c_.kind) {
    case TrajectoryKind::Constant: return 0.0;
    case TrajectoryKind::Quintic: return 15.0 / 8.0 * std::abs(c_.target[i] - c_.start[i]) / c_.duration;
    case TrajectoryKind::Sinusoidal:
    case TrajectoryKind::Uncertain: {
      double b = c_.amplitude[i] * kTwoPi * c_.frequency[i];
      for (const Sinusoid& s : perturbation_[i]) b += s.amplitude * s.omega;
      return b;
    }
  }
  return 0.0;
}

double Trajectory::qdd_bound(int i) const {
  switch (c_.kind) {
    case TrajectoryKind::Constant: return 0.0;
    case TrajectoryKind::Quintic:
      return 10.0 / std::sqrt(3.0) * std::abs(c_.target[i] - c_.start[i]) / (c_.duration * c_.duration);
    case TrajectoryKind::Sinusoidal:
    case TrajectoryKind::Uncertain: {
      const double w = kTwoPi * c_.frequency[i];
      double b = c_.amplitude[i] * w * w;
      for (const Sinusoid& s : perturbation_[i]) b += s.amplitude * s.omega * s.omega;
      return b;
    }
  }
  return 0.0;
}

Reference<double> desired(const TrajectoryConfig& c, double t) { return Trajectory(c).at(t); }
double qd_bound(const TrajectoryConfig& c, int joint) { return Trajectory(c).qd_bound(joint); }
double qdd_bound(const TrajectoryConfig& c, int joint) { return Trajectory(c).qdd_bound(joint); }

}  // namespace afsmc::control
