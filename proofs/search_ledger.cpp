#include "proofs/search_ledger.hpp"

#include <stdexcept>
#include <utility>

namespace afsmc::proofs {

SearchLedger::SearchLedger(std::map<std::string, std::string> known, ShardSpec shard, bool compute)
    : known_(std::move(known)), shard_(shard), compute_(compute) {}

const std::string* SearchLedger::find(const std::string& key) const {
  const auto it = known_.find(key);
  if (it == known_.end()) return nullptr;
  used_.insert(key);
  return &it->second;
}

bool SearchLedger::owns_next_missing() {
  const std::size_t i = missing_met_++;
  return compute_ && static_cast<int>(i % static_cast<std::size_t>(shard_.count)) + 1 == shard_.index;
}

void SearchLedger::record(const std::string& key, std::string bytes) {
  if (known_.count(key) || !fresh_.emplace(key, std::move(bytes)).second)
    throw std::logic_error("SearchLedger: entry " + key + " computed twice");
}

std::map<std::string, std::string> SearchLedger::entries() const {
  std::map<std::string, std::string> all = known_;
  for (const auto& [key, bytes] : fresh_) all.emplace(key, bytes);
  return all;
}

}  // namespace afsmc::proofs
