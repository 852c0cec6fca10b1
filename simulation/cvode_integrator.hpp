#pragma once
// A small RAII wrapper of SUNDIALS 6.4 CVODE: BDF (or Adams), dense matrix, dense linear solver (or
// fixed-point iteration), optional roots.
// Set-up failures throw IntegratorError (flag + CVODE's name for it). Failures while integrating
// are returned as an AdvanceResult, because for a simulation they are an outcome, not a bug.
#include <memory>
#include <stdexcept>
#include <string>

#include "simulation/cvode_options.hpp"
#include "simulation/ode.hpp"
#include "simulation/simulation_config.hpp"

namespace afsmc::sim {

// CVodeGetReturnFlagName(flag), e.g. "CV_TOO_MUCH_WORK".
std::string cvode_flag_name(int flag);

class IntegratorError : public std::runtime_error {
 public:
  IntegratorError(const std::string& call, int flag, const std::string& detail = "");
  int flag() const { return flag_; }
  const std::string& flag_name() const { return flag_name_; }

 private:
  int flag_;
  std::string flag_name_;
};

class CvodeIntegrator {
 public:
  // Uses config.rtol, atol, max_step (0 = unlimited), max_steps (per advance()).
  CvodeIntegrator(OdeSystem system, const IntegratorConfig& config, const CvodeOptions& options = {});
  ~CvodeIntegrator();
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Starts afresh at (t0, y0), forgetting the step history: required where the right-hand side
  // jumps (a new held torque), since BDF's history assumes a smooth solution. `initial_step` > 0
  // skips CVODE's own estimate of the first step (a few right-hand-side evaluations); 0 = estimate.
  void reset(double t0, const double* y0, double initial_step = 0.0);
  // Integrates to t_out or to the first root. No step goes past t_stop ≥ t_out (default t_out: needed
  // where the right-hand side changes at t_out). With t_stop > t_out CVODE may step past t_out and
  // interpolate y(t_out), which saves steps on a smooth problem with a dense output grid.
  // An exception thrown by the right-hand side or the roots is rethrown here.
  AdvanceResult advance(double t_out, double t_stop);
  AdvanceResult advance(double t_out) { return advance(t_out, t_out); }

  const double* state() const;
  double time() const;
  int size() const;
  IntegratorStats stats() const;
  // The first step CVODE took after the last reset (CVodeGetActualInitStep).
  double last_initial_step() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace afsmc::sim
