#include "control/sum_of_sines.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <sleef.h>

namespace afsmc::control {

SumOfSines::SumOfSines(const std::vector<Sinusoid>& terms) {
  for (const Sinusoid& s : terms) {
    amplitude_.push_back(s.amplitude);
    omega_.push_back(s.omega);
    phase_.push_back(s.phase);
  }
}

double SumOfSines::at_portable(double t) const {
  double f = 0.0;
  for (std::size_t k = 0; k < amplitude_.size(); ++k)
    f += amplitude_[k] * Sleef_sind1_u35purec(omega_[k] * t + phase_[k]);
  return f;
}

#if defined(__SSE2__)
double SumOfSines::at(double t) const {
  const std::size_t n = amplitude_.size();
  const __m128d tt = _mm_set1_pd(t);
  double f = 0.0;
  std::size_t k = 0;
  for (; k + 1 < n; k += 2) {
    // ω t + φ lane by lane: a multiply and an add, rounded as the scalar expression is.
    const __m128d arg = _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(&omega_[k]), tt), _mm_loadu_pd(&phase_[k]));
    double sines[2];
    _mm_storeu_pd(sines, Sleef_sind2_u35sse2(arg));
    f += amplitude_[k] * sines[0];
    f += amplitude_[k + 1] * sines[1];
  }
  if (k < n) {
    double sines[2];
    _mm_storeu_pd(sines, Sleef_sind2_u35sse2(_mm_set1_pd(omega_[k] * t + phase_[k])));
    f += amplitude_[k] * sines[0];
  }
  return f;
}
#else
double SumOfSines::at(double t) const { return at_portable(t); }
#endif

}  // namespace afsmc::control
