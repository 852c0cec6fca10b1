#include "control/sum_of_sines.hpp"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <sleef.h>

#if defined(AFSMC_SUM_OF_SINES_AVX)
#include "control/sum_of_sines_avx.hpp"
#endif

namespace afsmc::control {

SumOfSines::SumOfSines(const std::vector<Sinusoid>& terms) {
#if defined(AFSMC_SUM_OF_SINES_AVX)
  __builtin_cpu_init();                  // a no-op once libgcc's constructor ran; needed should this run before it
  avx_ = __builtin_cpu_supports("avx");  // set only where the OS saves the AVX registers too
#endif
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

void SumOfSines::terms_of(std::size_t first, std::size_t n, double t, double* out) const {
  const double *a = amplitude_.data() + first, *w = omega_.data() + first, *p = phase_.data() + first;
#if defined(AFSMC_SUM_OF_SINES_AVX)
  if (avx_) {
    detail::sine_terms_avx(a, w, p, n, t, out);
    return;
  }
#endif
#if defined(__SSE2__)
  const __m128d tt = _mm_set1_pd(t);
  std::size_t k = 0;
  for (; k + 1 < n; k += 2) {
    // ω t + φ and a·sin lane by lane: each a multiply or an add, rounded as the scalar expression is.
    const __m128d arg = _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(w + k), tt), _mm_loadu_pd(p + k));
    _mm_storeu_pd(out + k, _mm_mul_pd(_mm_loadu_pd(a + k), Sleef_sind2_u35sse2(arg)));
  }
  if (k < n) {
    double sines[2];
    _mm_storeu_pd(sines, Sleef_sind2_u35sse2(_mm_set1_pd(w[k] * t + p[k])));
    out[k] = a[k] * sines[0];
  }
#else
  for (std::size_t k = 0; k < n; ++k) out[k] = a[k] * Sleef_sind1_u35purec(w[k] * t + p[k]);
#endif
}

double SumOfSines::at(double t) const {
  constexpr std::size_t kChunk = 64;  // the terms, then their sum in order k = 0, 1, ...
  double buffer[kChunk];
  double f = 0.0;
  for (std::size_t start = 0; start < amplitude_.size(); start += kChunk) {
    const std::size_t len = std::min(kChunk, amplitude_.size() - start);
    terms_of(start, len, t, buffer);
    for (std::size_t k = 0; k < len; ++k) f += buffer[k];
  }
  return f;
}

double SumOfSines::at_sse2(double t) const {
  SumOfSines sse2 = *this;  // a test's reference: the copy is not what counts
  sse2.avx_ = false;
  return sse2.at(t);
}

}  // namespace afsmc::control
