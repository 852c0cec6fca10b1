#include "tuning/parameter_space.hpp"

#include <algorithm>
#include <cmath>

namespace afsmc::tuning {
namespace {

using control::ControllerKind;

bool varied(const TuningConfig& t, const std::string& name) {
  return std::find(t.vary.begin(), t.vary.end(), name) != t.vary.end();
}

std::string joint_name(const std::string& parameter, int i) {
  std::string s = parameter;
  s.append(".joint").append(std::to_string(i + 1));
  return s;
}

void add(std::vector<Dimension>& dims, const std::string& parameter, int joint, double lo, double hi, double start) {
  if (!(lo < hi)) return;  // a single point: fixed, not searched
  dims.push_back(
      {joint < 0 ? parameter : joint_name(parameter, joint), parameter, joint, lo, hi, std::clamp(start, lo, hi)});
}
void add3(std::vector<Dimension>& dims, const std::string& parameter, const Vec3<double>& lo, const Vec3<double>& hi,
          const Vec3<double>& start) {
  for (int i = 0; i < 3; ++i) add(dims, parameter, i, lo[i], hi[i], start[i]);
}

// The study's own ω = √kp and ζ = kd / (2√kp) of the computed-torque PD.
Vec3<double> omega_of(const control::ControllerConfig& c) { return c.kp.cwiseSqrt(); }
Vec3<double> zeta_of(const control::ControllerConfig& c) { return c.kd.cwiseQuotient(2.0 * c.kp.cwiseSqrt()); }

}  // namespace

ParameterSpace parameter_space(const study::Study& s, ControllerKind kind) {
  const TuningConfig& t = s.tuning;
  const control::ControllerConfig& c = s.controller;
  const bool sliding = kind != ControllerKind::Ctc, afsmc = kind == ControllerKind::Afsmc;
  ParameterSpace space;
  space.kind = kind;
  auto& d = space.dims;
  if (sliding && varied(t, "K")) add3(d, "K", t.K_min, t.K_max, c.switching.K);
  if (sliding && varied(t, "phi")) add3(d, "phi", t.phi_min, t.phi_max, c.switching.phi);
  if (sliding && varied(t, "lambda_scale")) add(d, "lambda_scale", -1, t.lambda_scale_min, t.lambda_scale_max, 1.0);
  if (afsmc && varied(t, "e_universe")) add3(d, "e_universe", t.e_universe_min, t.e_universe_max, c.fuzzy.e_universe);
  if (afsmc && varied(t, "ed_universe"))
    add3(d, "ed_universe", t.ed_universe_min, t.ed_universe_max, c.fuzzy.ed_universe);
  if (afsmc && c.fuzzy.membership == control::Membership::Gaussian && varied(t, "gaussian_width"))
    add(d, "gaussian_width", -1, t.gaussian_width_min, t.gaussian_width_max, c.fuzzy.gaussian_width);
  if (varied(t, "sample_time"))
    add(d, "sample_time", -1, t.sample_time_min, t.sample_time_max, s.integrator.sample_time);
  if (!sliding && varied(t, "omega")) add3(d, "omega", t.omega_min, t.omega_max, omega_of(c));
  if (!sliding && varied(t, "zeta")) add3(d, "zeta", t.zeta_min, t.zeta_max, zeta_of(c));
  return space;
}

double to_value(const Dimension& d, double u) {
  if (u <= 0) return d.min;  // the ends exactly, whatever the rounding of pow
  if (u >= 1) return d.max;
  return d.min * std::pow(d.max / d.min, u);
}

double to_unit(const Dimension& d, double value) {
  return std::clamp(std::log(value / d.min) / std::log(d.max / d.min), 0.0, 1.0);
}

Vec3<double> actuator_limit(const study::Study& s) { return s.plant.torque_limit.cwiseMin(s.tuning.torque_limit); }

study::Study apply(const study::Study& base, const ParameterSpace& space, const std::vector<double>& values) {
  study::Study s = base;
  control::ControllerConfig& c = s.controller;
  c.kind = space.kind;
  s.plant.torque_limit = actuator_limit(base);
  Vec3<double> omega = omega_of(base.controller), zeta = zeta_of(base.controller);
  bool pd_tuned = false;
  for (std::size_t k = 0; k < space.dims.size(); ++k) {
    const Dimension& d = space.dims[k];
    const double v = values.at(k);
    const int j = d.joint;
    if (d.parameter == "K") c.switching.K[j] = v;
    else if (d.parameter == "phi") c.switching.phi[j] = v;
    else if (d.parameter == "lambda_scale") {
      if (space.kind == ControllerKind::Afsmc)
        for (std::size_t i = 0; i < 5; ++i) c.fuzzy.output[i] = base.controller.fuzzy.output[i] * v;
      else c.lambda = base.controller.lambda * v;
    } else if (d.parameter == "e_universe") c.fuzzy.e_universe[j] = v;
    else if (d.parameter == "ed_universe") c.fuzzy.ed_universe[j] = v;
    else if (d.parameter == "gaussian_width") c.fuzzy.gaussian_width = v;
    else if (d.parameter == "sample_time") s.integrator.sample_time = v;
    else if (d.parameter == "omega") omega[j] = v, pd_tuned = true;
    else if (d.parameter == "zeta") zeta[j] = v, pd_tuned = true;
  }
  if (pd_tuned) {  // kp = ω², kd = 2ζω
    c.kp = omega.cwiseProduct(omega);
    c.kd = 2.0 * zeta.cwiseProduct(omega);
  }
  return s;
}

}  // namespace afsmc::tuning
