// The [tuning] table: names, ranges, limits and budget (study/tuning_config.hpp).
#include <algorithm>
#include <cmath>

#include "common/errors.hpp"
#include "common/field_checks.hpp"
#include "common/limits.hpp"
#include "common/text.hpp"
#include "study/validate.hpp"

namespace afsmc::study {
namespace {

using checks::at;
using checks::require;

// 0 < min <= max, both finite: every tuned parameter is positive and searched on a log scale.
void range(double lo, double hi, const std::string& lo_key, const std::string& hi_key) {
  require(std::isfinite(lo) && lo > 0, lo_key, "must be a finite number > 0 (got " + format_number(lo) + ")");
  require(std::isfinite(hi) && hi > 0, hi_key, "must be a finite number > 0 (got " + format_number(hi) + ")");
  require(lo <= hi, lo_key, "must be <= " + hi_key + " (got " + format_number(lo) + " > " + format_number(hi) + ")");
}
void range(const Vec3<double>& lo, const Vec3<double>& hi, const std::string& lo_key, const std::string& hi_key) {
  for (int i = 0; i < 3; ++i) range(lo[i], hi[i], at(lo_key, i), at(hi_key, i));
}

// Budgets are bounded: each evaluation is a closed-loop run of every scenario.
constexpr int kMaxEvaluations = 100000;
constexpr int kMaxSweepPoints = 1000;

}  // namespace

void validate_tuning(const Study& s) {
  const tuning::TuningConfig& t = s.tuning;
  const std::string p = "tuning.";
  require(t.evaluations >= 1 && t.evaluations <= kMaxEvaluations, p + "evaluations",
          "must be in 1 .. " + std::to_string(kMaxEvaluations) + " (got " + std::to_string(t.evaluations) + ")");
  require(t.latin_hypercube >= 1 && t.latin_hypercube <= t.evaluations, p + "latin_hypercube",
          "must be in 1 .. tuning.evaluations = " + std::to_string(t.evaluations) + " (got " +
              std::to_string(t.latin_hypercube) + ")");
  require(t.sweep_points >= 2 && t.sweep_points <= kMaxSweepPoints, p + "sweep_points",
          "must be in 2 .. " + std::to_string(kMaxSweepPoints) + " (got " + std::to_string(t.sweep_points) + ")");
  for (int i = 0; i < 3; ++i)
    require(std::isfinite(t.torque_limit[i]) && t.torque_limit[i] > 0, at(p + "torque_limit", i),
            "must be a finite number > 0: the search is judged under a stated actuator limit (got " +
                format_number(t.torque_limit[i]) + ")");
  const auto& names = tuning::parameter_names();
  for (std::size_t i = 0; i < t.vary.size(); ++i) {
    const std::string field = at(p + "vary", static_cast<int>(i));
    std::string allowed;
    for (const auto& n : names) allowed.append(allowed.empty() ? "" : ", ").append(n);
    require(std::find(names.begin(), names.end(), t.vary[i]) != names.end(), field,
            "unknown parameter " + quote_input(t.vary[i]) + " (allowed: " + allowed + ")");
    require(std::find(t.vary.begin(), t.vary.begin() + static_cast<long>(i), t.vary[i]) ==
                t.vary.begin() + static_cast<long>(i),
            field, "duplicate parameter " + quote_input(t.vary[i]));
  }
  range(t.K_min, t.K_max, p + "K_min", p + "K_max");
  range(t.phi_min, t.phi_max, p + "phi_min", p + "phi_max");
  range(t.lambda_scale_min, t.lambda_scale_max, p + "lambda_scale_min", p + "lambda_scale_max");
  range(t.e_universe_min, t.e_universe_max, p + "e_universe_min", p + "e_universe_max");
  range(t.ed_universe_min, t.ed_universe_max, p + "ed_universe_min", p + "ed_universe_max");
  range(t.gaussian_width_min, t.gaussian_width_max, p + "gaussian_width_min", p + "gaussian_width_max");
  require(t.gaussian_width_min >= 0.02, p + "gaussian_width_min",
          "must be >= 0.02 like controller.fuzzy.gaussian_width (got " + format_number(t.gaussian_width_min) + ")");
  range(t.sample_time_min, t.sample_time_max, p + "sample_time_min", p + "sample_time_max");
  range(t.omega_min, t.omega_max, p + "omega_min", p + "omega_max");
  range(t.zeta_min, t.zeta_max, p + "zeta_min", p + "zeta_max");
  // The least sample time is the most samples per run: bounded like integrator.sample_time.
  if (std::find(t.vary.begin(), t.vary.end(), "sample_time") != t.vary.end())
    for (const auto& sc : s.scenarios)
      require(sc.duration / t.sample_time_min <= static_cast<double>(limits::kMaxSamplesPerRun), p + "sample_time_min",
              "scenario " + quote_input(sc.name) + " would take " + format_number(sc.duration / t.sample_time_min) +
                  " samples per run, more than the limit " + std::to_string(limits::kMaxSamplesPerRun));
}

}  // namespace afsmc::study
