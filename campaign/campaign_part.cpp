#include "campaign/campaign_part.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "campaign/collect.hpp"
#include "campaign/json_fields.hpp"
#include "campaign/provenance.hpp"
#include "common/errors.hpp"
#include "common/file_io.hpp"
#include "common/fnv1a.hpp"
#include "common/json_input.hpp"
#include "common/text.hpp"
#include "study/load.hpp"

namespace afsmc::campaign {
namespace {

constexpr const char* kFormat = "afsmc-campaign-part";
// 2: the content digest (content_fnv1a64).
constexpr int kFormatVersion = 2;
constexpr const char* kDigestKey = "content_fnv1a64";
// A part holds evidence and per-run metrics, not series: the largest campaign, 100 000 Monte Carlo runs
// (limits::kMaxMonteCarloRuns) of ≈ 2.1 kB each, is ≈ 210 MB.
constexpr std::size_t kMaxPartBytes = std::size_t{256} << 20;

const auto& text = json_text;
const auto& flag = json_flag;
const auto& whole = json_whole;

nlohmann::json header_json(const CampaignHeader& h) {
  return {{"command", h.command},
          {"afsmc_version", h.afsmc_version},
          {"git_commit", h.git_commit},
          {"config_source", h.config_source},
          {"quick", h.quick},
          {"certificates", h.certificates},
          {"tuning", h.tuning},
          {"render",
           {{"header_note", h.render.header_note},
            {"command", h.render.command},
            {"csv_every", h.render.csv_every},
            {"link_timings", h.render.link_timings}}},
          {"study_toml", h.study_toml}};
}

CampaignHeader header_from(const nlohmann::json& j, const std::string& field) {
  CampaignHeader h;
  h.command = text(j, "command", field);
  if (!is_campaign_command(h.command))
    throw InputError(field + ".command", "'" + h.command + "' has no campaign (report, gate, check, monte-carlo)");
  h.afsmc_version = text(j, "afsmc_version", field);
  h.git_commit = text(j, "git_commit", field);
  h.config_source = text(j, "config_source", field);
  h.quick = flag(j, "quick", field);
  h.certificates = flag(j, "certificates", field);
  h.tuning = flag(j, "tuning", field);
  const auto& r = json_member(j, "render", field);
  h.render.header_note = text(r, "header_note", field + ".render");
  h.render.command = text(r, "command", field + ".render");
  h.render.csv_every = static_cast<std::size_t>(whole(r, "csv_every", field + ".render"));
  h.render.link_timings = flag(r, "link_timings", field + ".render");
  h.study_toml = text(j, "study_toml", field);
  return h;
}

// The first field in which two headers differ, for the refusal.
std::string first_difference(const CampaignHeader& a, const CampaignHeader& b) {
  if (a.command != b.command) return "command (" + a.command + " vs " + b.command + ")";
  if (a.afsmc_version != b.afsmc_version) return "afsmc version (" + a.afsmc_version + " vs " + b.afsmc_version + ")";
  if (a.git_commit != b.git_commit) return "git commit (" + a.git_commit + " vs " + b.git_commit + ")";
  if (a.study_toml != b.study_toml) return "study configuration (a setting or a seed differs)";
  if (a.config_source != b.config_source)
    return "configuration source (" + a.config_source + " vs " + b.config_source + ")";
  if (a.quick != b.quick) return "--quick";
  if (a.certificates != b.certificates) return "certificates on/off";
  if (a.tuning != b.tuning) return "tuning search on/off";
  return "render options (the command line the report shows)";
}

}  // namespace

bool CampaignHeader::operator==(const CampaignHeader& o) const {
  return command == o.command && afsmc_version == o.afsmc_version && git_commit == o.git_commit &&
         study_toml == o.study_toml && config_source == o.config_source && quick == o.quick &&
         certificates == o.certificates && tuning == o.tuning && render.header_note == o.render.header_note &&
         render.command == o.render.command && render.csv_every == o.render.csv_every &&
         render.link_timings == o.render.link_timings;
}

namespace {

std::string hex_of(const std::string& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string h;
  h.reserve(2 * bytes.size());
  for (unsigned char c : bytes) h.append({digits[c >> 4], digits[c & 15]});
  return h;
}

std::string bytes_of_hex(const std::string& h, const std::string& field) {
  auto nibble = [&](char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    throw InputError(field, "not lower-case hexadecimal");
  };
  if (h.size() % 2 != 0) throw InputError(field, "odd number of hexadecimal digits");
  std::string b(h.size() / 2, '\0');
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<char>(nibble(h[2 * i]) * 16 + nibble(h[2 * i + 1]));
  return b;
}

}  // namespace

nlohmann::json part_json(const CampaignPart& p) {
  nlohmann::json units = nlohmann::json::object();
  for (const auto& [key, data] : p.units.data) units[key] = data;
  nlohmann::json j{{"format", kFormat},
                   {"format_version", kFormatVersion},
                   {"header", header_json(p.header)},
                   {"shard", {{"index", p.shard.index}, {"count", p.shard.count}}},
                   {"units", units}};
  // Only while a chain is shared: a complete campaign's file is the same whatever the rounds.
  if (p.round != 1) j["round"] = p.round;
  if (!p.units.ledger.empty()) {
    nlohmann::json ledger = nlohmann::json::object();
    for (const auto& [key, bytes] : p.units.ledger) ledger[key] = hex_of(bytes);
    j["ledger"] = ledger;
  }
  j[kDigestKey] = part_digest(j);
  return j;
}

std::string part_digest(const nlohmann::json& j) {
  // The compact dump of the object without the digest, member by member: what j.dump() of a copy without it
  // gives, without copying a part of hundreds of megabytes.
  std::string bytes = "{";
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() == kDigestKey) continue;
      if (bytes.size() > 1) bytes += ',';
      bytes += nlohmann::json(it.key()).dump() + ":" + it.value().dump();
    }
  }
  return fnv1a64_hex(bytes + "}");
}

CampaignPart part_from_json(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object() || !j.contains("format") || j.at("format") != kFormat)
    throw InputError(source, "not an afsmc campaign part (no \"format\": \"" + std::string(kFormat) + "\")");
  if (whole(j, "format_version", source) != kFormatVersion)
    throw InputError(source + ".format_version",
                     "is " + j.at("format_version").dump() + ", this afsmc reads " + std::to_string(kFormatVersion));
  CampaignPart p;
  p.header = header_from(json_member(j, "header", source), source + ".header");
  const auto& s = json_member(j, "shard", source);
  p.shard.index = whole(s, "index", source + ".shard");
  p.shard.count = whole(s, "count", source + ".shard");
  if (p.shard.count < 1 || p.shard.count > kMaxShards || p.shard.index < 1 || p.shard.index > p.shard.count)
    throw InputError(source + ".shard",
                     "shard " + std::to_string(p.shard.index) + "/" + std::to_string(p.shard.count) + " out of range");
  const auto& units = json_member(j, "units", source);
  if (!units.is_object()) throw InputError(source + ".units", "expected an object");
  for (const auto& [key, data] : units.items()) p.units.data[key] = data;
  if (j.contains("round")) {
    p.round = whole(j, "round", source);
    if (p.round < 1) throw InputError(source + ".round", "must be at least 1");
  }
  if (j.contains("ledger")) {
    const auto& ledger = j.at("ledger");
    if (!ledger.is_object()) throw InputError(source + ".ledger", "expected an object");
    for (const auto& [key, hex] : ledger.items()) {
      if (!hex.is_string()) throw InputError(source + ".ledger." + key, "expected a hexadecimal string");
      p.units.ledger[key] = bytes_of_hex(hex.get<std::string>(), source + ".ledger." + key);
    }
  }
  // Last, so that a malformed field is named as such: a part damaged in transit (or edited) whose fields still
  // read, which a merge would otherwise take when every copy of a shared unit is damaged alike.
  const std::string digest = text(j, kDigestKey, source);
  if (digest != part_digest(j))
    throw InputError(source + "." + kDigestKey,
                     "is " + quote_input(digest) + ", the content's is " + part_digest(j) +
                         ": the part was changed after it was written (damaged in transit?)");
  return p;
}

CampaignPart read_part(const std::string& path) {
  return part_from_json(read_json_file(path, "campaign part", kMaxPartBytes, path), path);
}

std::string command_line_of(const std::string& command) {
  return command == "monte-carlo" ? "afsmc simulate --monte-carlo" : "afsmc " + command;
}

namespace {

// The merge in `path` of a campaign of `command`, for `option` (--from, --continue).
CampaignPart read_merge_of(const std::string& path, const std::string& command, const std::string& option) {
  CampaignPart part = read_part(path);
  if (part.header.command != command)
    throw InputError(option, path + " is a campaign of `" + command_line_of(part.header.command) + "`, not of `" +
                                 command_line_of(command) + "`");
  if (part.shard.count != 1)
    throw InputError(option, path + " is shard " + part.shard.text() + " only: merge every shard first (afsmc merge)");
  return part;
}

}  // namespace

CampaignPart read_merged_part(const std::string& path, const std::string& command) {
  CampaignPart part = read_merge_of(path, command, "--from");
  if (!campaign_complete(part))
    throw InputError("--from", path + " is the merge of round " + std::to_string(part.round) +
                                   ", its proof chain not complete: run the next round (" + command_line_of(command) +
                                   " --shard K/N --continue " + path + " --out part-K.json) and merge it");
  return part;
}

CampaignPart read_unfinished_merge(const std::string& path, const std::string& command) {
  CampaignPart part = read_merge_of(path, command, "--continue");
  if (campaign_complete(part))
    throw InputError("--continue",
                     path + " is complete: render or judge it with " + command_line_of(command) + " --from " + path);
  // A later round's parts carry the merge's header: the cells they add must come from the same build.
  if (part.header.afsmc_version != afsmc_version())
    throw InputError("--continue", path + " was computed by afsmc " + part.header.afsmc_version + ", this is " +
                                       afsmc_version() + ": run every round with the same build");
  if (part.header.git_commit.rfind("not recorded", 0) != 0 && part.header.git_commit != git_commit())
    throw InputError("--continue", path + " was computed at commit " + part.header.git_commit + ", this build is at " +
                                       git_commit() + ": run every round with the same build");
  return part;
}

bool campaign_complete(const CampaignPart& merged) {
  for (const std::string& key : expected_units(merged.header))
    if (!merged.units.data.count(key)) return false;
  return true;
}

CampaignHeader campaign_header(const std::string& command, const study::Study& loaded, const CollectOptions& o,
                               const RenderOptions& render) {
  CampaignHeader h;
  h.command = command;
  h.afsmc_version = afsmc_version();
  h.git_commit = recorded_git_commit(o);
  h.study_toml = study::to_toml(loaded);
  h.config_source = o.config_source;
  h.quick = o.quick;
  h.certificates = o.certificates;
  h.tuning = o.tuning;
  h.render = render;
  return h;
}

std::size_t write_shard_part(const std::string& path, const std::string& command, const study::Study& loaded,
                             const CollectOptions& o, const RenderOptions& render, const ShardSpec& shard,
                             const CampaignPart* base) {
  check_writable(path);
  CampaignPart part{base ? base->header : campaign_header(command, loaded, o, render), shard,
                    run_campaign_shard(loaded, o, shard, command, base ? &base->units : nullptr)};
  part.round = base ? base->round + 1 : 1;
  write_files_atomically({{path, part_json(part).dump(1) + "\n"}});
  return part.units.data.size();
}

study::Study campaign_study(const CampaignHeader& h) {
  return study::parse_study(h.study_toml, "the campaign's configuration");
}

std::vector<std::string> expected_units(const CampaignHeader& h) {
  const study::Study loaded = campaign_study(h);
  return campaign_unit_keys(h.quick ? quick_study(loaded, nullptr) : loaded, h.command);
}

CollectOptions assembly_options(const CampaignHeader& h, const CampaignUnits& units) {
  CollectOptions o = campaign_options(h);
  o.units = &units;
  return o;
}

CollectOptions campaign_options(const CampaignHeader& h) {
  CollectOptions o;
  o.quick = h.quick;
  o.certificates = h.certificates;
  o.tuning = h.tuning;
  o.config_source = h.config_source;
  o.git_commit = h.git_commit;
  return o;
}

CampaignPart merge_parts(const std::vector<std::pair<std::string, CampaignPart>>& parts) {
  if (parts.empty()) throw InputError("merge", "no part given");
  const auto& [first_path, first] = parts.front();
  const int n = first.shard.count;
  std::map<int, std::string> by_index;  // shard index -> file
  for (const auto& [path, p] : parts) {
    if (!(p.header == first.header))
      throw InputError("merge", path + " is from another campaign than " + first_path + ": " +
                                    first_difference(first.header, p.header) + " differs");
    if (p.shard.count != n)
      throw InputError("merge", path + " is shard " + p.shard.text() + " but " + first_path + " is shard " +
                                    first.shard.text() + ": different shard counts");
    if (p.round != first.round)
      throw InputError("merge", path + " is of round " + std::to_string(p.round) + " but " + first_path + " of round " +
                                    std::to_string(first.round) + ": merge one round at a time");
    const auto [it, fresh] = by_index.emplace(p.shard.index, path);
    if (!fresh) throw InputError("merge", "shard " + p.shard.text() + " given twice: " + it->second + " and " + path);
  }
  std::string missing;
  for (int k = 1; k <= n; ++k)
    if (!by_index.count(k))
      missing.append(missing.empty() ? "" : ", ").append(std::to_string(k) + "/" + std::to_string(n));
  if (!missing.empty()) throw InputError("merge", "shard(s) " + missing + " missing: a merge never means fewer cases");

  const std::vector<std::string> keys = expected_units(first.header);
  std::map<std::string, std::size_t> position;
  for (std::size_t u = 0; u < keys.size(); ++u) position[keys[u]] = u;
  CampaignPart merged;
  merged.header = first.header;
  merged.shard = ShardSpec{1, 1};
  merged.round = first.round;
  for (const auto& [path, p] : parts) {
    if (first.round > 1) {
      // A later round: every part carries the units of the state it continued.
      if (p.units.data != first.units.data)
        throw InputError("merge", path + " and " + first_path + " continue different merges (their units differ)");
      merged.units.data = p.units.data;
    } else {
      std::size_t owned = 0;
      for (std::size_t u = 0; u < keys.size(); ++u) owned += unit_owner(keys, u, n) == p.shard.index ? 1 : 0;
      for (const auto& [key, data] : p.units.data) {
        const auto at = position.find(key);
        if (at == position.end())
          throw InputError("merge", path + " holds unit \"" + key + "\", which this campaign has not");
        if (unit_owner(keys, at->second, n) != p.shard.index)
          throw InputError("merge",
                           path + " (shard " + p.shard.text() + ") holds unit \"" + key + "\" of another shard");
        merged.units.data[key] = data;
      }
      if (p.units.data.size() != owned)
        throw InputError("merge", path + " (shard " + p.shard.text() + ") holds " +
                                      std::to_string(p.units.data.size()) + " of its " + std::to_string(owned) +
                                      " units");
    }
    for (const auto& [key, bytes] : p.units.ledger) {
      const auto [it, fresh] = merged.units.ledger.emplace(key, bytes);
      if (!fresh && it->second != bytes)
        throw InputError("merge", path + " holds another result for the chain's step \"" + key + "\" than " +
                                      "another part: not parts of one campaign");
    }
  }
  const bool chain_expected = position.count(kProofChainUnit) > 0;
  if (chain_expected && !merged.units.data.count(kProofChainUnit)) {
    const study::Study loaded = campaign_study(merged.header);
    const CollectOptions o = assembly_options(merged.header, merged.units);
    const ChainAssembly a = assemble_shared_chain(merged.header.quick ? quick_study(loaded, nullptr) : loaded, o,
                                                  merged.units, position.count(kTrajectorySetsUnit) > 0);
    merged.pending = a.pending;
    merged.unused = a.unused;
  } else {
    merged.units.ledger.clear();
  }
  if (merged.pending == 0) merged.round = 1;  // complete: the part of shard 1/1
  return merged;
}

}  // namespace afsmc::campaign
