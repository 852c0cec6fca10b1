#pragma once
// The model workspace: the joint ranges over which the model's structure is checked and the default proof
// region extends (θ1 in [−3.14159, 3.14159] rad, q2 in [0, 2] m, q3 in [0, 3.5] m).
#include "common/scalar.hpp"

namespace afsmc::model {

inline Vec3<double> workspace_q_lo() { return {-3.14159, 0.0, 0.0}; }
inline Vec3<double> workspace_q_hi() { return {3.14159, 2.0, 3.5}; }

}  // namespace afsmc::model
