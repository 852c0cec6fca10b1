#include "study/validate.hpp"

#include <cctype>
#include <cmath>
#include <map>

#include "common/errors.hpp"
#include "control/validate.hpp"
#include "model/parameters.hpp"
#include "study/toml_writer.hpp"

namespace afsmc::study {

namespace {

using detail::format_double;

std::string at(const std::string& path, int i) { return path + "[" + std::to_string(i) + "]"; }

void require(bool ok, const std::string& field, const std::string& reason) {
  if (!ok) throw InputError(field, reason);
}
void finite(double x, const std::string& field) {
  require(std::isfinite(x), field, "must be a finite number (got " + format_double(x) + ")");
}
void positive(double x, const std::string& field) {
  finite(x, field);
  require(x > 0, field, "must be > 0 (got " + format_double(x) + ")");
}
void non_negative(double x, const std::string& field) {
  finite(x, field);
  require(x >= 0, field, "must be >= 0 (got " + format_double(x) + ")");
}
void finite(const Vec3<double>& v, const std::string& field) {
  for (int i = 0; i < 3; ++i) finite(v[i], at(field, i));
}
void non_negative(const Vec3<double>& v, const std::string& field) {
  for (int i = 0; i < 3; ++i) non_negative(v[i], at(field, i));
}
void at_least(long x, long lo, const std::string& field) {
  require(x >= lo, field, "must be >= " + std::to_string(lo) + " (got " + std::to_string(x) + ")");
}
// A relative deviation ×(1 ± d): d = 1 would allow a zero mass.
void fraction(double x, const std::string& field) {
  finite(x, field);
  require(x >= 0 && x < 1, field, "must be in [0, 1) (got " + format_double(x) + ")");
}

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
}

void validate(const sim::Scenario& c, const std::string& path) {
  require(is_simple_name(c.name), path + ".name",
          "must be a non-empty name of letters, digits, '-' or '_' (got \"" + c.name + "\")");
  positive(c.duration, path + ".duration");
  finite(c.q0, path + ".q0");
  finite(c.qd0, path + ".qd0");
  control::validate(c.trajectory, path + ".trajectory");
  control::validate(c.disturbance, path + ".disturbance");
}

std::string scenario_names(const std::vector<sim::Scenario>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s.name;
  return out;
}

void validate(const sim::MonteCarloConfig& c, const std::vector<sim::Scenario>& scenarios, const std::string& path) {
  bool found = false;
  for (const auto& s : scenarios) found = found || s.name == c.scenario;
  require(found, path + ".scenario",
          "unknown scenario \"" + c.scenario + "\" (defined: " + scenario_names(scenarios) + ")");
  at_least(c.runs, 1, path + ".runs");
  non_negative(c.q0_spread, path + ".q0_spread");
  fraction(c.parameter_deviation, path + ".parameter_deviation");
  at_least(c.threads, 0, path + ".threads");
}

void validate(const proofs::Region& c, const std::string& path) {
  finite(c.q_lo, path + ".q_lo");
  finite(c.q_hi, path + ".q_hi");
  for (int i = 0; i < 3; ++i)
    require(c.q_lo[i] <= c.q_hi[i], at(path + ".q_lo", i),
            "must be <= " + at(path + ".q_hi", i) + " (got " + format_double(c.q_lo[i]) + " > " +
                format_double(c.q_hi[i]) + ")");
  non_negative(c.qd_max, path + ".qd_max");
  non_negative(c.e_max, path + ".e_max");
  non_negative(c.ed_max, path + ".ed_max");
  non_negative(c.qdd_des_max, path + ".qdd_des_max");
  non_negative(c.fext_max, path + ".fext_max");
  fraction(c.parameter_deviation, path + ".parameter_deviation");
}

void validate(const proofs::ProofConfig& c, const std::string& path) {
  at_least(c.starts, 1, path + ".starts");
  at_least(c.samples, 1, path + ".samples");
  at_least(c.max_iterations, 1, path + ".max_iterations");
  positive(c.tolerance, path + ".tolerance");
  positive(c.orthant_margin, path + ".orthant_margin");
  positive(c.identity_tolerance, path + ".identity_tolerance");
}

}  // namespace

void validate(const Study& s) {
  require(!s.name.empty(), "name", "must not be empty (it names the study in reports)");
  model::validate(s.plant.params, "plant");
  control::validate(s.controller, "controller");  // includes controller.nominal
  validate(s.integrator, "integrator");
  require(!s.scenarios.empty(), "scenarios", "at least one [[scenarios]] entry is required");
  std::map<std::string, int> first;
  for (int i = 0; i < static_cast<int>(s.scenarios.size()); ++i) {
    const std::string path = at("scenarios", i);
    validate(s.scenarios[i], path);
    const auto [it, fresh] = first.emplace(s.scenarios[i].name, i);
    require(fresh, path + ".name",
            "duplicate scenario name \"" + s.scenarios[i].name + "\" (also scenarios[" + std::to_string(it->second) +
                "])");
  }
  validate(s.monte_carlo, s.scenarios, "monte_carlo");
  validate(s.region, "region");
  validate(s.proof, "proof");
  certify::validate(s.certify, "certify");
  at_least(s.properties.cases, 1, "properties.cases");
}

}  // namespace afsmc::study
