#pragma once
// Sound bounds for interval matrices (every bound holds for every matrix whose entries lie in the
// intervals; the arithmetic is outward-rounded, common/scalar.hpp).
//
// Spectral norm. For any A with |a_ij| ≤ b_ij, ‖A‖₂ ≤ ‖B‖₂ (|Ax| ≤ B|x| entrywise, and ‖·‖₂ is monotone
// on non-negative vectors), with B the magnitude matrix b_ij = max |a_ij|. ‖B‖₂² = ρ(BᵀB) is bounded by
// Collatz–Wielandt, ρ(C) ≤ max_i (Cx)_i / x_i for any x > 0 and C ≥ 0, with x from a power iteration in
// double (any x > 0 is sound; a good one is tight: exact for a diagonal B). Also ≤ ‖B‖_F and
// ≤ √(‖B‖₁‖B‖∞); the least of the three is returned.
//
// Least eigenvalue of the symmetric part S = (A + Aᵀ)/2. Lower bound by Gershgorin:
// λ_min(S) ≥ min_i (s_ii − Σ_{j≠i} |s_ij|). Upper bound by Rayleigh quotients: λ_min(S) ≤ uᵀSu / uᵀu for
// any u ≠ 0, taken for the unit vectors and for the least eigenvector of the midpoint matrix.
#include "common/scalar.hpp"

namespace afsmc::certify {

// max |x| over the interval (+inf when unbounded).
double magnitude(const Interval& x);

double spectral_norm_upper(const Mat3<Interval>& a);
Mat3<Interval> symmetric_part(const Mat3<Interval>& a);
double lambda_min_lower(const Mat3<Interval>& a);  // of the symmetric part
double lambda_min_upper(const Mat3<Interval>& a);  // of the symmetric part

}  // namespace afsmc::certify
