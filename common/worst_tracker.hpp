#pragma once
// Accumulates the worst value of a sampled check and the state where it occurred, counting points
// that could not be evaluated, then turns that into Evidence. A NaN sample counts as not evaluated.
#include <cmath>
#include <limits>
#include <string>

#include "common/evidence.hpp"

namespace afsmc {

class WorstTracker {
 public:
  // larger_is_worse: residual-type checks (FAIL above tolerance); otherwise margin-type (FAIL below).
  WorstTracker(double tolerance, bool larger_is_worse = true) : tol_(tolerance), larger_(larger_is_worse) {}

  // Offer one evaluated value; `state` is called only when it becomes the new worst.
  template <class StateFn>
  void offer(double value, StateFn&& state) {
    if (!std::isfinite(value)) {
      ++skipped_;
      return;
    }
    ++evaluated_;
    const bool bad = larger_ ? value > tol_ : value < tol_;
    if (bad) ++violations_;
    if (evaluated_ == 1 || (larger_ ? value > worst_ : value < worst_)) {
      worst_ = value;
      counterexample_ = state();
    }
  }
  void skip() { ++skipped_; }

  std::size_t evaluated() const { return evaluated_; }
  std::size_t skipped() const { return skipped_; }
  std::size_t violations() const { return violations_; }
  double worst() const { return evaluated_ ? worst_ : std::numeric_limits<double>::quiet_NaN(); }

  // FAIL if any point violates; else INCONCLUSIVE if any point was not evaluated (or none was); else PASS.
  Verdict verdict() const {
    if (violations_ > 0) return Verdict::Fail;
    if (skipped_ > 0 || evaluated_ == 0) return Verdict::Inconclusive;
    return Verdict::Pass;
  }

  // Fills verdict, samples, worst, tolerance and counterexample of `e`.
  void fill(Evidence& e) const {
    e.verdict = verdict();
    e.samples = evaluated_ + skipped_;
    e.worst = worst();
    e.tolerance = tol_;
    e.counterexample = counterexample_;
    e.figures["points_evaluated"] = static_cast<double>(evaluated_);
    e.figures["points_not_evaluated"] = static_cast<double>(skipped_);
    e.figures["points_violating"] = static_cast<double>(violations_);
  }

 private:
  double tol_;
  bool larger_;
  double worst_ = 0.0;
  std::size_t evaluated_ = 0, skipped_ = 0, violations_ = 0;
  std::map<std::string, std::vector<double>> counterexample_;
};

}  // namespace afsmc
