#include "control/validate.hpp"

#include "control/law_registry.hpp"

#include <cmath>

#include "common/errors.hpp"
#include "common/field_checks.hpp"
#include "common/text.hpp"

namespace afsmc::control {

namespace {

std::string show(double x) { return format_number(x); }
using checks::at;
using checks::finite;
using checks::non_negative;
using checks::positive;

}  // namespace

void validate(const FuzzyConfig& c, const std::string& path) {
  // An empty universe (≤ 0) would divide by zero in the normalisation of eq. (4).
  positive(c.e_universe, path + ".e_universe");
  positive(c.ed_universe, path + ".ed_universe");
  // λ must be positive definite (Section 3): every singleton > 0, so λ(e, ė) > 0 everywhere.
  for (int k = 0; k < 5; ++k) positive(c.output[k], at(path + ".output", k));
  for (int a = 0; a < 5; ++a) {
    for (int b = 0; b < 5; ++b) {
      const int r = c.rules[a][b];
      if (r < 0 || r > 4) {
        throw InputError(at(at(path + ".rules", a), b),
                         "must name an output set 0..4 (S MS M ML L), got " + std::to_string(r));
      }
    }
  }
  // Midway between two centres (½ apart) the rule weight is exp(-0.0625/σ²): below 0.02 it falls under 1e-68
  // and at 0.009 it underflows to 0, leaving eq. (4) 0/0 (P.fuzzy.weight_sum would fail).
  finite(c.gaussian_width, path + ".gaussian_width");
  if (!(c.gaussian_width >= 0.02)) {
    throw InputError(path + ".gaussian_width",
                     "must be >= 0.02 (narrower Gaussian sets make the rule weights of eq. (4) "
                     "underflow between centres), got " +
                         show(c.gaussian_width));
  }
}

void validate(const SwitchingConfig& c, const std::string& path) {
  non_negative(c.K, path + ".K");
  // φ divides s in sat(s/φ) and tanh(s/φ); sign(s) does not use it, but nan and inf are refused everywhere.
  if (c.kind != Switching::Sign) positive(c.phi, path + ".phi");
  else finite(c.phi, path + ".phi");
}

void validate(const ControllerConfig& c, const std::string& path) {
  if (static_cast<int>(c.kind) < 0 || static_cast<int>(c.kind) >= kControllerKinds)
    throw InputError(path + ".kind", "not a controller kind (" + std::to_string(static_cast<int>(c.kind)) + ")");
  validate(c.switching, path + ".switching");
  validate(c.fuzzy, path + ".fuzzy");
  positive(c.lambda, path + ".lambda");
  positive(c.kp, path + ".kp");
  positive(c.kd, path + ".kd");
  non_negative(c.damping, path + ".damping");
  // CTC reports λ = kp/kd (computed_torque.hpp): a tiny kd makes it overflow and every run end as "nonfinite".
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(c.kp[i] / c.kd[i]))
      throw InputError(at(path + ".kd", i),
                       "too small: kp/kd (the λ of the computed-torque baseline) overflows (kp = " + show(c.kp[i]) +
                           ", kd = " + show(c.kd[i]) + ")");
  }
  model::validate(c.nominal, path + ".nominal");
  if (is_registered(c.kind)) visit_law(c.kind, [&]<class L>() { L::validate(c, path); });
}

void validate(const TrajectoryConfig& c, const std::string& path) {
  finite(c.target, path + ".target");
  finite(c.start, path + ".start");
  positive(c.duration, path + ".duration");
  non_negative(c.amplitude, path + ".amplitude");
  non_negative(c.frequency, path + ".frequency");
  non_negative(c.perturbation_amplitude, path + ".perturbation_amplitude");
  positive(c.perturbation_bandwidth, path + ".perturbation_bandwidth");
  if (c.components < 0 || c.components > 1000) {
    throw InputError(path + ".components", "must be in 0..1000 (got " + std::to_string(c.components) + ")");
  }
}

void validate(const DisturbanceConfig& c, const std::string& path) {
  non_negative(c.amplitude, path + ".amplitude");
  non_negative(c.frequency, path + ".frequency");
  positive(c.bandwidth, path + ".bandwidth");
  non_negative(c.step_time, path + ".step_time");
  if (c.components < 1 || c.components > 1000) {
    throw InputError(path + ".components", "must be in 1..1000 (got " + std::to_string(c.components) + ")");
  }
}

ControllerConfig with_kind(const ControllerConfig& base, ControllerKind kind) {
  ControllerConfig c = base;
  c.kind = kind;
  return c;
}

std::optional<std::string> baseline_refused(const ControllerConfig& c, ControllerKind kind) {
  try {
    validate(with_kind(c, kind));
  } catch (const InputError& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

}  // namespace afsmc::control
