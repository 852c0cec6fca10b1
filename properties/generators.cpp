#include "properties/generators.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace afsmc::properties {

namespace {

Vec3<double> nearest_to_origin(const Vec3<double>& lo, const Vec3<double>& hi) {
  Vec3<double> s;
  for (int i = 0; i < 3; ++i) s[i] = std::clamp(0.0, lo[i], hi[i]);
  return s;
}

}  // namespace

std::int64_t zigzag_offset(std::int64_t k, std::int64_t below, std::int64_t above) {
  const std::int64_t both = std::min(below, above);
  if (k <= 2 * both) {
    if (k == 0) return 0;
    return (k % 2 == 1) ? (k + 1) / 2 : -(k / 2);
  }
  // One side is used up: continue on the other.
  const std::int64_t beyond = both + (k - 2 * both);
  return above > below ? beyond : -beyond;
}

rc::Gen<double> in_range(double lo, double hi, double simple, std::int64_t steps) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi) || steps < 1) {
    throw std::invalid_argument("properties::in_range: need finite lo <= hi, got [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  }
  const double s = std::clamp(simple, lo, hi);
  if (lo == hi) return rc::gen::just(s == 0.0 ? 0.0 : s);  // not -0.0 from a range [-0, 0]
  const double h = (hi - lo) / static_cast<double>(steps);
  const auto below = static_cast<std::int64_t>(std::floor((s - lo) / h + 1e-9));
  const auto above = static_cast<std::int64_t>(std::floor((hi - s) / h + 1e-9));
  return rc::gen::map(rc::gen::inRange<std::int64_t>(0, below + above + 1), [=](std::int64_t k) {
    const std::int64_t off = zigzag_offset(k, below, above);
    if (off == above && off > 0) return hi;  // the ends exactly, not one rounding away
    if (off == -below && off < 0) return lo;
    return std::clamp(s + static_cast<double>(off) * h, lo, hi);
  });
}

rc::Gen<double> symmetric(double max) { return in_range(-max, max, 0.0); }

rc::Gen<int> int_in_range(int lo, int hi, int simple) {
  if (lo > hi) throw std::invalid_argument("properties::int_in_range: lo > hi");
  const int s = std::clamp(simple, lo, hi);
  const std::int64_t below = s - lo, above = hi - s;
  return rc::gen::map(rc::gen::inRange<std::int64_t>(0, below + above + 1),
                      [=](std::int64_t k) { return static_cast<int>(s + zigzag_offset(k, below, above)); });
}

rc::Gen<Vec3<double>> vec3_in(const Vec3<double>& lo, const Vec3<double>& hi, const Vec3<double>& simple) {
  return rc::gen::apply([](double x, double y, double z) { return Vec3<double>(x, y, z); },
                        in_range(lo[0], hi[0], simple[0]), in_range(lo[1], hi[1], simple[1]),
                        in_range(lo[2], hi[2], simple[2]));
}

rc::Gen<Vec3<double>> vec3_symmetric(const Vec3<double>& max) { return vec3_in(-max, max, Vec3<double>::Zero()); }

rc::Gen<Vec3<double>> joint_positions(const proofs::Region& r) {
  return vec3_in(r.q_lo, r.q_hi, nearest_to_origin(r.q_lo, r.q_hi));
}
rc::Gen<Vec3<double>> joint_velocities(const proofs::Region& r) { return vec3_symmetric(r.qd_max); }

rc::Gen<JointState> joint_state(const proofs::Region& r) {
  return rc::gen::build(first_field(&JointState::q, joint_positions(r)),
                        rc::gen::set(&JointState::qd, joint_velocities(r)));
}

rc::Gen<TrackingError> tracking_error(const proofs::Region& r) {
  return rc::gen::build(first_field(&TrackingError::e, vec3_symmetric(r.e_max)),
                        rc::gen::set(&TrackingError::ed, vec3_symmetric(r.ed_max)));
}

rc::Gen<Vec3<double>> desired_acceleration(const proofs::Region& r) { return vec3_symmetric(r.qdd_des_max); }

rc::Gen<Deviation> parameter_deviation(double dev) {
  const auto g = symmetric(dev);
  return rc::gen::apply(
      [](double m1, double m2, double m3, double Iz) {
        Deviation d;
        d.delta = {m1, m2, m3, Iz};
        return d;
      },
      g, g, g, g);
}

rc::Gen<Vec3<double>> disturbance_value(const Vec3<double>& bound, double scale) {
  return vec3_symmetric(scale * bound);
}

rc::Gen<LawCase> law_case(const proofs::Region& r, const Vec3<double>& fext_max, double fext_scale) {
  return rc::gen::apply(
      [](const JointState& state, const TrackingError& error, const Vec3<double>& qdd_des, const Vec3<double>& fext,
         const Deviation& dev) {
        LawCase c;
        c.x.q = state.q;
        c.x.qd = state.qd;
        c.x.e = error.e;
        c.x.ed = error.ed;
        c.x.qdd_des = qdd_des;
        c.x.fext = fext;
        c.x.dev = dev.delta;
        return c;
      },
      joint_state(r), tracking_error(r), desired_acceleration(r), disturbance_value(fext_max, fext_scale),
      parameter_deviation(r.parameter_deviation));
}

rc::Gen<control::DisturbanceConfig> disturbance_signal(const Vec3<double>& bound, double horizon, double scale,
                                                       bool allow_step) {
  using control::DisturbanceConfig;
  using control::DisturbanceKind;
  // Index order = shrink order: none, constant, sinusoidal, noise, step.
  static constexpr std::array<DisturbanceKind, 5> kinds{DisturbanceKind::None, DisturbanceKind::Constant,
                                                        DisturbanceKind::Sinusoidal, DisturbanceKind::Noise,
                                                        DisturbanceKind::Step};
  const bool any = (bound.array() > 0.0).any();
  const auto kind = rc::gen::map(int_in_range(0, any ? (allow_step ? 4 : 3) : 0, 0),
                                 [](int k) { return kinds[static_cast<std::size_t>(k)]; });
  const auto seed = rc::gen::map(int_in_range(1, 1000, 1), [](int s) { return static_cast<std::uint64_t>(s); });
  return rc::gen::build(
      first_field(&DisturbanceConfig::kind, kind),
      rc::gen::set(&DisturbanceConfig::amplitude, vec3_in(Vec3<double>::Zero(), scale * bound, Vec3<double>::Zero())),
      rc::gen::set(&DisturbanceConfig::frequency,
                   vec3_in(Vec3<double>::Zero(), Vec3<double>::Constant(5.0), Vec3<double>::Zero())),
      rc::gen::set(&DisturbanceConfig::step_time, in_range(0.0, horizon, 0.0)),
      rc::gen::set(&DisturbanceConfig::seed, seed));
}

rc::Gen<control::TrajectoryConfig> desired_trajectory(const proofs::Region& r) {
  using control::TrajectoryConfig;
  // Sinusoid about the target: A·ω ≤ qd_max and A·ω² ≤ qdd_des_max, with frequencies up to 2 Hz and
  // amplitudes up to the error bound of the region (drawn, then cut to the speed and acceleration bounds).
  const auto kind = rc::gen::map(int_in_range(0, 1, 0), [](int k) {
    return k == 0 ? control::TrajectoryKind::Constant : control::TrajectoryKind::Sinusoidal;
  });
  const auto drawn = rc::gen::build(
      first_field(&TrajectoryConfig::kind, kind), rc::gen::set(&TrajectoryConfig::target, joint_positions(r)),
      rc::gen::set(&TrajectoryConfig::amplitude, vec3_in(Vec3<double>::Zero(), r.e_max, Vec3<double>::Zero())),
      rc::gen::set(&TrajectoryConfig::frequency,
                   vec3_in(Vec3<double>::Zero(), Vec3<double>::Constant(2.0), Vec3<double>::Zero())));
  return rc::gen::map(drawn, [r](TrajectoryConfig c) {
    for (int i = 0; i < 3; ++i) {
      const double w = 2.0 * std::numbers::pi * c.frequency[i];
      if (w > 0) c.amplitude[i] = std::min({c.amplitude[i], r.qd_max[i] / w, r.qdd_des_max[i] / (w * w)});
    }
    return c;
  });
}

rc::Gen<control::FuzzyConfig> fuzzy_config() {
  using control::FuzzyConfig;
  // Singletons: S in [0.1, 20], then four positive increments, so 0 < S < MS < M < ML < L; shrink toward
  // S = 0.1 + increments 0.01 (a narrow, nearly constant λ).
  const auto inc = in_range(0.01, 10.0, 0.01);
  auto outputs = rc::gen::apply(
      [](double S, double to_MS, double to_M, double to_ML, double to_L) {
        std::array<double, 5> o{};
        o[0] = S;
        o[1] = o[0] + to_MS;
        o[2] = o[1] + to_M;
        o[3] = o[2] + to_ML;
        o[4] = o[3] + to_L;
        return o;
      },
      in_range(0.1, 20.0, 0.1), inc, inc, inc, inc);
  // Each rule entry shrinks toward Figure 2's.
  std::vector<rc::Gen<int>> entries;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) entries.push_back(int_in_range(0, 4, control::kFigure2Rules[a][b]));
  auto rules = rc::gen::map(rc::gen::exec([entries] {
                              std::vector<int> v;
                              for (const auto& g : entries) v.push_back(*g);
                              return v;
                            }),
                            [](const std::vector<int>& v) {
                              control::RuleTable t{};
                              for (int a = 0; a < 5; ++a)
                                for (int b = 0; b < 5; ++b) t[a][b] = v[static_cast<std::size_t>(5 * a + b)];
                              return t;
                            });
  const auto membership = rc::gen::map(int_in_range(0, 1, 0), [](int k) {
    return k == 0 ? control::Membership::Triangular : control::Membership::Gaussian;
  });
  const Vec3<double> one = Vec3<double>::Ones();
  return rc::gen::build(first_field(&FuzzyConfig::membership, membership),
                        rc::gen::set(&FuzzyConfig::e_universe, vec3_in(0.05 * one, 10.0 * one, one)),
                        rc::gen::set(&FuzzyConfig::ed_universe, vec3_in(0.05 * one, 20.0 * one, 2.0 * one)),
                        rc::gen::set(&FuzzyConfig::output, outputs), rc::gen::set(&FuzzyConfig::rules, rules),
                        rc::gen::set(&FuzzyConfig::gaussian_width, in_range(0.05, 1.0, 0.25)));
}

rc::Gen<control::SwitchingConfig> switching_config() {
  using control::SwitchingConfig;
  const Vec3<double> zero = Vec3<double>::Zero(), one = Vec3<double>::Ones();
  // Index order: sign, sat (simple: the default), tanh.
  const auto kind = rc::gen::map(int_in_range(0, 2, 1), [](int k) {
    static constexpr std::array<control::Switching, 3> kinds{control::Switching::Sign, control::Switching::Sat,
                                                             control::Switching::Tanh};
    return kinds[static_cast<std::size_t>(k)];
  });
  return rc::gen::build(first_field(&SwitchingConfig::kind, kind),
                        rc::gen::set(&SwitchingConfig::K, vec3_in(zero, 200.0 * one, zero)),
                        rc::gen::set(&SwitchingConfig::phi, vec3_in(1e-3 * one, one, 0.05 * one)));
}

rc::Gen<control::ControllerConfig> controller_config() {
  using control::ControllerConfig;
  const Vec3<double> one = Vec3<double>::Ones();
  const auto kind = rc::gen::map(int_in_range(0, 2, 0), [](int k) {
    static constexpr std::array<control::ControllerKind, 3> kinds{
        control::ControllerKind::Afsmc, control::ControllerKind::Smc, control::ControllerKind::Ctc};
    return kinds[static_cast<std::size_t>(k)];
  });
  const auto law =
      rc::gen::map(int_in_range(0, 1, 1), [](int k) { return k == 0 ? control::Law::Printed : control::Law::Derived; });
  return rc::gen::build(first_field(&ControllerConfig::kind, kind), rc::gen::set(&ControllerConfig::law, law),
                        rc::gen::set(&ControllerConfig::switching, switching_config()),
                        rc::gen::set(&ControllerConfig::fuzzy, fuzzy_config()),
                        rc::gen::set(&ControllerConfig::lambda, vec3_in(0.1 * one, 50.0 * one, 8.0 * one)),
                        rc::gen::set(&ControllerConfig::kp, vec3_in(one, 1000.0 * one, 100.0 * one)),
                        rc::gen::set(&ControllerConfig::kd, vec3_in(0.1 * one, 100.0 * one, 20.0 * one)));
}

model::Parameters<double> deviated(const model::Parameters<double>& p, const Deviation& dev) {
  return model::deviate(p, dev.delta);
}

}  // namespace afsmc::properties
