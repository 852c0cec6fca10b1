// afsmc simulate: one closed-loop run (or a Monte Carlo campaign) of a configured scenario, with its
// status and metrics as text or JSON, and the time series (or the per-run table) as CSV.
// Exit code: 0 when the run (every run) ended ok; 3 when a single run ended on the plant's mass matrix
// (singular/indefinite/non-finite M: the model cannot be evaluated there); 1 for any other failed run.
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cli/command.hpp"
#include "cli/parse_vector.hpp"
#include "common/errors.hpp"
#include "common/limits.hpp"
#include "common/progress.hpp"
#include "simulation/metrics.hpp"
#include "simulation/monte_carlo.hpp"
#include "simulation/result_io.hpp"
#include "simulation/run_exit_code.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"

namespace afsmc::cli {
namespace {

struct SimulateOptions {
  std::string config;  // empty: the built-in default
  std::string scenario;
  std::string controller;  // empty: the study's
  std::string csv;
  bool json = false;
  std::optional<std::string> monte_carlo;  // absent: a single run; parsed strictly (parse_vector.hpp)
  bool quiet = false;                      // no progress on stderr
};

control::ControllerKind parse_kind(const std::string& name) {
  if (name == "afsmc") return control::ControllerKind::Afsmc;
  if (name == "smc") return control::ControllerKind::Smc;
  if (name == "ctc") return control::ControllerKind::Ctc;
  throw InputError("--controller", "unknown controller '" + name + "' (expected afsmc, smc or ctc)");
}

void write_csv_file(const std::string& path, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw IoError("cannot open " + path + " for writing");
  write(out);
  out.flush();
  if (!out) throw IoError("cannot write " + path);
}

nlohmann::json header_json(const study::Study& s, const sim::Scenario& sc, const control::ControllerConfig& cc) {
  return {{"study", s.name},
          {"scenario", sc.name},
          {"plant", model::to_string(s.plant.variant)},
          {"controller", control::to_string(cc.kind)},
          {"law", control::to_string(cc.law)},
          {"switching", control::to_string(cc.switching.kind)},
          {"nominal", model::to_string(cc.nominal_variant)},
          {"mode", s.integrator.mode == sim::Mode::SampledData ? "sampled-data" : "continuous"},
          {"sample_time", s.integrator.sample_time}};
}

void print_header(std::ostream& os, const nlohmann::json& h) {
  os << "study " << h["study"].get<std::string>() << ", scenario " << h["scenario"].get<std::string>() << ": plant "
     << h["plant"].get<std::string>() << "; controller " << h["controller"].get<std::string>() << " (law "
     << h["law"].get<std::string>() << ", switching " << h["switching"].get<std::string>() << ", nominal "
     << h["nominal"].get<std::string>() << "); " << h["mode"].get<std::string>() << "\n";
}

void print_metrics(std::ostream& os, const sim::Metrics& m) {
  os << std::left << std::setw(26) << "metric" << std::right;
  for (int j = 1; j <= 3; ++j) os << std::setw(14) << ("joint " + std::to_string(j));
  os << "\n";
  for (const sim::JointMetricField& f : sim::joint_metric_fields()) {
    os << std::left << std::setw(26) << f.name << std::right;
    for (std::size_t j = 0; j < 3; ++j) os << std::setw(14) << std::setprecision(6) << m.joint[j].*f.value;
    os << "\n";
  }
  os << "V = ½sᵀMs increased in " << m.lyapunov_increases << " of " << m.lyapunov_intervals_outside
     << " sample intervals outside the boundary layer\n";
  if (!m.complete) os << "metrics INCOMPLETE: they cover the run up to its failure only\n";
}

int run_single(const SimulateOptions& o, const study::Study& s, const sim::Scenario& sc,
               const control::ControllerConfig& cc) {
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  sim::SimulationResult r = sim::run_scenario(plant, cc, sc, s.integrator, s.plant.torque_limit);
  const sim::Metrics m = sim::compute_metrics_or_fail(r, sim::boundary_layer(cc));
  if (!o.csv.empty()) write_csv_file(o.csv, [&](std::ostream& os) { sim::write_series_csv(os, r.series); });
  const nlohmann::json header = header_json(s, sc, cc);
  if (o.json) {
    nlohmann::json j = header;
    j.update(sim::to_json(r, m));
    std::cout << j.dump(2) << "\n";
  } else {
    print_header(std::cout, header);
    std::cout << "status: " << (r.ok() ? "ok" : r.message.c_str()) << "\n";
    print_metrics(std::cout, m);
  }
  return sim::exit_code(r.status);
}

int run_campaign(const SimulateOptions& o, const study::Study& s, const sim::Scenario& sc,
                 const control::ControllerConfig& cc) {
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  sim::MonteCarloConfig mc = s.monte_carlo;
  mc.runs = static_cast<int>(parse_integer(*o.monte_carlo, "--monte-carlo", 1, limits::kMaxMonteCarloRuns));
  mc.scenario = sc.name;
  ProgressReporter reporter(std::cerr, ProgressReporter::wanted(o.quiet));
  const sim::MonteCarloResult r =
      sim::run_monte_carlo(plant, cc, sc, s.integrator, mc, s.plant.torque_limit, {}, reporter.callback());
  reporter.clear();
  if (!o.csv.empty()) write_csv_file(o.csv, [&](std::ostream& os) { sim::write_runs_csv(os, r.runs); });
  const nlohmann::json header = header_json(s, sc, cc);
  if (o.json) {
    nlohmann::json j = header;
    j["monte_carlo"] = {{"seed", mc.seed},
                        {"q0_spread", {mc.q0_spread[0], mc.q0_spread[1], mc.q0_spread[2]}},
                        {"parameter_deviation", mc.parameter_deviation},
                        {"random_disturbance", mc.random_disturbance}};
    j.update(sim::to_json(r));
    std::cout << j.dump(2) << "\n";
  } else {
    print_header(std::cout, header);
    const sim::MonteCarloSummary& sum = r.summary;
    std::cout << "monte carlo: " << sum.runs << " runs (seed " << mc.seed << "), " << sum.complete << " ok, "
              << sum.failures << " failed;";
    for (const auto& [status, n] : sum.by_status) std::cout << " " << status << " " << n;
    std::cout << "\nstatistics over the " << sum.complete << " runs that ended ok (mean / max):\n";
    for (const sim::MetricStatistics& m : sum.metrics) {
      std::cout << std::left << std::setw(26) << m.name << std::right;
      for (std::size_t j = 0; j < 3; ++j) {
        std::cout << std::setw(12) << std::setprecision(5) << m.mean[j] << " /" << std::setw(11) << m.max[j];
        if (m.undefined[j] > 0) std::cout << " (" << m.undefined[j] << " undefined)";
      }
      std::cout << "\n";
    }
    std::cout << "V monotone outside the boundary layer in " << sum.lyapunov_monotone << " of " << sum.complete
              << " ok runs\n";
  }
  return r.summary.failures == 0 ? kExitOk : kExitRejected;
}

int run_simulate(const SimulateOptions& o) {
  const study::Study s = study::load_study_or_default(o.config);
  const sim::Scenario& sc = study::find_scenario(s, o.scenario, "--scenario");
  control::ControllerConfig cc = s.controller;
  if (!o.controller.empty()) cc.kind = parse_kind(o.controller);
  return o.monte_carlo ? run_campaign(o, s, sc, cc) : run_single(o, s, sc, cc);
}

}  // namespace

void add_simulate_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<SimulateOptions>();
  auto* sub = app.add_subcommand("simulate",
                                 "Simulate a configured scenario in closed loop (RK4 or CVODE); exit 0 ok, 3 plant M "
                                 "singular/indefinite, 1 any other failure");
  sub->add_option("--config", opts->config, "study TOML file (default: the built-in default = configs/default.toml)");
  sub->add_option("--scenario", opts->scenario, "scenario name (see `afsmc config`)")->required();
  sub->add_option("--controller", opts->controller, "override the study's controller: afsmc, smc or ctc")
      ->check(CLI::IsMember({"afsmc", "smc", "ctc"}));
  sub->add_option("--csv", opts->csv, "write the time series (with --monte-carlo: one row per run) to this CSV file");
  sub->add_flag("--json", opts->json, "print status and per-joint metrics as JSON");
  sub->add_option("--monte-carlo", opts->monte_carlo, "run N seeded perturbed runs (the study's [monte_carlo])");
  sub->add_flag("--quiet", opts->quiet, "no progress line on stderr (shown only on a terminal anyway)");
  sub->callback([opts, &action] { action = [opts] { return run_simulate(*opts); }; });
}

}  // namespace afsmc::cli
