#pragma once
// Evaluating a property's cases outside rapidcheck, so that several properties can run at once.
//
// rapidcheck keeps its generation state in process-wide statics (rc::detail::ImplicitParam), so two
// checkProperty calls must never overlap (rapidcheck_lock). The expensive part of a case is its evaluation
// (a simulation), a pure function of the case. run_property therefore runs rapidcheck in passes under the
// lock: a case whose observation is known (from an earlier pass, at the same call and with the same shown
// value) gets it; the first unknown one is queued and assumed to hold, and so are the following ones until
// the pass ends. Outside the lock the queue is evaluated in call order, up to the first observation that is
// not Holds (after it rapidcheck takes another path: a discard changes the size of the next case, a failure
// starts shrinking). The next pass replays the known prefix. A pass that needed no assumption is the run:
// rapidcheck saw exactly the observations, in exactly the order, of a sequential run with the evaluations
// inline, so the results (and the evidence bytes) are those of that run whatever the thread count.
#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "properties/observation.hpp"

namespace afsmc::properties {

// Serialises every use of rapidcheck's process-wide generation state. Process-wide itself: it guards
// rapidcheck's statics, which are shared by every caller in the process.
std::mutex& rapidcheck_lock();

class CaseOracle {
 public:
  // Starts a pass: calls are counted from 0 again, nothing queued.
  void begin_pass();
  // The observation of this call's case when known; otherwise `screen` runs now (kept when it decides:
  // screens may cost more than a replay), and when it does not, `evaluate` is queued and Holds assumed.
  Observation observe(std::string shown, const std::function<std::optional<Observation>()>& screen,
                      std::function<Observation()> evaluate);
  // True when the pass just run assumed nothing: its result is the property's.
  bool complete() const { return assumed_ == 0; }
  // True when the last observe() assumed (its case must not be classified: the pass is replayed).
  bool last_assumed() const { return last_assumed_; }
  // Evaluates the queue in call order up to the first observation that is not Holds (outside the lock).
  void evaluate_queued();
  std::size_t evaluations() const { return evaluations_; }

 private:
  struct Slot {
    std::string shown;                // rc::toString of the case at this call
    std::optional<Observation> seen;  // its observation, once evaluated
  };
  std::vector<Slot> slots_;
  std::vector<std::pair<std::size_t, std::function<Observation()>>> queue_;
  std::size_t call_ = 0, assumed_ = 0, evaluations_ = 0;
  bool last_assumed_ = false;
};

}  // namespace afsmc::properties
