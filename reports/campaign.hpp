#pragma once
// A study's campaign (what `afsmc report` and `afsmc gate` compute) as a fixed list of work units, so that
// engines which run N copies of a command (CI matrices, Slurm arrays) can share it (common/shard.hpp):
//   proof_chain         the obligations O5-O10 and, with certificates, the certificates C.*: one unit, since
//                       each step needs the constants of the one before (μ → β → (9) → (10)) and C.* bracket
//                       the searched constants
//   trajectory_sets     with certificates, R.reaching, R.invariant, R.settling, R.sampled (certify/reaching.hpp):
//                       they need nothing of the proof chain, only the study, and are the longer half of it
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

#include "common/progress.hpp"
#include "common/shard.hpp"
#include "properties/property.hpp"
#include "reports/results.hpp"
#include "simulation/monte_carlo.hpp"
#include "study/study.hpp"

namespace afsmc::reports {

struct CollectOptions;

struct CampaignUnits {
  std::map<std::string, nlohmann::json> data;  // by unit key
};

// The commands whose campaigns shard: "report", "gate" (every unit), "prove" (the proof chain and the
// trajectory sets), "check" (the properties) and "monte-carlo" (the runs of `afsmc simulate --monte-carlo`).
bool is_campaign_command(const std::string& command);
// The unit keys of the campaign `command` runs on `run` (the study as run: after --quick), in their fixed
// order. Throws std::invalid_argument for a command that has no campaign.
std::vector<std::string> campaign_unit_keys(const study::Study& run, const std::string& command);
// The shard (1..n) that does the unit at `position` of `keys`. The long units (the proof chain and the
// trajectory sets, first when present) go one to a shard, 1, 2, ...; the others round-robin over the shards
// after them (over all n when n is not larger than the number of long units).
int unit_owner(const std::vector<std::string>& keys, std::size_t position, int n);

// The proof chain's result: the obligations group and, when certificates ran, their group.
struct ProofChain {
  EvidenceGroup obligations;
  std::optional<EvidenceGroup> certificates;
};

using StepProgress = std::function<void(const std::string&)>;

// Each unit computed the way collect() computes it (collect.cpp calls these too).
ProofChain run_proof_chain(const study::Study& run, const CollectOptions& o, const StepProgress& progress = {});
// The certificates C.* after the obligations `ob` (nullopt when options.certificates is off or the
// obligations are not gating, i.e. for CTC): they bracket the searched constants of `ob`; a step that throws
// is one INCONCLUSIVE evidence (guarded_group.hpp). `boxes`: each branch-and-bound run's boxes (may be empty).
std::optional<EvidenceGroup> certificates_group(const study::Study& run, const CollectOptions& o,
                                                const EvidenceGroup& ob, const StepProgress& progress = {},
                                                const ProgressFn& boxes = {});
// R.* (certify::certify_trajectory_sets) when options.certificates is on and the controller has a sliding
// surface (not CTC), else empty; a throw is one INCONCLUSIVE evidence, as above.
bool trajectory_sets_run(const study::Study& run, const CollectOptions& o);  // the condition above
std::vector<Evidence> trajectory_certificates(const study::Study& run, const CollectOptions& o,
                                              const StepProgress& progress = {}, const ProgressFn& boxes = {});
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

// The units shard `shard` owns of the campaign of `command`, computed. `loaded` is the study as given
// (collect applies --quick).
CampaignUnits run_campaign_shard(const study::Study& loaded, const CollectOptions& o, const ShardSpec& shard,
                                 const std::string& command);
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

}  // namespace afsmc::reports
