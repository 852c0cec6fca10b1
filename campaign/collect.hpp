#pragma once
// Runs every component on a study and gathers what the report shows (results.hpp). The components judge;
// collect() only calls them, in a fixed order, and files their evidence into groups:
//
//   key                        gating  what
//   model.plant                yes     structural checks of the plant model over the region's (q, q̇) box
//   model.nominal              yes     the same for the controller's nominal model
//   model.reference.printed    no      eq. (2) verbatim with the plant's parameters, over the model workspace
//   model.reference.lagrangian no        box (deciding evidence for the errata of eq. (2))
//   obligations                yes     proof obligations O5-O10 (proofs/; not gated, and not run, for CTC)
//   certificates               no      certified enclosures C.* (certify/), after the obligations whose searched
//                                      constants they bracket, then R.* (computed beside them: they need only the
//                                      study); not run without options.certificates or for CTC. The
//                                      gate judges them itself (gate.hpp: required ids, and every FAIL)
//   properties                 yes     the property suite (properties/), ids P.<layer>.<name>; the fuzzy
//                                      tuner checks are its layer P.fuzzy
//   scenarios                  yes     each scenario under the controller under test ran to its end
//   monte_carlo                yes     every Monte Carlo run ran to its end
//   errata                     no      fixed experiments that decide errata on the paper's own scope
//                                      (errata_experiments.hpp)
//   enclosures                 no      validated enclosures of the scenario runs (enclose/), with certificates
//                                      only; they upgrade entry_times and the Section 4 claims they decide
//   tuning                     no      the search over the unstated parameters (tuning/), not run without
//                                      options.tuning
//   claims                     no      the paper's Section 3-4 claims, judged on the numbers above
//
// Timings are returned beside the results, never inside them.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "campaign/results.hpp"
#include "certify/proof_log.hpp"
#include "common/progress.hpp"
#include "study/study.hpp"

namespace afsmc::campaign {

struct CampaignUnits;

struct CollectOptions {
  bool quick = false;                              // quick_study(): fewer samples, starts, cases and runs
  std::string config_source = "built-in default";  // shown in the report (the --config path as given)
  bool record_git_commit = true;                   // false: "not recorded" (committed copies of the report)
  std::ostream* progress = nullptr;                // one line per step as it starts (the CLI passes stderr)
  bool detailed_progress = false;                  // also every search of the obligations (the CLI: stderr is a tty)
  // Items done of total in the long steps (Ipopt starts, boxes, properties, Monte Carlo runs), from two
  // threads; its line is cleared (stage "") before each line on `progress`. The CLI: on a terminal only.
  ProgressFn counts;
  // Run the certificates (certify/, the [certify] budget). The CLI's --quick turns them off; the committed
  // report keeps them beside its quick settings (it must carry them).
  bool certificates = true;
  // Enclose the scenario runs (enclose/: group "enclosures") when the certificates run: validated enclosures
  // that certify the entry into B and the Section 4 claims they decide (campaign/enclosures.hpp).
  bool enclosures = true;
  // Run the tuning search ([tuning]; not gating: the gate and the baseline leave it out).
  bool tuning = true;
  bool monte_carlo_comparison = true;  // Section 5's paired comparison over the Monte Carlo draws (the report's)
  bool parallel = true;                // the obligations in a second thread beside the other steps
                                       // (same results either way; tests/test_campaign_determinism.cpp)
  // The one way to pass evidence computed earlier: every work unit of the campaign (campaign.hpp: the proof
  // chain, the trajectory sets, each property, each Monte Carlo run) taken from here, e.g. the merge of all
  // shards, instead of being run; the cheap steps run as usual. InputError ("units.<key>") when a unit is
  // missing or malformed; with units.partial only the units it holds are taken (nothing in the report
  // marks them: the committed report's staleness test passes its proof chain so).
  const CampaignUnits* units = nullptr;
  // The git commit to record instead of asking git (record_git_commit): the one the units were computed at.
  std::optional<std::string> git_commit;
  int workers = 0;  // worker processes of the Ipopt searches (0: one per core); the results do not depend on it
  // Every branch-and-bound run of the certificates computed here recorded as a proof log (certify/proof_log.hpp;
  // null: none). Runs taken from `units` or the overrides have no log.
  certify::ProofRecorder* recorder = nullptr;
};

struct Collected {
  Results results;
  Timings timings;
};

// The git commit the results record under these options.
std::string recorded_git_commit(const CollectOptions& o);

// Throws InputError naming the field for a configuration the components refuse.
Collected collect(const study::Study& study, const CollectOptions& options);

// The study that --quick runs: proof.starts ≤ 1, proof.samples ≤ 512, properties.cases ≤ 20,
// monte_carlo.runs ≤ 64 (enough for an informative failure-rate bound); the tuning search keeps its budget. `changes`
// receives one "key: old -> new" line per value changed.
study::Study quick_study(const study::Study& s, std::vector<std::string>* changes);

// The controllers every scenario runs: afsmc, smc, ctc, the registered baselines (control/law.hpp) that accept the
// study's controller settings, then the controller under test (c.kind) if it is none of these.
std::vector<control::ControllerKind> compared_kinds(const control::ControllerConfig& c);

// What a scenario run must do to pass the gate: the study's requirement for the scenario ([requirements],
// independent of the controller); settling time and overshoot only on a step response (a constant target).
struct TrackingRequirement {
  study::Requirement limits;
  bool step_response = false;
};
TrackingRequirement tracking_requirement(const study::Study& s, const sim::Scenario& sc);

// Evidence that a scenario run reached its end and met its requirement: INCONCLUSIVE when the integrator
// gave up, a NaN appeared (in the controller, the metrics or M) or the run threw: nothing is known about the
// loop; FAIL when it diverged, M was singular or indefinite, or a metric exceeds its bound on some joint
// (final error, peak torque; on a step response also settling time, where a joint that never settled
// counts as inf, and overshoot). The worst figure is the largest metric / bound.
// The three-argument form asks only that the run end ok.
Evidence scenario_evidence(const ScenarioRun& run, const std::string& equation, const PaperItems& paper_items,
                           const TrackingRequirement& req);
Evidence scenario_evidence(const ScenarioRun& run, const std::string& equation, const PaperItems& paper_items);

// The reference models behind the errata of eq. (2) (printed and lagrangian, with the plant's parameters),
// checked over the model workspace box (model::StateBox{}), not over the study's region.
std::vector<EvidenceGroup> reference_model_groups(const study::Study& s);

// PASS when every Monte Carlo run ended ok; INCONCLUSIVE when none ran or every run that did not end ok
// ended in an integrator error, a NaN or an exception; FAIL otherwise.
Evidence monte_carlo_evidence(const MonteCarloReport& mc);

}  // namespace afsmc::campaign
