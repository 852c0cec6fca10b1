// HSL MA27's calling contract (MA27ID, MA27AD, MA27BD, MA27CD: Fortran names, every argument by reference,
// 1-based indices) over the dense factorisation of proofs/dense_ldlt.hpp, built as a shared library that Ipopt
// loads in place of HSL's (proofs/ipopt_problem.cpp, `linear_solver ma27`). Ipopt's MA27 interface reads:
// from MA27AD, INFO(1) (0, or an error) and INFO(5), INFO(6), the reals and integers the factor needs; from
// MA27BD, INFO(1) (0; −3 or −4 with INFO(2) the size needed when IW or A is short; 3 with INFO(2) the rank
// when singular), INFO(15) the negative eigenvalues, INFO(12), INFO(13) compressions (0), and MAXFRT, which
// sizes the W it passes to MA27CD (NSTEPS sizes IW1). A holds the NZ values on entry to MA27BD; the dense
// factor goes after them, its bookkeeping in IW, both of which Ipopt keeps for MA27CD.
#include <cstddef>

#include "proofs/dense_ldlt.hpp"

namespace {

using afsmc::proofs::LdltResult;

constexpr int kHeader = 3;  // IW(1) = N, IW(2) = NZ, IW(3) = offset of the factor in A

int reals_needed(int n, int nz) { return nz + n * n; }
int integers_needed(int n) { return kHeader + 2 * n; }

void clear_info(int* info) {
  for (int i = 0; i < 20; ++i) info[i] = 0;
}

}  // namespace

extern "C" {

void ma27id_(int* icntl, double* cntl) {
  for (int i = 0; i < 30; ++i) icntl[i] = 0;
  for (int i = 0; i < 5; ++i) cntl[i] = 0.0;
  cntl[0] = 0.1;
}

void ma27ad_(int* N, int* NZ, const int* irn, const int* icn, int* /*iw*/, int* /*liw*/, int* ikeep, int* /*iw1*/,
             int* nsteps, int* iflag, int* /*icntl*/, double* /*cntl*/, int* info, double* ops) {
  clear_info(info);
  const int n = *N, nz = *NZ;
  for (int k = 0; k < nz; ++k)
    if (irn[k] < 1 || irn[k] > n || icn[k] < 1 || icn[k] > n) info[0] = 1;  // out of range: Ipopt stops
  if (n < 1) info[0] = -1;
  for (int i = 0; i < 3 * n; ++i) ikeep[i] = i % n + 1;
  *nsteps = 1;
  *iflag = info[0];
  info[4] = reals_needed(n, nz);
  info[5] = integers_needed(n);
  *ops = static_cast<double>(n) * n * n / 3.0;
}

void ma27bd_(int* N, int* NZ, const int* irn, const int* icn, double* a, int* la, int* iw, int* liw, int* /*ikeep*/,
             int* /*nsteps*/, int* maxfrt, int* /*iw1*/, int* /*icntl*/, double* /*cntl*/, int* info) {
  clear_info(info);
  const int n = *N, nz = *NZ;
  *maxfrt = n;
  if (*la < reals_needed(n, nz)) {
    info[0] = -4;
    info[1] = reals_needed(n, nz);
    return;
  }
  if (*liw < integers_needed(n)) {
    info[0] = -3;
    info[1] = integers_needed(n);
    return;
  }
  double* dense = a + nz;  // after the values: the first NZ entries of A are read below, never written
  for (std::size_t i = 0; i < static_cast<std::size_t>(n) * n; ++i) dense[i] = 0.0;
  for (int k = 0; k < nz; ++k) {  // MA27 sums repeated entries, and (i, j) stands for (j, i)
    const int i = irn[k] - 1, j = icn[k] - 1;
    dense[static_cast<std::size_t>(j) * n + i] += a[k];
    if (i != j) dense[static_cast<std::size_t>(i) * n + j] += a[k];
  }
  iw[0] = n;
  iw[1] = nz;
  iw[2] = nz;
  const LdltResult r = afsmc::proofs::ldlt_factor_in_place(n, dense, iw + kHeader, iw + kHeader + n);
  if (r.status == LdltResult::Status::NotFinite) {
    info[0] = -1;  // not a code Ipopt retries: a fatal error in the step, so the solve ends unconverged
    return;
  }
  if (r.status == LdltResult::Status::Singular) {
    info[0] = 3;
    info[1] = r.rank;
  }
  info[14] = r.negative;
}

void ma27cd_(int* N, double* a, int* /*la*/, int* iw, int* /*liw*/, double* /*w*/, int* /*maxfrt*/, double* rhs,
             int* /*iw1*/, int* /*nsteps*/, int* /*icntl*/, void* /*info*/) {
  afsmc::proofs::ldlt_solve_in_place(*N, a + iw[2], iw + kHeader, iw + kHeader + *N, rhs);
}

}  // extern "C"
