#pragma once
// The spectral norm of a 3×3 matrix in double: the one definition the structural checks, the searches'
// re-evaluation, the certificates' attained values and the properties use.
#include <Eigen/SVD>

#include "common/scalar.hpp"

namespace afsmc {

// ‖A‖₂, the largest singular value (Jacobi SVD).
inline double spectral_norm(const Mat3<double>& a) { return Eigen::JacobiSVD<Mat3<double>>(a).singularValues()(0); }

}  // namespace afsmc
