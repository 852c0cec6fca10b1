// afsmc simulate: one closed-loop run (or a Monte Carlo campaign) of a configured scenario, with its
// status and metrics as text or JSON, and the time series (or the per-run table) as CSV.
// Exit code: 0 when the run (every run) ended ok; 3 when a single run ended on the plant's mass matrix
// (singular/indefinite/non-finite M: the model cannot be evaluated there); 1 for any other failed run.
// A Monte Carlo campaign shards: `--shard K/N --out part.json` runs every N-th run (campaign/campaign.hpp),
// `afsmc merge` joins the parts, `--from merged.json` prints what the unsharded campaign prints.
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "campaign/campaign_part.hpp"
#include "campaign/collect.hpp"
#include "cli/campaign_steps.hpp"
#include "cli/command.hpp"
#include "cli/common_options.hpp"
#include "cli/load_study.hpp"
#include "cli/parse_vector.hpp"
#include "common/errors.hpp"
#include "common/file_io.hpp"
#include "common/limits.hpp"
#include "common/progress.hpp"
#include "common/shard.hpp"
#include "control/law_registry.hpp"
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
  std::string shard;                       // "K/N" with --monte-carlo: run every N-th run, write the part to `out`
  std::string out;
  std::string from;    // a merged Monte Carlo campaign (afsmc merge) to print instead of running
  bool quiet = false;  // no progress on stderr
};

std::vector<std::string> controller_names() {
  std::vector<std::string> names;
  for (const auto& [kind, name] : control::kControllerKindNames) names.emplace_back(name);
  return names;
}

control::ControllerKind parse_kind(const std::string& name) {
  for (const auto& [kind, n] : control::kControllerKindNames)
    if (name == n) return kind;
  std::string expected;
  for (const std::string& n : controller_names()) expected += (expected.empty() ? "" : ", ") + n;
  throw InputError("--controller", "unknown controller '" + name + "' (expected one of " + expected + ")");
}

// Through a temporary file renamed when complete: never a truncated CSV (a full disk), as merge, gate and
// baseline write.
void write_csv_file(const std::string& path, const std::function<void(std::ostream&)>& write) {
  write_file_atomically(path, write);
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
  if (!o.csv.empty()) check_writable(o.csv);  // exit 4 now, not after the run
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

int print_campaign(const SimulateOptions& o, const study::Study& s, const sim::Scenario& sc,
                   const control::ControllerConfig& cc, const sim::MonteCarloConfig& mc,
                   const sim::MonteCarloResult& r);

// The campaign's study: the one given, with the runs, the scenario and the controller asked for.
study::Study campaign_of(const SimulateOptions& o, study::Study s, const sim::Scenario& sc,
                         const control::ControllerConfig& cc) {
  s.monte_carlo.runs = static_cast<int>(parse_integer(*o.monte_carlo, "--monte-carlo", 1, limits::kMaxMonteCarloRuns));
  s.monte_carlo.scenario = sc.name;
  s.controller = cc;
  return s;
}

int run_campaign(const SimulateOptions& o, const study::Study& given, const sim::Scenario& sc,
                 const control::ControllerConfig& cc) {
  const study::Study s = campaign_of(o, given, sc, cc);
  const sim::MonteCarloConfig& mc = s.monte_carlo;
  if (!o.shard.empty()) {
    if (!o.csv.empty() || o.json) throw InputError("--shard", "writes a part file only: drop --csv and --json");
    if (o.out.empty()) throw InputError("--shard", "needs --out, the part file to write");
    return write_shard("simulate", "monte-carlo", s, campaign_options(o.config, false, false), {}, o.shard, o.out,
                       "runs", "print");
  }
  if (!o.csv.empty()) check_writable(o.csv);
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  ProgressReporter reporter(std::cerr, ProgressReporter::wanted(o.quiet));
  const sim::MonteCarloResult r =
      sim::run_monte_carlo(plant, cc, sc, s.integrator, mc, s.plant.torque_limit, {}, reporter.callback());
  reporter.clear();
  return print_campaign(o, s, sc, cc, mc, r);
}

// The campaign's runs as the merged part holds them, each run's draw recomputed from its index (and its
// seed checked against the one the part records).
int simulate_from(const SimulateOptions& o) {
  if (!o.config.empty() || !o.scenario.empty() || !o.controller.empty() || o.monte_carlo || !o.shard.empty() ||
      !o.out.empty())
    throw InputError("--from",
                     "takes the configuration, scenario, controller and runs from the campaign file: drop --config, "
                     "--scenario, --controller, --monte-carlo, --shard and --out");
  if (!o.csv.empty()) check_writable(o.csv);
  const campaign::CampaignPart part = campaign::read_merged_part(o.from, "monte-carlo");
  const study::Study s = campaign::campaign_study(part.header);
  const sim::Scenario& sc = study::find_scenario(s, s.monte_carlo.scenario, "monte_carlo.scenario");
  sim::MonteCarloResult r;
  for (int i = 0; i < s.monte_carlo.runs; ++i) {
    const std::string key = campaign::monte_carlo_unit_key(i);
    const auto it = part.units.data.find(key);
    if (it == part.units.data.end()) throw InputError(o.from, "has no unit \"" + key + "\"");
    sim::MonteCarloRun run = campaign::monte_carlo_run_from_json(it->second, key);
    const std::uint64_t recorded = run.draw.seed;
    run.draw = sim::draw_run(s.plant.params, sc, s.monte_carlo, i);
    if (run.index != i || run.draw.seed != recorded)
      throw InputError("units." + key, "is not run " + std::to_string(i) + " of this campaign (index or seed differs)");
    r.runs.push_back(std::move(run));
  }
  r.summary = sim::summarise(r.runs);
  return print_campaign(o, s, sc, s.controller, s.monte_carlo, r);
}

int print_campaign(const SimulateOptions& o, const study::Study& s, const sim::Scenario& sc,
                   const control::ControllerConfig& cc, const sim::MonteCarloConfig& mc,
                   const sim::MonteCarloResult& r) {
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
  if (!o.from.empty()) return simulate_from(o);
  if (o.scenario.empty()) throw InputError("--scenario", "is required (or --from a merged Monte Carlo campaign)");
  if ((!o.shard.empty() || !o.out.empty()) && !o.monte_carlo)
    throw InputError("--shard", "shards a Monte Carlo campaign: give --monte-carlo N");
  if (!o.out.empty() && o.shard.empty()) throw InputError("--out", "is the part file of --shard: give --shard K/N");
  const study::Study s = load_study(o.config);
  const sim::Scenario& sc = study::find_scenario(s, o.scenario, "--scenario");
  control::ControllerConfig cc = s.controller;
  if (!o.controller.empty()) cc.kind = parse_kind(o.controller);
  return o.monte_carlo ? run_campaign(o, s, sc, cc) : run_single(o, s, sc, cc);
}

}  // namespace

void add_simulate_command(CLI::App& app, Action& action) {
  auto [sub, opts] =
      add_study_command(app, action, "simulate",
                        "Simulate a configured scenario in closed loop (RK4 or CVODE); exit 0 ok, 3 plant M "
                        "singular/indefinite, 1 any other failure",
                        run_simulate);
  sub->add_option("--scenario", opts->scenario, "scenario name (see `afsmc config`); required unless --from");
  sub->add_option("--controller", opts->controller,
                  "override the study's controller: afsmc, smc, ctc or a registered law (docs/controllers.md)")
      ->check(CLI::IsMember(controller_names()));
  sub->add_option("--csv", opts->csv, "write the time series (with --monte-carlo: one row per run) to this CSV file");
  add_json_flag(*sub, opts->json, "status and per-joint metrics");
  sub->add_option("--monte-carlo", opts->monte_carlo, "run N seeded perturbed runs (the study's [monte_carlo])");
  add_campaign_options(*sub, {&opts->shard, &opts->out, &opts->from, nullptr},
                       {"simulate", "the --monte-carlo runs (every N-th)", "print"});
  add_quiet_flag(*sub, opts->quiet);
}

}  // namespace afsmc::cli
