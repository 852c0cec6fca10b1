#include "properties/case_oracle.hpp"

#include <algorithm>

namespace afsmc::properties {

std::mutex& rapidcheck_lock() {
  static std::mutex m;
  return m;
}

void CaseOracle::begin_pass() {
  call_ = 0;
  assumed_ = 0;
  unscreened_ = 0;
  queue_.clear();
  update_broken();
}

void CaseOracle::update_broken() {
  window_broken_ = false;
  for (const Slot& slot : slots_)
    if (slot.source == Source::Evaluation && slot.seen && slot.seen->outcome != Outcome::Holds &&
        in_window(slot.evaluation))
      window_broken_ = true;
}

void CaseOracle::preload(const std::vector<RecordedCase>& known) {
  slots_.clear();
  for (const RecordedCase& r : known) {
    if (r.call < slots_.size()) continue;                           // recorded twice: the first stands
    slots_.resize(r.call, Slot{"", std::nullopt, Source::Gap, 0});  // calls between records: screened when asked
    slots_.push_back({r.shown, r.observation, Source::Preloaded, 0});
  }
}

std::vector<RecordedCase> CaseOracle::recorded() const {
  std::vector<RecordedCase> out;
  for (std::size_t i = 0; i < std::min(call_, slots_.size()); ++i)
    if (slots_[i].source == Source::Evaluation && slots_[i].seen) out.push_back({i, slots_[i].shown, *slots_[i].seen});
  return out;
}

Observation CaseOracle::observe(std::string shown, const std::function<std::optional<Observation>()>& screen,
                                std::function<Observation()> evaluate) {
  const std::size_t i = call_++;
  last_assumed_ = false;
  const bool gap = i < slots_.size() && slots_[i].source == Source::Gap;
  if (i < slots_.size() && !gap) {
    if (slots_[i].shown == shown) {
      if (slots_[i].source != Source::Screen) ++unscreened_;
      if (slots_[i].seen) return *slots_[i].seen;
    } else {
      slots_.resize(i);  // rapidcheck took another path here: what was seen beyond is stale
    }
  }
  if (i >= slots_.size() || gap) {
    Slot slot{std::move(shown), screen(), Source::Screen, 0};
    if (!slot.seen) {
      slot.source = Source::Evaluation;
      slot.evaluation = unscreened_++;
      // After a break the first part follows the run to its end (nothing before it was presumed); a later
      // part stops: its presumption may be what broke, and the merge finishes the run from its record.
      const bool presume = window_broken_ ? window_.lo > 0 : !in_window(slot.evaluation);
      if (windowed_ && presume) {
        Observation held;
        held.outcome = Outcome::Holds;
        held.detail = "presumed: another part's case";
        slot.seen = held;
        slot.source = Source::Presumed;
      }
    }
    if (gap) slots_[i] = std::move(slot);
    else slots_.push_back(std::move(slot));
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
    if (!held) {
      // rapidcheck goes another way from here: the rest of the queue may never be asked for, and what a
      // windowed oracle presumed after this call no longer follows (the next pass sees the break).
      if (windowed_ && in_window(slots_[i].evaluation)) slots_.resize(i + 1);
      break;
    }
  }
  queue_.clear();
}

}  // namespace afsmc::properties
