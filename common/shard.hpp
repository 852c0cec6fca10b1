#pragma once
// Which share of a campaign one process does: shard K of N does the work units whose position in the
// campaign's fixed unit list is ≡ K − 1 (mod N). The list never depends on N, so the union of the N
// shards is the whole campaign, whatever N, and their merge is the unsharded result.
#include <cstddef>
#include <string>

namespace afsmc {

struct ShardSpec {
  int index = 1;  // K, 1-based
  int count = 1;  // N
  bool owns(std::size_t unit_position) const {
    return static_cast<int>(unit_position % static_cast<std::size_t>(count)) == index - 1;
  }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

inline constexpr int kMaxShards = 4096;

// "K/N" with 1 <= K <= N <= kMaxShards; InputError(field, ...) otherwise.
ShardSpec parse_shard(const std::string& text, const std::string& field = "--shard");

}  // namespace afsmc
