#include "common/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace afsmc {

ProgressReporter::ProgressReporter(std::ostream& out, bool enabled, Clock::duration delay)
    : out_(out), enabled_(enabled), delay_(delay) {}

ProgressReporter::~ProgressReporter() { clear(); }

bool ProgressReporter::wanted(bool quiet) { return !quiet && isatty(STDERR_FILENO) != 0; }

ProgressFn ProgressReporter::callback() {
  if (!enabled_) return {};
  return [this](const std::string& stage, const char* unit, std::size_t done, std::size_t total) {
    update(stage, unit, done, total);
  };
}

std::function<void(const std::string&)> ProgressReporter::stage_callback() {
  if (!enabled_) return {};
  return [this](const std::string& stage) { update(stage, "", 0, 0); };
}

void ProgressReporter::update(const std::string& stage, const char* unit, std::size_t done, std::size_t total) {
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  if (stage.empty()) return clear_locked();
  const auto [it, fresh] = starts_.try_emplace(stage, now);
  const Clock::duration elapsed = now - it->second;
  const bool last = total > 0 && done >= total;
  if (last) starts_.erase(it);
  // Only steps longer than `delay_` are shown; a new stage clears the line, most likely of one that ended.
  if (elapsed < delay_) {
    if (fresh) clear_locked();
    return;
  }
  // Redrawn at most ten times a second, so that fast items do not flood a slow terminal; the last item
  // of a shown stage is always drawn.
  if (!last && shown_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  const double secs = std::chrono::duration<double>(elapsed).count();
  std::string line = "afsmc: " + stage + ": ";
  if (total > 0) line += std::to_string(done) + "/" + std::to_string(total) + " " + unit + ", ";
  line += format_duration(secs) + " elapsed";
  if (done > 0 && done < total)  // the rest at the mean rate so far
    line += ", ~" + format_duration(secs * static_cast<double>(total - done) / static_cast<double>(done)) + " left";
  out_ << "\r\033[K" << line << std::flush;
  shown_ = true;
  last_draw_ = now;
}

void ProgressReporter::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  clear_locked();
}

void ProgressReporter::clear_locked() {
  if (shown_) out_ << "\r\033[K" << std::flush;
  shown_ = false;
}

ProgressFn prefixed(ProgressFn f, std::string prefix) {
  if (!f) return {};
  return [f = std::move(f), prefix = std::move(prefix)](const std::string& stage, const char* unit, std::size_t done,
                                                        std::size_t total) {
    f(stage.empty() ? stage : prefix + stage, unit, done, total);  // "" still clears
  };
}

std::string format_duration(double seconds) {
  char buf[64];
  if (!(seconds >= 0) || !std::isfinite(seconds)) return "?";
  if (seconds < 10) std::snprintf(buf, sizeof buf, "%.1f s", seconds);
  else if (seconds < 60) std::snprintf(buf, sizeof buf, "%.0f s", seconds);
  else {
    const long s = std::lround(seconds);
    std::snprintf(buf, sizeof buf, "%ld min %ld s", s / 60, s % 60);
  }
  return buf;
}

}  // namespace afsmc
