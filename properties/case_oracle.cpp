#include "properties/case_oracle.hpp"

namespace afsmc::properties {

std::mutex& rapidcheck_lock() {
  static std::mutex m;
  return m;
}

void CaseOracle::begin_pass() {
  call_ = 0;
  assumed_ = 0;
  queue_.clear();
}

Observation CaseOracle::observe(std::string shown, const std::function<std::optional<Observation>()>& screen,
                                std::function<Observation()> evaluate) {
  const std::size_t i = call_++;
  last_assumed_ = false;
  if (i < slots_.size()) {
    if (slots_[i].shown == shown) {
      if (slots_[i].seen) return *slots_[i].seen;
    } else {
      slots_.resize(i);  // rapidcheck took another path here: what was seen beyond is stale
    }
  }
  if (i >= slots_.size()) {
    slots_.push_back({std::move(shown), screen()});
    if (slots_[i].seen) return *slots_[i].seen;
  }
  ++assumed_;
  last_assumed_ = true;
  queue_.emplace_back(i, std::move(evaluate));
  Observation o;
  o.outcome = Outcome::Holds;  // an assumption of this pass only; complete() is then false
  o.detail = "assumed until evaluated";
  return o;
}

void CaseOracle::evaluate_queued() {
  for (auto& [i, evaluate] : queue_) {
    Observation o = evaluate();
    ++evaluations_;
    const bool held = o.outcome == Outcome::Holds;
    slots_[i].seen = std::move(o);
    if (!held) break;  // rapidcheck goes another way from here: the rest of the queue may never be asked for
  }
  queue_.clear();
}

}  // namespace afsmc::properties
