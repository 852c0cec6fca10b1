#pragma once
// Every coefficient finite. Eigen's allFinite compares (x - x) with itself through an unrolled call of its
// own, which the simulator paid at every sample and right-hand side (≈ 2 % of a Monte Carlo run); this one
// is inlined. Plain double matrices and vectors only (std::isfinite of each coefficient).
#include <Eigen/Core>
#include <cmath>

namespace afsmc {

template <class Derived>
bool all_finite(const Eigen::DenseBase<Derived>& m) {
  for (Eigen::Index i = 0; i < m.size(); ++i)
    if (!std::isfinite(m.coeff(i))) return false;
  return true;
}

}  // namespace afsmc
