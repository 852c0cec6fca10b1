#pragma once
// One evaluation of a tuning: every scenario of the study in closed loop (simulation/run_scenario.hpp) under
// the actuator limit, judged against Section 4's claims:
//   - every run ends ok with finite metrics;
//   - every joint settles into its 2 % band within `settling_limit` (every scenario);
//   - no overshoot beyond `overshoot_limit_pct` of the step (constant-target scenarios: Figures 3-4);
//   - the applied torque stays within the actuator limit (the actuators saturate, so this checks the runs).
// Fail closed: a run that ended in an integrator error, a NaN or an exception is Unknown, never Feasible.
#include <limits>
#include <string>
#include <vector>

#include "common/enum_names.hpp"
#include "simulation/metrics.hpp"
#include "study/study.hpp"

namespace afsmc::tuning {

struct Requirements {
  double settling_limit = 0.0;       // [s]; from campaign::claim_settings (the paper's 0.5 s)
  double overshoot_limit_pct = 0.0;  // [% of the step]; the same (no overshoot, numerical floor)
};

enum class Outcome { Feasible, Infeasible, Unknown };
inline constexpr EnumNames<Outcome, 3> kOutcomeNames{
    {{Outcome::Feasible, "feasible"}, {Outcome::Infeasible, "infeasible"}, {Outcome::Unknown, "unknown"}}};
static_assert(names_in_order(kOutcomeNames));
inline const char* to_string(Outcome o) { return name_in(kOutcomeNames, o); }

struct ScenarioOutcome {
  std::string scenario;
  bool constant_target = false;
  std::string status;  // sim::to_string(RunStatus)
  sim::Metrics metrics;
};

struct Evaluation {
  std::vector<double> unit;    // coordinates in [0, 1] per dimension (parameter_space.hpp)
  std::vector<double> values;  // the parameter values
  std::string stage;           // "start", "latin-hypercube", "pattern", "sweep", "verify"
  Outcome outcome = Outcome::Unknown;
  std::string reason;  // the first requirement not met (empty when feasible)
  std::vector<ScenarioOutcome> runs;
  // Over the scenarios: per joint the largest settling time (inf when a joint never settled in some run) and
  // the largest |τ|; over joints and constant-target scenarios the largest overshoot; IAE of the first
  // constant-target scenario (else the first scenario). NaN where a run did not end ok.
  Vec3<double> settling = Vec3<double>::Constant(std::numeric_limits<double>::quiet_NaN());
  Vec3<double> peak_torque = Vec3<double>::Constant(std::numeric_limits<double>::quiet_NaN());
  Vec3<double> iae = Vec3<double>::Constant(std::numeric_limits<double>::quiet_NaN());
  double overshoot_pct = std::numeric_limits<double>::quiet_NaN();
  double peak_ratio = std::numeric_limits<double>::quiet_NaN();  // max_i peak_torque_i / limit_i
  // What the search minimises: peak_ratio (≤ 1) when feasible, 2 + the violation (how far settling and overshoot
  // are from their limits) when infeasible, +inf when some run did not end ok.
  double cost = std::numeric_limits<double>::infinity();
  double max_settling() const { return settling.maxCoeff(); }
};

// Runs every scenario of `tuned` (apply() of parameter_space.hpp: controller, actuator limit) with its own
// integrator, or with RK4 at one step per sample when `screen_rk4` (the search's screening; the best tuning is
// then verified with the study's integrator). Never throws for a run that fails; InputError for a study the
// components refuse.
Evaluation evaluate(const study::Study& tuned, const Requirements& req, bool screen_rk4);

}  // namespace afsmc::tuning
