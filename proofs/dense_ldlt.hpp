#pragma once
// A dense symmetric-indefinite factorisation P A Pᵀ = L D Lᵀ with Bunch–Kaufman pivoting (D of 1×1 and 2×2
// blocks), and its inertia: the linear solver under Ipopt for the searches' KKT systems (proofs/ma27_interface.cpp).
// Those systems have at most a few dozen rows, where a sparse solver's per-call set-up costs more than the
// O(n³/3) elimination.
#include <vector>

namespace afsmc::proofs {

struct LdltFactor {
  int n = 0;
  std::vector<double> a;   // column-major n×n: L below the diagonal (unit diagonal implied), D on and next to it
  std::vector<int> swap;   // step k exchanged rows/columns k' and swap[k] (k' = k, or k + 1 for a 2×2 block)
  std::vector<int> block;  // 1: a 1×1 pivot at k; 2: a 2×2 pivot at k, k + 1 (and 0 at k + 1)
};

struct LdltResult {
  enum class Status { Ok, Singular, NotFinite };
  Status status = Status::Ok;
  int rank = 0;      // pivots above the zero threshold (n when Ok)
  int negative = 0;  // eigenvalues of A below zero (Sylvester: those of D)
};

// In place on caller-owned storage (Ipopt's MA27 workspaces): `a` column-major n×n with both triangles set,
// `swap` and `block` of n entries each.
LdltResult ldlt_factor_in_place(int n, double* a, int* swap, int* block);
void ldlt_solve_in_place(int n, const double* a, const int* swap, const int* block, double* b);

// Factorises the symmetric n×n matrix `a` (column-major, both triangles set). A step whose candidate pivots
// are all zero makes the matrix Singular, with the rank reached (MA27 with its default CNTL(3) = 0); Ipopt
// judges near-singularity itself, from the solution's residual.
LdltResult ldlt_factor(int n, std::vector<double> a, LdltFactor& f);
// x = A⁻¹ b in place, from a factor whose status was Ok.
void ldlt_solve(const LdltFactor& f, double* b);

}  // namespace afsmc::proofs
