#pragma once
// Non-default ways of running CVODE on a closed loop, for bench/bench_simulation.cpp, which measures them
// against the study's integrators (simulation/README.md). Studies never select these: their own header so
// that nothing but the integrator, the closed loop and the benchmark depends on them.
#include "simulation/closed_loop.hpp"

namespace afsmc::sim {

// How CVODE integrates. The study always uses the default (BDF + Newton on the dense Jacobian); the other
// choices exist so that bench/bench_simulation.cpp can measure them against it (simulation/README.md).
struct CvodeOptions {
  bool adams = false;        // Adams-Moulton instead of BDF (the within-sample dynamics are not stiff)
  bool fixed_point = false;  // fixed-point iteration instead of Newton: no Jacobian, no LU
  int max_order = 0;         // 0 = CVODE's default (12 Adams, 5 BDF)
  // Sampled-data only. true: CVodeReInit at every sample (the torque jumps there, and BDF/Adams histories
  // assume a smooth solution). false: one start, the held torque changed under CVODE's feet, the sample
  // time a stop time; measured only, to show what the restarts cost.
  bool restart_each_sample = true;
};

// The closed loop on CVODE (whatever loop.integrator.method says) with these options.
SimulationResult simulate_closed_loop(const ClosedLoopSystem& loop, const CvodeOptions& cvode);

}  // namespace afsmc::sim
