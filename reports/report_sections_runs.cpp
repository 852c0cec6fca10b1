#include <algorithm>
#include <cmath>
#include <map>

#include "campaign/groups.hpp"
#include "common/text_format.hpp"
#include "control/law_registry.hpp"
#include "control/validate.hpp"
#include "reports/figures.hpp"
#include "reports/markdown_blocks.hpp"
#include "reports/report_sections.hpp"

namespace afsmc::reports::sections {

using namespace md;

namespace {

// The unit of a per-joint metric, joint 1 (revolute) / joints 2-3 (prismatic).
std::string unit_of(const std::string& metric) {
  static const std::map<std::string, std::string> units{{"iae", "[rad s / m s]"},
                                                        {"ise", "[rad^2 s / m^2 s]"},
                                                        {"itae", "[rad s^2 / m s^2]"},
                                                        {"step_size", "[rad / m]"},
                                                        {"settling_time", "[s]"},
                                                        {"overshoot_pct", "[% of the step]"},
                                                        {"steady_state_error", "[rad / m]"},
                                                        {"max_error_after_settling", "[rad / m]"},
                                                        {"reaching_time", "[s]"},
                                                        {"peak_torque", "[N m / N]"},
                                                        {"rms_torque", "[N m / N]"},
                                                        {"control_energy", "[N^2 m^2 s / N^2 s]"},
                                                        {"chattering", "[N m / N]"}};
  const auto it = units.find(metric);
  return it == units.end() ? "" : " " + it->second;
}

std::string metrics_table(const campaign::ScenarioRun& run) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& f : sim::joint_metric_fields()) {
    std::vector<std::string> row{md_escape(f.name + unit_of(f.name))};
    for (const auto& j : run.metrics.joint) row.push_back(fmt_num(j.*f.value));
    rows.push_back(row);
  }
  return table({"metric", "joint 1", "joint 2", "joint 3"}, rows);
}

}  // namespace

std::string scenarios_section(const campaign::Results& r, const campaign::RenderOptions& o) {
  std::string s = heading(2, "Closed-loop scenarios");
  s += "Each scenario of the study under the controller under test (" + md_code(r.controller) + "), simulated by " +
       (r.study.integrator.method == sim::Method::Rk4
            ? "fixed-step RK4 (" + std::to_string(r.study.integrator.rk4_substeps) + " step(s) per sample)"
            : std::string("CVODE")) +
       (r.group(campaign::groups::kEnclosures)
            ? " and enclosed (section " + link("Validated enclosures of the runs", "validated-enclosures-of-the-runs") +
                  ")"
            : std::string()) +
       "; figures reproduce the paper's Figures 3-6 and add what the paper does not show "
       "(torques, s, V, lambda). The CSV data hold every " +
       std::to_string(o.csv_every) +
       "-th sample (and the last) of each run; `afsmc simulate --csv` writes every sample. The SVG figures are drawn "
       "by afsmc itself (reports/svg_plot.hpp, no plotting program), so they are always there.\n\n";
  for (const auto& sc : r.study.scenarios) {
    const campaign::ScenarioRun* run = nullptr;
    for (const auto& x : r.runs)
      if (x.scenario == sc.name && x.under_test) run = &x;
    s += heading(3, "Scenario " + sc.name);
    if (!sc.description.empty()) s += md_escape(sc.description) + "\n\n";
    if (!run) {
      s += "Not run.\n\n";
      continue;
    }
    s += "Status " + md_code(run->status) + ": " + md_escape(run->message) + " (end time " + fmt_num(run->end_time) +
         " s, " + std::to_string(run->series.size()) + " samples). V = 1/2 s^T M s increased on " +
         std::to_string(run->metrics.lyapunov_increases) + " of " +
         std::to_string(run->metrics.lyapunov_intervals_outside) +
         " sample intervals that started outside the boundary layer. Data: [" + run_csv_file(*run) + "](" +
         run_csv_file(*run) + ").\n\n";
    s += metrics_table(*run);
    for (const auto& f : run_figures(*run)) s += figure_md(f);
  }
  return s;
}

// ", and <description> (`name`: <law>, lambda = ..., K_D = ...)" for each registered baseline (control/law.hpp).
std::string registered_baselines_text(const control::ControllerConfig& c) {
  std::string s;
  for (control::ControllerKind k : control::registered_baselines()) {
    const control::LawTraits* t = control::law_traits(k);
    if (const std::optional<std::string> why = control::baseline_refused(c, k)) {
      s += std::string(" (") + md_code(t->name) + " not compared: " + *why + ")";
      continue;
    }
    s += std::string(", and ") + t->description + " (" + md_code(t->name) + ": " + t->equation +
         ", lambda = " + fmt_vec3(c.lambda) + ", K_D = " + fmt_vec3(c.damping) + ")";
  }
  return s;
}

// The paired comparison over the Monte Carlo draws (campaign/monte_carlo_comparison.hpp).
std::string monte_carlo_comparison_text(const campaign::Results& r) {
  if (r.monte_carlo_comparison.empty()) return "";
  const auto& mc = r.study.monte_carlo;
  std::string s = "Over the Monte Carlo campaign: " + std::to_string(mc.runs) + " runs of " + md_code(mc.scenario) +
                  " (seed " + std::to_string(mc.seed) +
                  "), every controller on the same draws of initial state, plant parameters and disturbance "
                  "(configured actuators), paired run by run. IAE difference = " +
                  md_code(r.controller) +
                  " minus the baseline (negative: the controller under test tracks better), its mean with the 95 % "
                  "confidence interval of the mean (1.96 s / sqrt(n)), and the runs where the controller under "
                  "test's IAE is the lower:\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const campaign::MonteCarloComparison& c : r.monte_carlo_comparison) {
    std::string diff, wins, means;
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string sep = i == 0 ? "" : " / ";
      diff += sep + fmt_num(c.mean_difference[i]) + " +- " + fmt_num(c.half_width[i]);
      wins += sep + std::to_string(c.wins[i]);
      means += sep + fmt_num(c.mean_under_test[i]) + " vs " + fmt_num(c.mean_baseline[i]);
    }
    rows.push_back({md_code(c.baseline), std::to_string(c.paired), std::to_string(c.failed), means, diff,
                    wins + " of " + std::to_string(c.paired)});
  }
  s += table({"baseline", "paired runs", "runs not ok", "mean IAE, under test vs baseline [rad s, m s, m s]",
              "mean IAE difference +- 95 % CI", "runs the controller under test wins"},
             rows);
  return s;
}

std::string comparison_section(const campaign::Results& r) {
  std::string s = heading(2, "Controller comparison");
  s += "AFSMC against conventional SMC (constant lambda = " + fmt_vec3(r.study.controller.lambda) +
       ") and computed-torque PD (kp = " + fmt_vec3(r.study.controller.kp) +
       ", kd = " + fmt_vec3(r.study.controller.kd) + ")" + registered_baselines_text(r.study.controller) +
       ", each with this study's nominal model, switching and scenarios. Per joint as j1 / j2 / j3; settling and "
       "overshoot are the largest over the joints.\n\n";
  auto triple = [](const campaign::ScenarioRun& run, double sim::JointMetrics::*m) {
    return fmt_num(run.metrics.joint[0].*m) + " / " + fmt_num(run.metrics.joint[1].*m) + " / " +
           fmt_num(run.metrics.joint[2].*m);
  };
  auto largest = [](const campaign::ScenarioRun& run, double sim::JointMetrics::*m) {
    double x = 0.0;
    for (const auto& j : run.metrics.joint) x = std::isnan(j.*m) || std::isnan(x) ? std::nan("") : std::max(x, j.*m);
    return fmt_num(x);
  };
  std::vector<std::vector<std::string>> rows;
  for (const auto& run : r.runs)
    rows.push_back({md_code(run.scenario), md_code(run.controller) + (run.under_test ? " (under test)" : ""),
                    md_code(run.status), triple(run, &sim::JointMetrics::iae),
                    largest(run, &sim::JointMetrics::settling_time), largest(run, &sim::JointMetrics::overshoot_pct),
                    triple(run, &sim::JointMetrics::peak_torque), triple(run, &sim::JointMetrics::chattering)});
  s += table({"scenario", "controller", "status", "IAE [rad s, m s, m s]", "settling [s]", "overshoot [%]",
              "peak torque [N m, N, N]", "chattering (TV of tau) [N m, N, N]"},
             rows);
  s += "Settling: n/a when a joint never entered its 2 % band for good. Chattering: total variation of the torque "
       "over the run. IAE in rad s (joint 1) and m s (joints 2-3); torque in N m (joint 1) and N (joints 2-3).\n\n";
  if (!r.equal_torque_runs.empty()) {
    s += "At equal actuator limits: the baselines again, their torque saturated joint by joint at the AFSMC's own "
         "peak torque in the same scenario (a computed-torque controller that wins with many times the torque is "
         "not better at the same actuators):\n\n";
    std::vector<std::vector<std::string>> lrows;
    for (const auto& run : r.equal_torque_runs)
      lrows.push_back({md_code(run.scenario), md_code(run.controller), fmt_vec3(run.torque_limit), md_code(run.status),
                       triple(run, &sim::JointMetrics::iae), largest(run, &sim::JointMetrics::settling_time),
                       largest(run, &sim::JointMetrics::overshoot_pct), triple(run, &sim::JointMetrics::peak_torque)});
    s += table({"scenario", "controller", "torque limit [N m, N, N]", "status", "IAE [rad s, m s, m s]", "settling [s]",
                "overshoot [%]", "peak torque [N m, N, N]"},
               lrows);
  }
  s += monte_carlo_comparison_text(r);
  std::vector<std::string> done;
  for (const auto& run : r.runs) {
    if (std::find(done.begin(), done.end(), run.scenario) != done.end()) continue;
    done.push_back(run.scenario);
    s += figure_md(comparison_figure(r, run.scenario));
  }
  return s;
}

std::string monte_carlo_section(const campaign::Results& r) {
  std::string s = heading(2, "Monte Carlo robustness");
  const campaign::MonteCarloReport& mc = r.monte_carlo;
  if (!mc.ran) return s + "The Monte Carlo campaign did not run.\n\n";
  const auto& c = mc.config;
  s += "Scenario " + md_code(mc.scenario) + ", " + std::to_string(mc.summary.runs) + " runs (seed " +
       std::to_string(c.seed) + "): initial positions uniform in q0 +/- " + fmt_vec3(c.q0_spread) +
       ", plant masses and inertia x(1 +/- " + fmt_num(c.parameter_deviation) + ") against the fixed nominal model" +
       (c.random_disturbance ? ", seeded noise disturbance of the scenario's amplitude" : "") + ".\n\n";
  double upper = std::nan("");
  for (const auto& e : group_or_empty(r, campaign::groups::kMonteCarlo).items)
    if (auto it = e.figures.find("failure_rate_upper_95"); it != e.figures.end()) upper = it->second;
  s += std::to_string(mc.summary.complete) + " runs ended ok, " + std::to_string(mc.summary.failures) +
       " did not: " + "failure rate below " + fmt_num(100 * upper, 3) +
       " % with 95 % confidence (Clopper-Pearson upper bound over " + std::to_string(mc.summary.runs) + " runs; " +
       (upper > 0.05 ? "too few runs to bound it below 5 %" : "informative at the 5 % level") + "). " +
       std::to_string(mc.summary.lyapunov_monotone) +
       " complete runs had V non-increasing outside the boundary layer.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : mc.summary.metrics) {
    std::vector<std::string> row{md_escape(m.name + unit_of(m.name))};
    for (std::size_t i = 0; i < 3; ++i)
      row.push_back(fmt_num(m.mean[i]) + " [" + fmt_num(m.min[i]) + ", " + fmt_num(m.max[i]) + "]" +
                    (m.undefined[i] ? " (" + std::to_string(m.undefined[i]) + " undefined)" : ""));
    rows.push_back(row);
  }
  s += table({"metric: mean [min, max]", "joint 1", "joint 2", "joint 3"}, rows);
  if (!mc.failures.empty()) {
    s += "Runs that did not end ok:\n\n";
    for (const auto& f : mc.failures) s += "- " + md_escape(f) + "\n";
    s += "\n";
  }
  s += evidence_block(group_or_empty(r, campaign::groups::kMonteCarlo).items, r.repro.config_source);
  return s;
}

std::string reproducibility_section(const campaign::Results& r) {
  const auto& p = r.repro;
  std::string s = heading(2, "Reproducibility");
  s += "- study: " + md_code(p.study_name) + " from " + md_escape(p.config_source) + "\n";
  s += "- configuration hash (FNV-1a 64 of `afsmc config --print`): " + md_code(p.config_hash) + "\n";
  s += "- configuration actually run: " + md_code(p.effective_hash) +
       (p.quick ? " (quick mode)" : " (the same: no --quick)") + "\n";
  for (const auto& c : p.effective_changes) s += "  - " + md_escape(c) + "\n";
  s += "- seeds:\n";
  for (const auto& [k, v] : p.seeds) s += "  - " + md_code(k) + " = " + std::to_string(v) + "\n";
  s += "- afsmc-verify " + md_escape(p.afsmc_version) + ", git commit " + md_code(p.git_commit) + "\n";
  s += "- libraries (from their headers' version macros):\n";
  for (const auto& [k, v] : p.versions) s += "  - " + md_escape(k) + ": " + md_escape(v) + "\n";
  s += "- machine-readable: [results.json](results.json); the configuration: `afsmc config --config F --print`\n\n";
  s += heading(2, "Timings");
  s += "Wall-clock times vary from run to run, so `afsmc report` writes them to timings.md beside this file (not "
       "kept with the committed copy): this file stays byte-identical for the same configuration and seeds.\n";
  return s;
}

}  // namespace afsmc::reports::sections
