#pragma once
// Branch-and-bound runs of a campaign shared by N processes in rounds (`--shard K/N`, campaign/campaign.hpp;
// the ledger and its rules: proofs/search_ledger.hpp). With Budget::ledger set, a run is taken from the
// ledger when an earlier round computed it, else it is pending (Result::pending, every figure NaN) and
// computed here when it is this shard's share, unless its inputs hold a NaN after an earlier pending run
// (they come from that run and would be wrong). A certificate whose next step depends on earlier runs
// stops where one of them is pending (pending_runs), so no shard computes a run the final walk would not
// ask for because an earlier one was not known; independent runs (the faces of B, the joints) are all
// met in one round and shared out.
//
// A run is keyed by its mode and threshold, the budget (not the wall-clock cap), the problem's name, box
// and inputs (Problem::inputs), and a fingerprint: the enclosure of the box and the value at its centre,
// so a problem whose undeclared constants differ is still told apart wherever they show at the root.
#include <cstddef>
#include <functional>
#include <string>

#include "certify/branch_bound.hpp"

namespace afsmc::certify {

struct RunSpec {
  const char* mode;  // "below" or "sup"
  double threshold;  // below: c; sup: the tolerance
  double floor;      // sup: the floor (-inf: none)
};

// The run through b.ledger (not null); `compute` runs it here (the engine, without the ledger).
Result shared_run(const Problem& p, const RunSpec& spec, const Budget& b, const std::function<Result()>& compute);

// What a pending run returns: every figure NaN, Result::pending set.
Result pending_result();

// The ledger's pending runs and searches so far (0 without a ledger): a step that depends on the runs
// since `mark` stops when pending_runs(b) > mark.
std::size_t pending_runs(const Budget& b);

// What a run's key and bytes are made of (tests).
std::string run_key(const Problem& p, const RunSpec& spec, const Budget& b);
std::string result_bytes(const Result& r);
Result result_from_bytes(const std::string& bytes);

}  // namespace afsmc::certify
