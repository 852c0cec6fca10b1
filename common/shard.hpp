#pragma once
// Which share of a campaign one process does: shard K of N. Which units shard K does is the campaign's
// rule (campaign/campaign.hpp: unit_owner), a function of the unit's position in a list that never depends
// on N: the union of the N shards is the whole campaign, whatever N, and their merge is the unsharded result.
#include <cstddef>
#include <string>

namespace afsmc {

struct ShardSpec {
  int index = 1;  // K, 1-based
  int count = 1;  // N
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

inline constexpr int kMaxShards = 4096;

// "K/N" with 1 <= K <= N <= kMaxShards; InputError(field, ...) otherwise.
ShardSpec parse_shard(const std::string& text, const std::string& field = "--shard");

// The options of a command that computes a shard (--shard K/N --out part) or renders a merge (--from file),
// each possibly empty: InputError when --from meets --shard or --shard lacks --out.
void check_shard_options(const std::string& shard, const std::string& out, const std::string& from);

}  // namespace afsmc
