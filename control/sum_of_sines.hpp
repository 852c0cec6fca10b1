#pragma once
// Σ_k a_k sin(ω_k t + φ_k), the band-limited noise disturbance's hot loop (48 sines per evaluation in the
// default study: half of a Monte Carlo campaign's CPU with libm's sin).
//
// The sines come from SLEEF's 3.5-ulp sine without FMA: its AVX kernel, four at a time, where the CPU
// has AVX, else its SSE2 kernel, two at a time (libm instead picks an FMA or an SSE2 kernel by CPU, with
// different bits). The kernels run the same algorithm with the same roundings, so every x86-64 machine
// computes the same bits; where SSE2 is absent, SLEEF's portable scalar kernel (the tests check that
// the three agree bit for bit). The terms are added in order k = 0, 1, ..., as the plain loop does; the sum
// differs from libm's by at most the sines' own error, 3.5 ulp of each term.
#include <vector>

#include "control/trajectory.hpp"

namespace afsmc::control {

class SumOfSines {
 public:
  SumOfSines() = default;
  explicit SumOfSines(const std::vector<Sinusoid>& terms);
  double at(double t) const;
  // The same sum from SLEEF's portable scalar kernel and from its SSE2 kernel whatever the CPU: what at()
  // must equal bit for bit.
  double at_portable(double t) const;
  double at_sse2(double t) const;
  // Whether at() takes the AVX kernel (the CPU and the build have it).
  bool uses_avx() const { return avx_; }

 private:
  // out[k] = a sin(ω t + φ) of term first + k, k < n, by the AVX, SSE2 or portable kernel.
  void terms_of(std::size_t first, std::size_t n, double t, double* out) const;

  bool avx_ = false;
  // Apart and contiguous, so that two terms' arguments are one SSE2 multiply and add.
  std::vector<double> amplitude_, omega_, phase_;
};

}  // namespace afsmc::control
