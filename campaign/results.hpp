#pragma once
// Everything one stability report shows, gathered by collect() (campaign/collect.hpp) and only rendered
// (markdown.hpp) or judged (gate.hpp) afterwards. All judgements arrive as afsmc::Evidence from the
// component that made them; the scenario runs carry their series for the figures and CSV data.
// Deterministic content only: wall-clock timings live in Timings, outside Results, so that the same
// configuration and seeds give the same Results (and the same report bytes).
#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "campaign/monte_carlo_comparison.hpp"
#include "common/evidence.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/metrics.hpp"
#include "simulation/monte_carlo.hpp"
#include "study/study.hpp"
#include "tuning/tune.hpp"

namespace afsmc::campaign {

// A list of evidence with its place in the report. `gating`: the gate judges it (a FAIL or an
// INCONCLUSIVE here rejects a change); otherwise it is shown for information only (e.g. the checks
// of the printed reference model behind the errata, or the paper's performance claims).
struct EvidenceGroup {
  std::string key;    // stable identifier: "model.plant", "obligations", "properties", ...
  std::string title;  // shown as a heading
  bool gating = true;
  std::vector<Evidence> items;
};

// The widths of a run's validated enclosure over time (campaign/enclosures.hpp), for its figure.
struct EnclosureSeries {
  std::string scenario;
  bool complete = false;
  std::vector<double> t;
  std::array<std::vector<double>, 6> width;  // q1, q2, q3, q̇1, q̇2, q̇3
};

// One closed-loop run: one scenario under one controller kind.
struct ScenarioRun {
  std::string scenario;       // Scenario::name
  std::string controller;     // "afsmc", "smc" or "ctc"
  bool under_test = false;    // the study's own controller (the others are the comparison baselines)
  std::string paper_figures;  // the figures of Section 4 it reproduces: "3-4" (constant target), "5-6"
                              // (uncertain trajectory) or "" (a scenario the paper does not show)
  std::string status;         // sim::to_string(RunStatus)
  std::string message;        // the run's message ("ok" or what went wrong and when)
  bool ok = false;
  double end_time = 0.0;
  sim::Metrics metrics;
  std::vector<sim::Sample> series;  // the full output grid (figures, CSV); not in results.json
  Vec3<double> torque_limit = Vec3<double>::Constant(std::numeric_limits<double>::infinity());  // actuators
};

// The Monte Carlo campaign around one scenario (simulation/monte_carlo.hpp), as summarised there.
struct MonteCarloReport {
  bool ran = false;
  std::string scenario;
  sim::MonteCarloConfig config;
  sim::MonteCarloSummary summary;
  std::vector<std::string> failures;  // "run i (seed s): status: message", in run order
};

// What makes the run reproducible: all deterministic (no clock, no host name).
struct Reproducibility {
  std::string study_name;
  std::string config_source;   // the --config path as given, or "built-in default"
  std::string config_hash;     // FNV-1a 64 (hex) of study::to_toml() of the configuration as loaded
  std::string effective_hash;  // the same of the configuration actually run (differs in quick mode)
  bool quick = false;          // --quick: fewer samples, starts, cases and runs (see `effective_changes`)
  std::vector<std::string> effective_changes;   // "proof.starts: 8 -> 2", ...
  std::map<std::string, std::uint64_t> seeds;   // every seed used, by the configuration key it comes from
  std::map<std::string, std::string> versions;  // library / compiler versions from their headers' macros
  std::string afsmc_version;                    // the project version (CMake project())
  std::string git_commit;                       // `git rev-parse HEAD` of the source tree, "unknown", or "not recorded"
};

struct Results {
  study::Study study;  // the configuration actually run (after --quick)
  std::string study_name;
  std::string study_description;
  std::string controller;     // "afsmc", "smc" or "ctc": the controller under test
  std::string law;            // "printed" or "derived"
  std::string switching;      // "sign", "sat" or "tanh"
  std::string plant_variant;  // "printed" or "lagrangian"
  std::string nominal_variant;
  std::vector<EvidenceGroup> groups;  // in report order (see collect.hpp for the keys)
  std::vector<ScenarioRun> runs;      // every scenario x {afsmc, smc, ctc}
  // The baselines (smc, ctc) again, their actuators limited to the AFSMC's own peak torque in that scenario
  // (joint by joint, and never above plant.torque_limit): the comparison at equal actuator limits.
  std::vector<ScenarioRun> equal_torque_runs;
  std::vector<EnclosureSeries> enclosures;  // the scenario runs' enclosures (empty: not run)
  MonteCarloReport monte_carlo;
  // The controller under test against each baseline over the Monte Carlo draws (empty: not run).
  std::vector<MonteCarloComparison> monte_carlo_comparison;
  // The search over the unstated parameters ([tuning], group "tuning"); empty when it did not run.
  std::optional<tuning::TuneResult> tuning;
  Reproducibility repro;

  // nullptr when absent.
  const EvidenceGroup* group(const std::string& key) const;
  EvidenceGroup* group(const std::string& key);
  const Evidence* find(const std::string& evidence_id) const;  // first match over every group
  const ScenarioRun* run(const std::string& scenario, const std::string& controller) const;
};

// The verdict of everything gating: combine() over the gating groups; INCONCLUSIVE when a gating group
// is empty (a check that did not run) or there is none.
Verdict overall_gating(const Results& r);

// Wall-clock seconds per step of collect(), in the order they ran. Never part of Results.
struct Timings {
  std::vector<std::pair<std::string, double>> steps;  // each step's own wall time (steps may overlap)
  double wall = 0.0;                                  // the whole collect(), start to end
  double total() const;                               // = wall when set, else the sum of the steps
};

}  // namespace afsmc::campaign
