#pragma once
// Progress of long work, for a person at a terminal: one line on stderr, rewritten in place,
//   "afsmc: O9: bound (9): 37/128 starts, 4.1 s elapsed, ~10 s left"
// shown only once a stage has run for a second, and only when the reporter is enabled, which the CLI
// does when stderr is a terminal and --quiet was not given: logs, pipes and report bytes never see it.
// The CLI makes one reporter per command and hands ProgressFn callbacks down through the options structs
// of the work (no global state); an empty ProgressFn means "nobody is watching" and costs nothing.
#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <mutex>
#include <ostream>
#include <string>

namespace afsmc {

// Called after each item of a stage: `done` of `total` items (its unit, e.g. "runs", in `unit`); total = 0
// for a stage without a count (only its elapsed time is shown); done = total > 0 ends the stage (a later call
// of the same name starts afresh); an empty `stage` only clears the line, before other output to the same
// stream. Must be callable from several threads at once (the reporter's is).
using ProgressFn = std::function<void(const std::string& stage, const char* unit, std::size_t done, std::size_t total)>;

class ProgressReporter {
 public:
  using Clock = std::chrono::steady_clock;
  // Writes to `out` only when `enabled`; `delay`: how long a stage runs before it is shown.
  ProgressReporter(std::ostream& out, bool enabled, Clock::duration delay = std::chrono::seconds(1));
  ~ProgressReporter();  // clears the line it left
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  // Enabled = not --quiet and stderr (fd 2) a terminal: the rule every command applies.
  static bool wanted(bool quiet);

  bool enabled() const { return enabled_; }
  // A callback into this reporter (which must outlive it), or an empty one when disabled.
  ProgressFn callback();
  // The same for the stage-name hooks (proofs::Progress, certify::Progress): a stage without a count.
  std::function<void(const std::string&)> stage_callback();
  void update(const std::string& stage, const char* unit, std::size_t done, std::size_t total);
  // Clears the line if one is shown, before other output is written to the same stream.
  void clear();

 private:
  void clear_locked();

  std::ostream& out_;
  const bool enabled_;
  const Clock::duration delay_;
  std::mutex mutex_;  // updates come from worker threads
  // Each running stage has its own clock: two stages counted on two threads share the line (the latest
  // update is shown) without restarting each other's elapsed time.
  std::map<std::string, Clock::time_point> starts_;
  Clock::time_point last_draw_{};
  bool shown_ = false;
};

// `f` with `prefix` before every stage name but the empty one (empty when `f` is).
ProgressFn prefixed(ProgressFn f, std::string prefix);

// "1.2 s", "42 s", "3 min 5 s": durations as a person reads them.
std::string format_duration(double seconds);

}  // namespace afsmc
