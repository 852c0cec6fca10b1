#pragma once
// The gating steps of collect(), each callable alone: collect() assembles them into a report, and the
// staged gate of the sensitivity campaign (sensitivity/staged_gate.hpp) runs them cheapest first.
#include <string>
#include <vector>

#include "campaign/results.hpp"
#include "common/progress.hpp"
#include "model/model.hpp"
#include "model/structural_checks.hpp"
#include "proofs/prove.hpp"
#include "study/study.hpp"

namespace afsmc::campaign {

// The structural checks of the plant ("model.plant") and of the nominal model ("model.nominal") over the
// region's (q, q̇) box; both gating.
std::vector<EvidenceGroup> model_gating_groups(const study::Study& s);
// The structural checks of one model over `box`, each evidence noted with its role and variant.
std::vector<Evidence> model_checks(const model::Model<double>& m, const study::Study& s, const std::string& role,
                                   const model::StateBox& box);

// The Section 4 figures a scenario reproduces ("3-4", "5-6" or ""), and the equation its evidence names.
std::string paper_figures_of(const sim::Scenario& sc);
std::string scenario_equation(const sim::Scenario& sc);
PaperItems scenario_paper_items(const sim::Scenario& sc);  // the same as data

// One closed-loop run of `sc` under `c` on `plant`, with its metrics.
ScenarioRun run_scenario_once(const model::Model<double>& plant, const control::ControllerConfig& c,
                              const sim::Scenario& sc, const sim::IntegratorConfig& integrator, bool under_test,
                              const Vec3<double>& torque_limit);

// "scenarios": every scenario under the controller under test, judged with the study's [gate] tracking
// requirement (the same evidence collect() files; the comparison baselines are not run).
EvidenceGroup scenarios_under_test_group(const study::Study& s);

// The Monte Carlo campaign of the study's [monte_carlo] on `plant`; `runs` is told each run done (may be empty).
MonteCarloReport monte_carlo_report(const study::Study& s, const model::Model<double>& plant,
                                    const ProgressFn& runs = {});

// "obligations": O5-O10 on the study's region (a step that throws is INCONCLUSIVE evidence); for CTC one
// not-applicable evidence and the group is not gating. `progress`: each search's name; `starts`: its starts done
// of total (both may be empty); `workers`: the searches' worker processes (0: one per core; no effect on results);
// `ledger`: the chain shared by shards (proofs/search_ledger.hpp), or null.
EvidenceGroup obligations_group(const study::Study& s, const proofs::Progress& progress = {},
                                const ProgressFn& starts = {}, int workers = 0, proofs::SearchLedger* ledger = nullptr);

}  // namespace afsmc::campaign
