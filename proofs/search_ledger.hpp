#pragma once
// The proof chain shared by N processes in rounds (`--shard K/N`, campaign/campaign.hpp). Each search of
// the chain needs the constants of earlier ones (μ, β1, β2 → (9) → (10) → the scale → C.*), so no split of
// it is final in one pass: in every round each shard walks the whole chain on the cells known so far (the
// state the round started from; an entry is one Ipopt start of a cell: a cell's starts are independent,
// search.cpp merges them in order, so "cell" below means a start of one) and
//   - takes a search whose every cell is known from those cells (the outcome is the unsharded one, bit for
//     bit: cells are computed and merged exactly as worst_case_search does),
//   - computes, of a search with cells missing, the missing cells it owns (the i-th missing cell met on the
//     walk belongs to shard i mod N + 1: the walk is the same in every shard, since it reads only the
//     state), and the search is pending; its outcome is NaN, not found,
//   - computes nothing for a pending search whose inputs (Objective::inputs) hold a NaN after an earlier
//     search was pending: its constants come from a pending search and would be wrong.
// The merge of a round's parts unions the cells; the next round goes one step further. Every round
// completes at least the first pending search (nothing before it is pending, so its cells are computed),
// so the chain completes after at most as many rounds as it has searches and runs; the default study's
// searches need two (O5, β1, β2 and V̇; then (9) and (10)), its certificates and trajectory sets four more
// (the campaign of `afsmc prove` and `afsmc gate`: six). A search is keyed by its name, sense, gain
// K and inputs, so a cell computed with inputs that later change is never taken for the final one. The
// branch-and-bound runs of the certificates C.* and R.* are entries of the same ledger, under the same
// rules (certify/shared_run.hpp).
#include <cstddef>
#include <map>
#include <set>
#include <string>

#include "common/shard.hpp"

namespace afsmc::proofs {

class SearchLedger {
 public:
  // `known`: the entries of the state the round starts from. `compute`: false for the assembly (the merge
  // and `--from`), which only reads.
  SearchLedger(std::map<std::string, std::string> known, ShardSpec shard, bool compute);

  // The entry of the round's starting state (never one computed in this round: the walk must read the
  // same state in every shard), or null.
  const std::string* find(const std::string& key) const;
  // Whether this shard computes the next missing item of the walk (and counts it as met).
  bool owns_next_missing();
  void record(const std::string& key, std::string bytes);
  // Whether the walk meets the missing entry `key` for the first time (a second meeting takes no share:
  // every shard counts it the same way, since the walk is the same).
  bool first_meeting(const std::string& key) { return met_.insert(key).second; }
  // A search (or the certificates) could not be completed from the known entries.
  void mark_pending() { ++pending_; }

  std::size_t pending() const { return pending_; }
  // The known entries and this shard's new ones.
  std::map<std::string, std::string> entries() const;
  // Known entries that no find() asked for: work an earlier round did that this walk did not need (0 when
  // the inputs and decisions of every search are declared, search.hpp: Objective::inputs).
  std::size_t unused() const { return known_.size() - used_.size(); }

 private:
  std::map<std::string, std::string> known_, fresh_;
  mutable std::set<std::string> used_;
  std::set<std::string> met_;
  ShardSpec shard_;
  bool compute_ = false;
  std::size_t missing_met_ = 0, pending_ = 0;
};

}  // namespace afsmc::proofs
