#pragma once
// When a simulated trajectory meets the certified set.
#include <functional>
#include <vector>

#include "certify/trajectory_set.hpp"
#include "simulation/closed_loop.hpp"

namespace afsmc::certify {

// The first sample time t_k from which every later sample (k, k+1, …, the last) has (e, s) in `set`
// (the controller's e and s at the sample): 0 when the run starts inside and never leaves; NaN when the
// last sample is outside or the series is empty. Only (e, s) is tested: the certificate also assumes the
// reference's class (q_d, q̇_d, q̈_d bounds of R.invariant), which the caller must check for the scenario.
// From the returned time on the trajectory is inside B, where convergence to the boundary layer is proven
// (continuous time); before it, simulated only.
double entry_time(const std::vector<sim::Sample>& series, const TrajectorySet& set);

// The same with every condition a sample must meet (e.g. also the region's q, q̇ and f_ext bounds).
double entry_time(const std::vector<sim::Sample>& series, const std::function<bool(const sim::Sample&)>& inside);

}  // namespace afsmc::certify
