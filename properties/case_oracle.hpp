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
//
// Parts (campaign shards, campaign/campaign.hpp). Debian's rapidcheck draws the case of each attempt from the
// attempt's index and a size that depends on what held before (r.split() per attempt; sizeFor(successes)
// plus recent discards / 10), so a part cannot start in the middle of the run unless it knows the outcomes
// before. Screens are cheap and decide the same case the same way everywhere, so every part runs them for
// every case; what a part cannot know is an evaluation outside its share. A windowed oracle evaluates the
// unscreened cases whose evaluation index lies in its window and presumes the others hold. The presumption
// is the whole run's history when every evaluated case before the window held; if one of the window's own
// evaluations does not hold, rapidcheck's path from there (the next size, or the shrinking) differs: the
// first part (window from 0, nothing presumed before it) follows it to the end of the run; a later part
// stops there (its presumption may be false, and following would cost every part that finds a failure of
// its own a whole shrinking). Merged in part order up to and including the first part whose own
// evaluations did not all hold, the parts' records are every evaluation of the whole run at the same calls
// up to that part's first non-holding one; when that part is not the first, the merged run evaluates what
// follows it itself (the shrinking of a failure, or the search after an evaluated discard).
#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "properties/observation.hpp"

namespace afsmc::properties {

// A part's share of the evaluations: the unscreened cases with evaluation index in [lo, hi).
struct CaseWindow {
  std::size_t lo = 0;
  std::size_t hi = static_cast<std::size_t>(-1);
};

// One evaluation of a run, at the oracle's call index (what a part hands to the merge).
struct RecordedCase {
  std::size_t call = 0;
  std::string shown;  // rc::toString of the case
  Observation observation;
};

// Serialises every use of rapidcheck's process-wide generation state. Process-wide itself: it guards
// rapidcheck's statics, which are shared by every caller in the process.
std::mutex& rapidcheck_lock();

class CaseOracle {
 public:
  CaseOracle() = default;
  // A part of the run (see above).
  explicit CaseOracle(CaseWindow window) : window_(window), windowed_(true) {}
  // Evaluations known before the first pass (the merged parts' records): asked for again at the same call
  // with the same shown value, they are not evaluated.
  void preload(const std::vector<RecordedCase>& known);
  // The evaluations this oracle made itself and the last pass used, in call order.
  std::vector<RecordedCase> recorded() const;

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
  // Gap: a call the preloaded records skip (a part screened it); decided when asked.
  enum class Source { Screen, Evaluation, Presumed, Preloaded, Gap };
  struct Slot {
    std::string shown;                // rc::toString of the case at this call
    std::optional<Observation> seen;  // its observation, once screened or evaluated
    Source source = Source::Screen;
    std::size_t evaluation = 0;  // for an unscreened case: its index among them (the window's measure)
  };
  bool in_window(std::size_t evaluation) const { return evaluation >= window_.lo && evaluation < window_.hi; }
  void update_broken();
  std::vector<Slot> slots_;
  std::vector<std::pair<std::size_t, std::function<Observation()>>> queue_;
  std::size_t call_ = 0, assumed_ = 0, evaluations_ = 0;
  std::size_t unscreened_ = 0;  // unscreened cases so far in this pass
  bool last_assumed_ = false;
  CaseWindow window_;
  bool windowed_ = false;
  bool window_broken_ = false;
};

}  // namespace afsmc::properties
