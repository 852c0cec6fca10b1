#pragma once
// The file a shard writes (`--shard K/N --out part-K.json`) and the merge of all of them (`afsmc merge`):
// a header that says which campaign it is, the shard, and the units it computed (campaign.hpp). The merge
// of the N parts is the part of shard 1/1, byte for byte, whatever N and the order the parts arrive in; a
// merge of parts from different campaigns, or with a shard missing or twice, is refused naming what differs.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "campaign/campaign.hpp"
#include "campaign/render_options.hpp"
#include "common/shard.hpp"

namespace afsmc::campaign {

// What a campaign is: two parts belong to the same campaign when their headers are equal.
struct CampaignHeader {
  std::string command;        // "report" or "gate": the command whose campaign it is
  std::string afsmc_version;  // the project version
  std::string git_commit;     // the commit the units were computed at (as the report records it)
  std::string study_toml;     // study::to_toml of the configuration as loaded (every seed included)
  std::string config_source;  // the --config path as given, or "built-in default"
  bool quick = false;
  bool certificates = true;
  bool tuning = true;    // the report's tuning search (not a unit: the assembly runs it, ≈ 20 s)
  RenderOptions render;  // how `report --from` renders it (the command line the report shows)
  bool operator==(const CampaignHeader&) const;
};

struct CampaignPart {
  CampaignHeader header;
  ShardSpec shard;
  CampaignUnits units;
  // The round of a shared proof chain (campaign.hpp: chain_shared) this part is of: 1 for the first
  // shards, r + 1 for shards continuing a merge of round r. A complete merge is round 1 again: it is the
  // part of shard 1/1, whatever the rounds it took.
  int round = 1;
  // Not in the file: after merge_parts, the chain's steps still pending, and the entries it did not use.
  std::size_t pending = 0, unused = 0;
};

// The part's JSON, its content digest (part_digest) included.
nlohmann::json part_json(const CampaignPart& p);
// FNV-1a 64 of the canonical bytes of a part's JSON (its compact dump) without the digest member: the
// "content_fnv1a64" that part_json() stores and part_from_json() checks.
std::string part_digest(const nlohmann::json& j);
// Throws InputError naming `source` and the field for a file that is not a part of this version, or whose
// content does not match its digest.
CampaignPart part_from_json(const nlohmann::json& j, const std::string& source);
// Reads and parses a part file, bounded (256 MiB, nesting 64: common/json_input.hpp); InputError for malformed
// content, IoError when unreadable.
CampaignPart read_part(const std::string& path);
// How a user runs the campaign's command: "afsmc gate", "afsmc simulate --monte-carlo", ...
std::string command_line_of(const std::string& command);
// The merged campaign of `command` in `path`, for `--from`: InputError("--from", ...) when it is another
// command's campaign, one shard of several, or a merge whose shared chain needs another round.
CampaignPart read_merged_part(const std::string& path, const std::string& command);
// A merge whose shared chain needs another round, for `--continue`: InputError("--continue", ...) when it is
// another command's campaign, a shard, complete, or computed by another afsmc version or commit.
CampaignPart read_unfinished_merge(const std::string& path, const std::string& command);
// Whether a merged campaign holds every unit (its shared chain complete).
bool campaign_complete(const CampaignPart& merged);

// The merge of the parts (path, part) of one campaign into the complete campaign (shard 1/1), or, when its
// shared proof chain is not complete yet, into the state the next round continues (round r, the chain's
// ledger, `pending` > 0). Refused with InputError("merge", ...) naming the files and what differs: another
// campaign (header), another shard count or round, a shard missing or given twice, a unit held by a shard
// that does not own it, a unit missing, parts that continue different states.
CampaignPart merge_parts(const std::vector<std::pair<std::string, CampaignPart>>& parts);

// The header of the campaign `command` ("report", "gate") runs on `loaded` with these options.
CampaignHeader campaign_header(const std::string& command, const study::Study& loaded, const CollectOptions& o,
                               const RenderOptions& render);
// Computes shard `shard` of the campaign `command` runs on `loaded` and writes its part to `path` (checked
// writable first); the number of units written. `base`: the unfinished merge this round continues (its
// header is the part's).
std::size_t write_shard_part(const std::string& path, const std::string& command, const study::Study& loaded,
                             const CollectOptions& o, const RenderOptions& render, const ShardSpec& shard,
                             const CampaignPart* base = nullptr);
// The unit keys of the campaign a header describes.
std::vector<std::string> expected_units(const CampaignHeader& h);
// The study of a campaign (its configuration as loaded) and the collect() options that assemble it from
// `units` (which must outlive the options).
study::Study campaign_study(const CampaignHeader& h);
CollectOptions assembly_options(const CampaignHeader& h, const CampaignUnits& units);
// The collect() options of the campaign a header describes, computing (a later round's shards).
CollectOptions campaign_options(const CampaignHeader& h);

}  // namespace afsmc::campaign
