#include "properties/cases.hpp"

#include <cstdio>

#include "study/enum_names.hpp"

namespace afsmc::properties {

namespace {

std::string digits17(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
std::vector<double> vec(const Vec3<double>& v) { return {v[0], v[1], v[2]}; }
std::vector<double> vec(const Deviation& d) { return {d.delta.begin(), d.delta.end()}; }

}  // namespace

std::string show_vec(const Vec3<double>& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.17g, %.17g, %.17g]", v[0], v[1], v[2]);
  return buf;
}

Counterexample describe(const ModelCase& c) {
  return {{"q", vec(c.x.q)}, {"qd", vec(c.x.qd)}, {"qdd", vec(c.qdd)}, {"tau", vec(c.tau)}, {"deviation", vec(c.dev)}};
}
Counterexample describe(const FuzzyCase& c) {
  return {
      {"joint", {static_cast<double>(c.joint)}}, {"e_ed", {c.e, c.ed}}, {"de_ded", {c.de, c.ded}}, {"edd", {c.edd}}};
}
Counterexample describe(const LawCase& c) {
  // The layout of proofs::unpack_point, so the proofs' own description names the parts.
  std::vector<double> x(proofs::kRegionVariables, 0.0);
  for (int i = 0; i < 3; ++i) {
    x[i] = c.x.q[i];
    x[3 + i] = c.x.qd[i];
    x[6 + i] = c.x.e[i];
    x[9 + i] = c.x.ed[i];
    x[12 + i] = c.x.qdd_des[i];
    x[15 + i] = c.x.fext[i];
  }
  for (int k = 0; k < proofs::kDeviations; ++k) x[18 + k] = c.x.dev[k];
  return proofs::describe_point(x);
}
Counterexample describe(const LoopCase& c) {
  return {{"e0", vec(c.e0.e)},
          {"ed0", vec(c.e0.ed)},
          {"target", vec(c.trajectory.target)},
          {"trajectory_amplitude", vec(c.trajectory.amplitude)},
          {"trajectory_frequency", vec(c.trajectory.frequency)},
          {"disturbance_amplitude", vec(c.disturbance.amplitude)},
          {"deviation", vec(c.dev)},
          // enum values of control::TrajectoryKind and DisturbanceKind (names in the shown counterexample)
          {"kinds", {static_cast<double>(c.trajectory.kind), static_cast<double>(c.disturbance.kind)}},
          {"disturbance_frequency", vec(c.disturbance.frequency)},
          {"disturbance_step_time_seed", {c.disturbance.step_time, static_cast<double>(c.disturbance.seed)}}};
}
Counterexample describe(const NumericsCase& c) {
  Counterexample d = describe(c.loop);
  d["horizon"] = {c.horizon};
  return d;
}

void showValue(const JointState& v, std::ostream& os) { os << "q = " << show_vec(v.q) << ", qd = " << show_vec(v.qd); }
void showValue(const TrackingError& v, std::ostream& os) {
  os << "e = " << show_vec(v.e) << ", ed = " << show_vec(v.ed);
}
void showValue(const Deviation& v, std::ostream& os) {
  os << "deviation (m1, m2, m3, Iz) = [" << digits17(v.delta[0]) << ", " << digits17(v.delta[1]) << ", "
     << digits17(v.delta[2]) << ", " << digits17(v.delta[3]) << "]";
}
void showValue(const ModelCase& v, std::ostream& os) {
  showValue(v.x, os);
  os << ", qdd = " << show_vec(v.qdd) << ", tau = " << show_vec(v.tau) << ", ";
  showValue(v.dev, os);
}
void showValue(const FuzzyCase& v, std::ostream& os) {
  os << "joint = " << v.joint << ", e = " << digits17(v.e) << ", ed = " << digits17(v.ed) << ", de = " << digits17(v.de)
     << ", ded = " << digits17(v.ded) << ", edd = " << digits17(v.edd);
}
void showValue(const LawCase& v, std::ostream& os) {
  const auto& x = v.x;
  os << "q = " << show_vec(x.q) << ", qd = " << show_vec(x.qd) << ", e = " << show_vec(x.e)
     << ", ed = " << show_vec(x.ed) << ", qdd_des = " << show_vec(x.qdd_des) << ", fext = " << show_vec(x.fext) << ", ";
  Deviation d;
  d.delta = x.dev;
  showValue(d, os);
}
void showValue(const LoopCase& v, std::ostream& os) {
  showValue(v.e0, os);
  os << "; trajectory: ";
  control::showValue(v.trajectory, os);
  os << "; disturbance: ";
  control::showValue(v.disturbance, os);
  os << "; ";
  showValue(v.dev, os);
}
void showValue(const NumericsCase& v, std::ostream& os) {
  os << "horizon = " << digits17(v.horizon) << "; ";
  showValue(v.loop, os);
}

}  // namespace afsmc::properties

namespace afsmc::control {

using properties::show_vec;

void showValue(const TrajectoryConfig& v, std::ostream& os) {
  os << study::name_of(v.kind) << " target = " << show_vec(v.target);
  if (v.kind != TrajectoryKind::Constant) {
    os << ", amplitude = " << show_vec(v.amplitude) << ", frequency = " << show_vec(v.frequency);
  }
}
void showValue(const DisturbanceConfig& v, std::ostream& os) {
  os << study::name_of(v.kind);
  if (v.kind == DisturbanceKind::None) return;
  os << " amplitude = " << show_vec(v.amplitude);
  if (v.kind == DisturbanceKind::Sinusoidal) os << ", frequency = " << show_vec(v.frequency);
  if (v.kind == DisturbanceKind::Noise) os << ", bandwidth = " << v.bandwidth << ", seed = " << v.seed;
  if (v.kind == DisturbanceKind::Step) os << ", step_time = " << v.step_time;
}
void showValue(const FuzzyConfig& v, std::ostream& os) {
  os << to_string(v.membership) << " output = [" << v.output[0] << ", " << v.output[1] << ", " << v.output[2] << ", "
     << v.output[3] << ", " << v.output[4] << "], e_universe = " << show_vec(v.e_universe)
     << ", ed_universe = " << show_vec(v.ed_universe);
  if (v.membership == Membership::Gaussian) os << ", gaussian_width = " << v.gaussian_width;
  os << ", rules = [";
  for (int a = 0; a < 5; ++a) {
    os << (a ? "; " : "");
    for (int b = 0; b < 5; ++b) os << (b ? " " : "") << study::kOutputSetNames[v.rules[a][b]];
  }
  os << "]";
}
void showValue(const SwitchingConfig& v, std::ostream& os) {
  os << to_string(v.kind) << " K = " << show_vec(v.K) << ", phi = " << show_vec(v.phi);
}
void showValue(const ControllerConfig& v, std::ostream& os) {
  os << to_string(v.kind) << " law = " << to_string(v.law) << ", switching: ";
  showValue(v.switching, os);
  os << ", fuzzy: ";
  showValue(v.fuzzy, os);
  os << ", lambda = " << show_vec(v.lambda) << ", kp = " << show_vec(v.kp) << ", kd = " << show_vec(v.kd);
}

}  // namespace afsmc::control
