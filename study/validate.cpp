#include "study/validate.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "common/errors.hpp"
#include "common/field_checks.hpp"
#include "common/limits.hpp"
#include "common/text.hpp"
#include "control/validate.hpp"
#include "model/parameters.hpp"

namespace afsmc::study {

namespace {

std::string format_double(double x) { return format_number(x); }
using checks::at;
using checks::at_least;
using checks::finite;
using checks::fraction;
using checks::non_negative;
using checks::positive;
using checks::require;

// Scenario names are used on the command line (--scenario) and in report file names.
bool is_simple_name(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) return false;
  return true;
}

void validate(const sim::IntegratorConfig& c, const std::string& path) {
  at_least(c.rk4_substeps, 1, path + ".rk4_substeps");
  positive(c.sample_time, path + ".sample_time");
  positive(c.rtol, path + ".rtol");
  positive(c.atol, path + ".atol");
  non_negative(c.max_step, path + ".max_step");
  at_least(c.max_steps, 1, path + ".max_steps");
  positive(c.divergence_bound, path + ".divergence_bound");
  // RK4 has no error control, and with the controller inside the right-hand side its order collapses on
  // the kinks of sat() and of triangular sets (measured: 1.7e-4 at 1 ms, simulation/README.md). Refused
  // rather than run inaccurately now that rk4 is the default method.
  require(!(c.mode == sim::Mode::Continuous && c.method == sim::Method::Rk4), path + ".method",
          "rk4 has no error control for mode = continuous (the controller's kinks inside the right-hand side); "
          "use method = \"cvode\" with mode = continuous");
}

void validate(const sim::Scenario& c, const std::string& path) {
  require(is_simple_name(c.name), path + ".name",
          "must be a non-empty name of letters, digits, '-' or '_' (got " + quote_input(c.name) + ")");
  // It becomes part of file names (figures, data): far below the 255 bytes of a file name.
  require(c.name.size() <= 64, path + ".name",
          "must be at most 64 characters (got " + std::to_string(c.name.size()) + ": " + quote_input(c.name) + ")");
  positive(c.duration, path + ".duration");
  finite(c.q0, path + ".q0");
  finite(c.qd0, path + ".qd0");
  control::validate(c.trajectory, path + ".trajectory");
  control::validate(c.disturbance, path + ".disturbance");
}

std::string scenario_names(const std::vector<sim::Scenario>& v) {
  std::vector<std::string> names;
  for (const auto& sc : v) names.push_back(sc.name);
  return name_list(names);
}

void validate(const sim::MonteCarloConfig& c, const std::vector<sim::Scenario>& scenarios, const std::string& path) {
  bool found = false;
  for (const auto& s : scenarios) found = found || s.name == c.scenario;
  require(found, path + ".scenario",
          "unknown scenario " + quote_input(c.scenario) + " (defined: " + scenario_names(scenarios) + ")");
  at_least(c.runs, 1, path + ".runs");
  require(c.runs <= limits::kMaxMonteCarloRuns, path + ".runs",
          "must be <= " + std::to_string(limits::kMaxMonteCarloRuns) + " (got " + std::to_string(c.runs) + ")");
  non_negative(c.q0_spread, path + ".q0_spread");
  fraction(c.parameter_deviation, path + ".parameter_deviation");
  at_least(c.threads, 0, path + ".threads");
}

// The series of a run is kept, one sample per sample_time: the count is bounded before any run reserves
// it (and before a cast to an integer could overflow). The key named is the one that is out of the
// ordinary: the duration when it alone would exceed the limit at the paper's 1 ms, else the sample time.
void samples_per_run(double duration, double sample_time, const std::string& duration_field) {
  const double n = duration / sample_time;
  if (n <= static_cast<double>(limits::kMaxSamplesPerRun)) return;
  const bool duration_is_the_cause = duration > static_cast<double>(limits::kMaxSamplesPerRun) * 1e-3;
  throw InputError(duration_is_the_cause ? duration_field : std::string("integrator.sample_time"),
                   duration_field + " / integrator.sample_time = " + format_double(duration) + " s / " +
                       format_double(sample_time) + " s = " + format_double(n) +
                       " samples per run, more than the limit " + std::to_string(limits::kMaxSamplesPerRun));
}

// A bound of a requirement: a positive number or +inf (not required); 0 only where `zero_ok` (overshoot).
void requirement_bound(const Vec3<double>& v, const std::string& field, bool zero_ok) {
  for (int i = 0; i < 3; ++i) {
    const double x = v[i];
    require(
        !std::isnan(x) && (zero_ok ? x >= 0 : x > 0), at(field, i),
        std::string(zero_ok ? "must be >= 0" : "must be > 0") + " (inf: not required) (got " + format_double(x) + ")");
  }
}

void validate(const Requirement& r, const std::string& path) {
  requirement_bound(r.final_error, path + ".final_error", false);
  requirement_bound(r.settling_time, path + ".settling_time", false);
  requirement_bound(r.overshoot, path + ".overshoot", true);
  requirement_bound(r.peak_torque, path + ".peak_torque", false);
}

void validate(const RequirementsConfig& c, const std::vector<sim::Scenario>& scenarios, const std::string& path) {
  validate(c.all, path);
  for (int i = 0; i < static_cast<int>(c.scenarios.size()); ++i) {
    const std::string entry = at(path + ".scenario", i);
    const std::string& name = c.scenarios[static_cast<std::size_t>(i)].scenario;
    require(std::any_of(scenarios.begin(), scenarios.end(), [&](const sim::Scenario& sc) { return sc.name == name; }),
            entry + ".name", "unknown scenario " + quote_input(name) + " (defined: " + scenario_names(scenarios) + ")");
    for (int j = 0; j < i; ++j)
      require(c.scenarios[static_cast<std::size_t>(j)].scenario != name, entry + ".name",
              "duplicate scenario " + quote_input(name) + " (also " + at(path + ".scenario", j) + ")");
    validate(c.scenarios[static_cast<std::size_t>(i)].limits, entry);
  }
}

}  // namespace

void validate(const Study& s) {
  require(!s.name.empty(), "name", "must not be empty (it names the study in reports)");
  model::validate(s.plant.params, "plant");
  for (int i = 0; i < 3; ++i)
    require(s.plant.torque_limit[i] > 0, "plant.torque_limit[" + std::to_string(i) + "]",
            "must be > 0 (inf: no limit) (got " + format_double(s.plant.torque_limit[i]) + ")");
  control::validate(s.controller, "controller");  // includes controller.nominal
  validate(s.integrator, "integrator");
  require(!s.scenarios.empty(), "scenarios", "at least one [[scenarios]] entry is required");
  std::map<std::string, int> first;
  for (int i = 0; i < static_cast<int>(s.scenarios.size()); ++i) {
    const std::string path = at("scenarios", i);
    validate(s.scenarios[i], path);
    const auto [it, fresh] = first.emplace(s.scenarios[i].name, i);
    require(fresh, path + ".name",
            "duplicate scenario name " + quote_input(s.scenarios[i].name) + " (also scenarios[" +
                std::to_string(it->second) + "])");
  }
  for (int i = 0; i < static_cast<int>(s.scenarios.size()); ++i)
    samples_per_run(s.scenarios[i].duration, s.integrator.sample_time, at("scenarios", i) + ".duration");
  validate(s.monte_carlo, s.scenarios, "monte_carlo");
  proofs::validate(s.region, "region");
  proofs::validate(s.proof, "proof");
  certify::validate(s.certify, "certify");
  at_least(s.properties.cases, 1, "properties.cases");
  validate(s.requirements, s.scenarios, "requirements");
  validate_tuning(s);
}

}  // namespace afsmc::study
