#pragma once
// The exit code of `afsmc simulate` for a run's status (README): 0 ok; 3 when the run ended on the
// plant's mass matrix (the model cannot be evaluated there); 1 for any other failure.
#include "common/errors.hpp"
#include "simulation/closed_loop.hpp"

namespace afsmc::sim {

inline int exit_code(RunStatus s) {
  switch (s) {
    case RunStatus::Ok: return kExitOk;
    case RunStatus::MassMatrixSingular:
    case RunStatus::MassMatrixIndefinite:
    case RunStatus::MassMatrixNonFinite: return kExitModelError;
    default: return kExitRejected;
  }
}

}  // namespace afsmc::sim
