// Compiled with -mavx (no FMA, so the roundings are the SSE2 kernel's). It includes nothing with inline
// C++ functions: an AVX copy of a function other files also use could be the one the linker keeps, and
// run on a CPU without AVX.
#include "control/sum_of_sines_avx.hpp"

#include <immintrin.h>
#include <sleef.h>

namespace afsmc::control::detail {

void sine_terms_avx(const double* a, const double* w, const double* p, std::size_t n, double t, double* out) {
  const __m256d tt = _mm256_set1_pd(t);
  std::size_t k = 0;
  for (; k + 3 < n; k += 4) {
    // ω t + φ and a·sin lane by lane: each a multiply or an add, rounded as the scalar expression is.
    const __m256d arg = _mm256_add_pd(_mm256_mul_pd(_mm256_loadu_pd(w + k), tt), _mm256_loadu_pd(p + k));
    _mm256_storeu_pd(out + k, _mm256_mul_pd(_mm256_loadu_pd(a + k), Sleef_sind4_u35avx(arg)));
  }
  if (k < n) {  // the last one to three terms; the unused lanes take 0·sin(0)
    double args[4] = {0.0, 0.0, 0.0, 0.0}, amps[4] = {0.0, 0.0, 0.0, 0.0}, terms[4];
    for (std::size_t j = 0; k + j < n; ++j) {
      args[j] = w[k + j] * t + p[k + j];
      amps[j] = a[k + j];
    }
    _mm256_storeu_pd(terms, _mm256_mul_pd(_mm256_loadu_pd(amps), Sleef_sind4_u35avx(_mm256_loadu_pd(args))));
    for (std::size_t j = 0; k + j < n; ++j) out[k + j] = terms[j];
  }
}

}  // namespace afsmc::control::detail
