#pragma once
// SumOfSines' four-lane kernel (control/sum_of_sines_avx.cpp, the one file compiled with -mavx).
#include <cstddef>

namespace afsmc::control::detail {

// out[k] = a[k] sin(w[k] t + p[k]) for k < n: call only where the CPU has AVX.
void sine_terms_avx(const double* a, const double* w, const double* p, std::size_t n, double t, double* out);

}  // namespace afsmc::control::detail
