#pragma once
// `--continue MERGED --shard K/N --out part-K.json` of prove, report and gate: the next round of a
// campaign whose proof chain the shards share (campaign/campaign.hpp, proofs/search_ledger.hpp).
#include <string>

namespace afsmc::cli {

struct ContinueOptions {
  std::string command;  // "prove", "report", "gate"
  std::string merged;   // --continue
  std::string shard, out;
  int workers = 0;
};

// InputError for options that conflict with --continue is the caller's; this reads the merge (exit 2 when
// it is not an unfinished one of `command`), computes the shard and writes its part.
int continue_round(const ContinueOptions& o);

}  // namespace afsmc::cli
