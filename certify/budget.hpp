#pragma once
// The branch-and-bound budget of a [certify] configuration; `boxes` reports each run's boxes (may be empty).
#include <algorithm>
#include <thread>

#include "certify/branch_bound.hpp"
#include "certify/certify_config.hpp"

namespace afsmc::certify {

inline Budget budget_of(const CertifyConfig& c, const ProgressFn& boxes = {}) {
  Budget b;
  b.progress = boxes;
  b.max_boxes = static_cast<std::size_t>(c.max_boxes);
  b.max_seconds = c.max_seconds;
  b.threads =
      c.threads > 0 ? c.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));  // 0: all cores
  return b;
}

}  // namespace afsmc::certify
