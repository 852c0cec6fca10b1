#include "proofs/dense_ldlt.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace afsmc::proofs {
namespace {

// Bunch–Kaufman's growth bound: a 1×1 pivot must be at least alpha times its column's largest entry.
const double kAlpha = (1.0 + std::sqrt(17.0)) / 8.0;

struct Dense {
  int n;
  double* a;
  double& operator()(int i, int j) { return a[static_cast<std::size_t>(j) * n + i]; }
};

void swap_symmetric(Dense& m, int p, int q) {
  if (p == q) return;
  for (int j = 0; j < m.n; ++j) std::swap(m(p, j), m(q, j));
  for (int i = 0; i < m.n; ++i) std::swap(m(i, p), m(i, q));
}

// The pivot of step k: its size (1 or 2) and the row brought to k + size − 1; 0 when the column is zero.
std::pair<int, int> choose_pivot(Dense& m, int k, double zero) {
  const double absakk = std::abs(m(k, k));
  int imax = k;
  double colmax = 0.0;
  for (int i = k + 1; i < m.n; ++i)
    if (std::abs(m(i, k)) > colmax) colmax = std::abs(m(i, k)), imax = i;
  if (std::max(absakk, colmax) <= zero) return {0, k};
  if (absakk >= kAlpha * colmax) return {1, k};
  double rowmax = 0.0;
  for (int j = k; j < m.n; ++j)
    if (j != imax) rowmax = std::max(rowmax, std::abs(m(imax, j)));
  if (absakk >= kAlpha * colmax * (colmax / rowmax)) return {1, k};
  if (std::abs(m(imax, imax)) >= kAlpha * rowmax) return {1, imax};
  return {2, imax};
}

void eliminate_1x1(Dense& m, int k) {
  const double d = m(k, k);
  for (int j = k + 1; j < m.n; ++j) {
    const double tj = m(j, k);
    for (int i = k + 1; i < m.n; ++i) m(i, j) -= m(i, k) * tj / d;
  }
  for (int i = k + 1; i < m.n; ++i) m(i, k) /= d;
}

void eliminate_2x2(Dense& m, int k) {
  const double a = m(k, k), b = m(k + 1, k), c = m(k + 1, k + 1);
  const double det = a * c - b * b;
  for (int j = k + 2; j < m.n; ++j) {
    const double w1 = m(j, k), w2 = m(j, k + 1);
    const double l1 = (w1 * c - w2 * b) / det, l2 = (w2 * a - w1 * b) / det;  // [w1 w2] D⁻¹
    for (int i = k + 2; i < m.n; ++i) m(i, j) -= l1 * m(i, k) + l2 * m(i, k + 1);
  }
  for (int i = k + 2; i < m.n; ++i) {
    const double w1 = m(i, k), w2 = m(i, k + 1);
    m(i, k) = (w1 * c - w2 * b) / det;
    m(i, k + 1) = (w2 * a - w1 * b) / det;
  }
}

// Eigenvalues below zero of a 2×2 block [a b; b c] with det ≠ 0.
int negative_2x2(double a, double c, double det) {
  if (det < 0) return 1;
  return a + c < 0 ? 2 : 0;
}

}  // namespace

LdltResult ldlt_factor_in_place(int n, double* a, int* swap, int* block) {
  LdltResult r;
  for (std::size_t i = 0; i < static_cast<std::size_t>(n) * n; ++i) {
    if (!std::isfinite(a[i])) {
      r.status = LdltResult::Status::NotFinite;
      return r;
    }
  }
  const double zero = 0.0;  // MA27's default CNTL(3): only a column of zeros is singular
  Dense m{n, a};
  for (int k = 0; k < n; ++k) block[k] = 0;
  for (int k = 0; k < n;) {
    const auto [size, row] = choose_pivot(m, k, zero);
    if (size == 0) {
      r.status = LdltResult::Status::Singular;
      r.rank = k;
      return r;
    }
    swap_symmetric(m, k + size - 1, row);
    swap[k] = row;
    block[k] = size;
    if (size == 1) {
      if (m(k, k) < 0) ++r.negative;
      eliminate_1x1(m, k);
    } else {
      const double det = m(k, k) * m(k + 1, k + 1) - m(k + 1, k) * m(k + 1, k);
      if (!(std::abs(det) > zero)) {
        r.status = LdltResult::Status::Singular;
        r.rank = k;
        return r;
      }
      r.negative += negative_2x2(m(k, k), m(k + 1, k + 1), det);
      eliminate_2x2(m, k);
    }
    k += size;
  }
  r.rank = n;
  return r;
}

void ldlt_solve_in_place(int n, const double* a, const int* swap, const int* block, double* b) {
  const auto L = [&](int i, int j) { return a[static_cast<std::size_t>(j) * n + i]; };
  for (int k = 0; k < n; k += block[k]) std::swap(b[k + block[k] - 1], b[swap[k]]);
  for (int k = 0; k < n; k += block[k]) {  // L y = P b, then D z = y
    const int size = block[k];
    for (int i = k + size; i < n; ++i) {
      b[i] -= L(i, k) * b[k];
      if (size == 2) b[i] -= L(i, k + 1) * b[k + 1];
    }
    if (size == 1) {
      b[k] /= L(k, k);
    } else {
      const double p = L(k, k), q = L(k + 1, k + 1), d = L(k + 1, k), det = p * q - d * d;
      const double y0 = b[k], y1 = b[k + 1];
      b[k] = (q * y0 - d * y1) / det;
      b[k + 1] = (p * y1 - d * y0) / det;
    }
  }
  for (int last = n - 1; last >= 0;) {  // Lᵀ x = z, block by block from the last; then Pᵀ
    const int k = block[last] == 0 ? last - 1 : last;
    for (int c = k; c <= last; ++c)
      for (int i = last + 1; i < n; ++i) b[c] -= L(i, c) * b[i];
    last = k - 1;
  }
  for (int last = n - 1; last >= 0;) {
    const int k = block[last] == 0 ? last - 1 : last;
    std::swap(b[last], b[swap[k]]);
    last = k - 1;
  }
}

LdltResult ldlt_factor(int n, std::vector<double> a, LdltFactor& f) {
  f.n = n;
  f.a = std::move(a);
  f.swap.assign(static_cast<std::size_t>(n), 0);
  f.block.assign(static_cast<std::size_t>(n), 0);
  return ldlt_factor_in_place(n, f.a.data(), f.swap.data(), f.block.data());
}

void ldlt_solve(const LdltFactor& f, double* b) {
  ldlt_solve_in_place(f.n, f.a.data(), f.swap.data(), f.block.data(), b);
}

}  // namespace afsmc::proofs
