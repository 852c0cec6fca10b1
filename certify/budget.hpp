#pragma once
// The branch-and-bound budget of a [certify] configuration; `boxes` reports each run's boxes (may be empty);
// `ledger`: a shared campaign's (certify/shared_run.hpp), or null.
#include <algorithm>
#include <thread>

#include "certify/branch_bound.hpp"
#include "certify/certify_config.hpp"

namespace afsmc::certify {

inline Budget budget_of(const CertifyConfig& c, const ProgressFn& boxes = {}, proofs::SearchLedger* ledger = nullptr) {
  Budget b;
  b.progress = boxes;
  b.ledger = ledger;
  b.pieces = static_cast<std::size_t>(std::max(1, c.pieces));
  b.max_boxes = static_cast<std::size_t>(c.max_boxes);
  b.max_seconds = c.max_seconds;
  b.threads =
      c.threads > 0 ? c.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));  // 0: all cores
  return b;
}

}  // namespace afsmc::certify
