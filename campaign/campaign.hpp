#pragma once
// A study's campaign (what `afsmc report` and `afsmc gate` compute) as a fixed list of work units, so that
// engines which run N copies of a command (CI matrices, Slurm arrays) can share it (common/shard.hpp):
//   proof_chain         the obligations O5-O10 and, with certificates, the certificates C.*. One shard
//                       (N = 1) computes it whole; N > 1 shards share it in rounds (proofs/search_ledger.hpp):
//                       each step needs the constants of the ones before (μ → β → (9) → (10)), so every
//                       round computes the Ipopt starts (of each cell) that have become computable, each
//                       shard its share, and the merge assembles the chain once every step is known; the
//                       certificates follow the obligations, their branch-and-bound runs shared the same
//                       way (certify/shared_run.hpp). `afsmc merge` exits 5 while a round is still needed
//                       (`--continue`).
//   trajectory_sets     with certificates, R.reaching, R.invariant, R.settling, R.sampled (certify/reaching.hpp):
//                       they need nothing of the proof chain, only the study; N > 1 shards share their
//                       branch-and-bound runs in the chain's rounds (each scale of B's search decides the
//                       next, so one attempt a round)
//   property:<id>       one property of the suite that evaluates its cases inline (one rapidcheck sequence
//                       from its seed), or, split by case index:
//   property:<id>#<k>   part k of a speculating property's cases (properties::case_parts: 25 cases a part, at
//                       most 64 parts); the assembly replays the rapidcheck sequence from the parts' recorded
//                       observations (case_oracle.hpp), evaluating nothing again
//   monte_carlo:<i>     Monte Carlo run i (everything drawn from derive_seed(seed, i))
// `afsmc check --shard` and `afsmc simulate --monte-carlo --shard` run the same units of their own command
// (the properties; the Monte Carlo runs). The list depends on the study and the command only, never on N. The cheap
// deterministic steps (structural checks, the scenario runs, the errata experiments, the claims: ≈ 2 s) are not units:
// the assembly recomputes them, and so the report's tuning search (≈ 20 s; its evaluations are not units yet). Unit
// data are JSON in the lossless number form (common/evidence_json.hpp), so that the assembled results render to the
// same bytes as an unsharded run.
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "campaign/results.hpp"
#include "common/progress.hpp"
#include "common/shard.hpp"
#include "proofs/search_ledger.hpp"
#include "properties/property.hpp"
#include "simulation/monte_carlo.hpp"
#include "study/study.hpp"

namespace afsmc::campaign {

struct CollectOptions;

struct CampaignUnits {
  std::map<std::string, nlohmann::json> data;  // by unit key
  // false: every unit of the campaign (a merge); true: those in `data` only, the others computed.
  bool partial = false;
  // The proof chain while shards share it in rounds (proofs/search_ledger.hpp): its cells and certificates
  // computed so far. Empty once the chain is a unit of `data`.
  std::map<std::string, std::string> ledger;
};

// The commands whose campaigns shard: "report", "gate" (every unit), "prove" (the proof chain and the
// trajectory sets), "check" (the properties) and "monte-carlo" (the runs of `afsmc simulate --monte-carlo`).
bool is_campaign_command(const std::string& command);
// The unit keys of the campaign `command` runs on `run` (the study as run: after --quick), in their fixed
// order. Throws std::invalid_argument for a command that has no campaign.
std::vector<std::string> campaign_unit_keys(const study::Study& run, const std::string& command);
// The shard (1..n) that does the unit at `position` of `keys`, or 0 for the proof chain and the trajectory
// sets when n > 1: every shard does a share of their Ipopt cells and branch-and-bound runs, in rounds
// (chain_shared). The others go round-robin over the n shards.
int unit_owner(const std::vector<std::string>& keys, std::size_t position, int n);
// Whether the proof chain (and with it the trajectory sets) of a campaign with units `keys` is shared by n
// shards in rounds.
bool chain_shared(const std::vector<std::string>& keys, int n);

// The proof chain's result: the obligations group and, when certificates ran, their group.
struct ProofChain {
  EvidenceGroup obligations;
  std::optional<EvidenceGroup> certificates;
};

using StepProgress = std::function<void(const std::string&)>;

// Each unit computed the way collect() computes it (collect.cpp calls these too). With a `ledger`, the
// chain as a share of a round (proofs/search_ledger.hpp): the certificates C.* are walked once nothing of
// the obligations is pending, their branch-and-bound runs shared like the searches' cells
// (certify/shared_run.hpp); the result is meaningless while ledger->pending() > 0.
ProofChain run_proof_chain(const study::Study& run, const CollectOptions& o, const StepProgress& progress = {},
                           proofs::SearchLedger* ledger = nullptr);
// The shared units walked on one ledger, in this order: the chain, then (with_sets) the trajectory sets R.*
// (they need nothing of the chain; their runs are shared the same way). Meaningless while
// ledger.pending() > 0.
struct SharedUnits {
  ProofChain chain;
  std::vector<Evidence> sets;
};
SharedUnits walk_shared_units(const study::Study& run, const CollectOptions& o, proofs::SearchLedger& ledger,
                              bool with_sets);
// The shared units from the entries of `units.ledger` alone (nothing is computed but what the searches
// recompute of their cells: the sampling baselines, the identities): pending 0 and the units moved into
// `units.data` (ledger cleared) when complete, else the number of steps still pending. `unused`: entries
// the walk did not ask for (cells or runs computed in a round for a step the final walk does not take).
struct ChainAssembly {
  std::size_t pending = 0, unused = 0;
};
ChainAssembly assemble_shared_chain(const study::Study& run, const CollectOptions& o, CampaignUnits& units,
                                    bool with_sets);
// The certificates C.* after the obligations `ob` (nullopt when options.certificates is off or the
// obligations are not gating, i.e. for CTC): they bracket the searched constants of `ob`; a step that throws
// is one INCONCLUSIVE evidence (guarded_group.hpp). `boxes`: each branch-and-bound run's boxes (may be empty).
std::optional<EvidenceGroup> certificates_group(const study::Study& run, const CollectOptions& o,
                                                const EvidenceGroup& ob, const StepProgress& progress = {},
                                                const ProgressFn& boxes = {}, proofs::SearchLedger* ledger = nullptr);
// R.* (certify::certify_trajectory_sets) when options.certificates is on and the controller has a sliding
// surface (not CTC), else empty; a throw is one INCONCLUSIVE evidence, as above.
bool trajectory_sets_run(const study::Study& run, const CollectOptions& o);  // the condition above
std::vector<Evidence> trajectory_certificates(const study::Study& run, const CollectOptions& o,
                                              const StepProgress& progress = {}, const ProgressFn& boxes = {},
                                              proofs::SearchLedger* ledger = nullptr);
// The certificates group the report shows: C.* then R.* (R.* dropped when there is no C.* group).
std::optional<EvidenceGroup> with_trajectory_sets(std::optional<EvidenceGroup> certificates,
                                                  std::vector<Evidence> trajectory_sets);
// A property of the suite as run: its evidence, whether it gates, and what `afsmc check` prints of its run
// (from JSON the run's observations keep only their one-line details, all that the output shows).
struct PropertyUnit {
  Evidence evidence;
  bool gating = true;
  properties::PropertyRun run;
};
PropertyUnit run_property_unit(const study::Study& run, const std::string& id);
std::vector<sim::MonteCarloRun> run_monte_carlo_units(const study::Study& run, const std::vector<int>& indices);
// The campaign's report from every run, in index order.
MonteCarloReport monte_carlo_report_of(const study::Study& run, const std::vector<sim::MonteCarloRun>& runs);

// Encoding of each unit's data, and back (InputError naming the unit and field when malformed).
nlohmann::json proof_chain_json(const ProofChain& c);
ProofChain proof_chain_from_json(const nlohmann::json& j);
nlohmann::json trajectory_sets_json(const std::vector<Evidence>& evidence);
std::vector<Evidence> trajectory_sets_from_json(const nlohmann::json& j);
nlohmann::json property_unit_json(const PropertyUnit& u);
PropertyUnit property_unit_from_json(const nlohmann::json& j, const std::string& key);
nlohmann::json monte_carlo_run_json(const sim::MonteCarloRun& run);
sim::MonteCarloRun monte_carlo_run_from_json(const nlohmann::json& j, const std::string& key);

// The units shard `shard` owns of the campaign of `command`, computed, and its share of the shared chain.
// `loaded` is the study as given (collect applies --quick). `base`: a later round, continuing the merged
// state `base` (its units, and the chain's ledger one round further).
CampaignUnits run_campaign_shard(const study::Study& loaded, const CollectOptions& o, const ShardSpec& shard,
                                 const std::string& command, const CampaignUnits* base = nullptr);
// The unit key of Monte Carlo run i.
std::string monte_carlo_unit_key(int index);
// The unit key of part `part` of property `id`'s cases.
std::string property_part_key(const std::string& id, std::size_t part);
// The data of unit `key` (InputError "units.<key>" when the campaign lacks it).
const nlohmann::json& unit_data(const CampaignUnits& units, const std::string& key);
// Property p's unit as the campaign `units` hold it: read, or assembled from its parts (InputError naming
// the unit when one is missing or malformed).
PropertyUnit property_unit_of(const study::Study& run, const properties::Property& p, const CampaignUnits& units);
// The unit keys of the proof chain and of the trajectory sets.
extern const char* const kProofChainUnit;
extern const char* const kTrajectorySetsUnit;

}  // namespace afsmc::campaign
