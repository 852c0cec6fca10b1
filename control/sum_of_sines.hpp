#pragma once
// Σ_k a_k sin(ω_k t + φ_k), the band-limited noise disturbance's hot loop (48 sines per evaluation in the
// default study: half of a Monte Carlo campaign's CPU with libm's sin).
//
// The sines come from SLEEF's 3.5-ulp sine pinned to SSE2, two at a time: no FMA and no run-time
// dispatch, so every x86-64 machine computes the same bits (libm picks an FMA or an SSE2 kernel by CPU).
// Where SSE2 is absent, SLEEF's portable scalar kernel of the same algorithm (the test checks that the
// two agree bit for bit). The terms are added in order k = 0, 1, ..., as the plain loop does; the sum
// differs from libm's by at most the sines' own error, 3.5 ulp of each term.
#include <vector>

#include "control/trajectory.hpp"

namespace afsmc::control {

class SumOfSines {
 public:
  SumOfSines() = default;
  explicit SumOfSines(const std::vector<Sinusoid>& terms);
  double at(double t) const;
  // The same sum from SLEEF's portable scalar kernel: what at() must equal bit for bit.
  double at_portable(double t) const;

 private:
  // Apart and contiguous, so that two terms' arguments are one SSE2 multiply and add.
  std::vector<double> amplitude_, omega_, phase_;
};

}  // namespace afsmc::control
