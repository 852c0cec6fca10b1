// afsmc reach: "how far can it reach?". The least switching gains K whose certified
// forward-invariant set contains a scenario's initial state (certify/gain_search.hpp), then the scenario
// simulated at the study's K and at the K found: peak torque, settling time, entry time into the set.
// Exit 0 when a K was found and certified, 1 when not (INCONCLUSIVE), 2 on bad input.

#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "campaign/study_systems.hpp"
#include "certify/entry_time.hpp"
#include "certify/gain_search.hpp"
#include "cli/command.hpp"
#include "cli/common_options.hpp"
#include "cli/load_study.hpp"
#include "cli/parse_vector.hpp"
#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "common/progress.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"

namespace afsmc::cli {
namespace {

struct ReachOptions {
  std::string config;
  std::string scenario = "constant";
  bool json = false;
  bool quiet = false;
  std::optional<std::string> cap, steps, max_boxes;  // parsed strictly (parse_vector.hpp)
};

// The scenario at gains K: its peak torque, settling and reaching times, and when it enters B*.
void add_simulated(Evidence& e, const std::string& prefix, const study::Study& s, const sim::Scenario& sc,
                   const Vec3<double>& K, const certify::TrajectorySet& set) {
  control::ControllerConfig c = s.controller;
  c.switching.K = K;
  sim::SimulationResult run = sim::run_scenario(model::Model<double>(s.plant.variant, s.plant.params), c, sc,
                                                s.integrator, s.plant.torque_limit);
  const sim::Metrics m = sim::compute_metrics_or_fail(run, sim::boundary_layer(c));
  e.notes.push_back(prefix + ": simulated " + sc.name + " (" + sim::to_string(run.status) + ")");
  if (!run.ok() || !m.complete) {
    e.figures[prefix + ".complete"] = 0.0;
    return;
  }
  e.figures[prefix + ".complete"] = 1.0;
  e.figures[prefix + ".entry_time"] = certify::entry_time(run.series, set);
  for (int i = 0; i < 3; ++i) {
    const std::string j = ".joint" + std::to_string(i + 1);
    e.figures[prefix + ".peak_torque" + j] = m.joint[i].peak_torque;
    e.figures[prefix + ".settling_time" + j] = m.joint[i].settling_time;  // NaN: never settled (metrics.hpp)
    e.figures[prefix + ".reaching_time" + j] = m.joint[i].reaching_time;
  }
}

void print_reach(const study::Study& s, const certify::GainSearch& g) {
  const Evidence& e = g.evidence;
  std::cout << "afsmc reach: study \"" << s.name << "\"\n"
            << std::left << std::setw(13) << to_string(e.verdict) << std::setw(16) << e.id << std::setw(11)
            << to_string(e.strength) << e.worst_label << " = " << std::setprecision(6) << e.worst << "\n"
            << "    claim: " << e.claim << "\n    region: " << e.region << "\n";
  for (const auto& n : e.notes) std::cout << "    " << n << "\n";
  std::cout << "figures:\n";
  for (const auto& [k, v] : e.figures) std::cout << "    " << k << " = " << std::setprecision(8) << v << "\n";
}

int run_reach(const ReachOptions& o) {
  const study::Study s = load_study(o.config);
  const sim::Scenario& sc = study::find_scenario(s, o.scenario);
  if (sc.trajectory.kind != control::TrajectoryKind::Constant)
    throw InputError("--scenario", "needs a scenario with a constant target (trajectory.kind = \"constant\"); \"" +
                                       sc.name + "\" has another kind");
  certify::GainSearchOptions opt;
  if (o.cap) opt.cap = static_cast<double>(parse_integer(*o.cap, "--cap", 1, 1000000000));
  if (o.max_boxes) opt.max_boxes = static_cast<long>(parse_integer(*o.max_boxes, "--max-boxes", 1, 100000000));
  opt.sample_time = s.integrator.sample_time;
  opt.continuous = s.integrator.mode == sim::Mode::Continuous;
  if (o.steps) opt.bisection_steps = static_cast<int>(parse_integer(*o.steps, "--steps", 0, 30));
  const Vec3<double> fext =
      sc.disturbance.kind == control::DisturbanceKind::None ? Vec3<double>::Zero() : sc.disturbance.amplitude;
  const proofs::ProofSystem sys = campaign::proof_system(s);
  ProgressReporter reporter(std::cerr, ProgressReporter::wanted(o.quiet));
  certify::GainSearch g = certify::search_gains(sys, s.certify, sc.trajectory.target, sc.q0, sc.qd0, fext, opt,
                                                reporter.stage_callback(), reporter.callback());
  reporter.clear();
  add_simulated(g.evidence, "study_K", s, sc, s.controller.switching.K, g.set);
  if (g.found) add_simulated(g.evidence, "found_K", s, sc, g.gains, g.set);
  if (o.json) {
    nlohmann::json j;
    j["study"] = s.name;
    j["scenario"] = sc.name;
    j["evidence"] = g.evidence;
    std::cout << j.dump(2) << "\n";
  } else {
    print_reach(s, g);
  }
  return g.evidence.verdict == Verdict::Pass ? kExitOk : kExitRejected;
}

}  // namespace

void add_reach_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_study_command(
      app, action, "reach",
      "Search the least switching gains K whose certified invariant set contains a scenario's initial state",
      run_reach);
  sub->add_option("--scenario", opts->scenario, "a scenario with a constant target (default: constant)");
  sub->add_option("--cap", opts->cap, "search K_i up to this multiple of the study's K_i, an integer (default 100000)");
  sub->add_option("--steps", opts->steps, "geometric bisections per joint after the bracket (default 6)");
  sub->add_option("--max-boxes", opts->max_boxes,
                  "enclosures per branch-and-bound run (default 400000; the study's certify.max_boxes is not used)");
  add_json_flag(*sub, opts->json);
  add_quiet_flag(*sub, opts->quiet);
}

}  // namespace afsmc::cli
