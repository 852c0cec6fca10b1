#include "simulation/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cstdlib>
#include <exception>

namespace afsmc::sim {

std::string cvode_flag_name(int flag) {
  // CVodeGetReturnFlagName returns a malloc'ed string the caller frees.
  char* name = CVodeGetReturnFlagName(flag);
  std::string out = name != nullptr ? name : "UNKNOWN";
  free(name);
  return out;
}

IntegratorError::IntegratorError(const std::string& call, int flag, const std::string& detail)
    : std::runtime_error(call + " failed with " + cvode_flag_name(flag) + " (" + std::to_string(flag) + ")" +
                         (detail.empty() ? "" : ": " + detail)),
      flag_(flag),
      flag_name_(cvode_flag_name(flag)) {}

struct CvodeIntegrator::Impl {
  OdeSystem system;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  SUNNonlinearSolver NLS = nullptr;  // only with CvodeOptions::fixed_point
  void* mem = nullptr;
  double t = 0.0;
  bool initialised = false;
  IntegratorStats done;  // counters of the runs before the last reset
  std::string last_message;
  // The first warning of the current advance. CVODE warns "t + h = t" and carries on when its step has
  // shrunk below rounding: when ‖f‖ overflows in the weighted norm (a right-hand side near 1e300) the
  // initial-step estimate underflows to h = 0, every test passes on that empty step, and CVode returns
  // success at the stop time with the state unchanged. A warning therefore fails the advance.
  std::string warning;
  std::exception_ptr pending;  // an exception thrown inside a callback, rethrown after CVode returns

  ~Impl() {
    if (mem != nullptr) CVodeFree(&mem);
    if (NLS != nullptr) SUNNonlinSolFree(NLS);
    if (LS != nullptr) SUNLinSolFree(LS);
    if (A != nullptr) SUNMatDestroy(A);
    if (y != nullptr) N_VDestroy(y);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }

  // C callbacks: never let an exception unwind through CVODE.
  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      return self->system.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    } catch (...) {
      self->pending = std::current_exception();
      return -1;
    }
  }
  static int jacobian(realtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix J, void* user, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(user);
    try {
      return self->system.jacobian(t, N_VGetArrayPointer(y), SUNDenseMatrix_Data(J));  // column-major
    } catch (...) {
      self->pending = std::current_exception();
      return -1;
    }
  }
  static int roots(realtype t, N_Vector y, realtype* g, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      return self->system.roots(t, N_VGetArrayPointer(y), g);
    } catch (...) {
      self->pending = std::current_exception();
      return -1;
    }
  }
  // Keeps CVODE's messages for the result instead of printing them on stderr.
  static void on_error(int code, const char* module, const char* function, char* msg, void* user) {
    auto* self = static_cast<Impl*>(user);
    const std::string text = std::string(module) + "/" + function + ": " + msg;
    if (code == CV_WARNING) {
      if (self->warning.empty()) self->warning = text;
    } else {
      self->last_message = text;
    }
  }

  void check(int flag, const char* call) const {
    if (flag < 0) throw IntegratorError(call, flag, last_message);
  }

  // CVODE's counters since the last CVodeReInit, added to `s`.
  void add_counters(IntegratorStats& s) const {
    if (!initialised) return;
    long n = 0;
    CVodeGetNumSteps(mem, &n);
    s.steps += n;
    CVodeGetNumRhsEvals(mem, &n);
    s.rhs_evals += n;
    CVodeGetNumLinRhsEvals(mem, &n);  // f evaluations of the difference-quotient Jacobians
    s.rhs_evals += n;
    if (system.num_roots > 0) {
      CVodeGetNumGEvals(mem, &n);
      s.root_evals += n;
    }
  }
};

CvodeIntegrator::CvodeIntegrator(OdeSystem system, const IntegratorConfig& config, const CvodeOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (system.size <= 0) throw std::invalid_argument("CvodeIntegrator: ODE size must be positive");
  if (!system.rhs) throw std::invalid_argument("CvodeIntegrator: no right-hand side");
  if (system.num_roots > 0 && !system.roots) throw std::invalid_argument("CvodeIntegrator: root count without roots");
  m.system = std::move(system);
  const int n = m.system.size;

  if (SUNContext_Create(nullptr, &m.ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
  m.y = N_VNew_Serial(n, m.ctx);
  m.A = SUNDenseMatrix(n, n, m.ctx);
  if (m.y == nullptr || m.A == nullptr) throw IntegratorError("N_VNew_Serial/SUNDenseMatrix", CV_MEM_FAIL);
  m.LS = SUNLinSol_Dense(m.y, m.A, m.ctx);
  m.mem = CVodeCreate(options.adams ? CV_ADAMS : CV_BDF, m.ctx);
  if (m.LS == nullptr || m.mem == nullptr) throw IntegratorError("SUNLinSol_Dense/CVodeCreate", CV_MEM_FAIL);
  if (options.fixed_point) {
    m.NLS = SUNNonlinSol_FixedPoint(m.y, 0, m.ctx);
    if (m.NLS == nullptr) throw IntegratorError("SUNNonlinSol_FixedPoint", CV_MEM_FAIL);
  }
  m.check(CVodeSetErrHandlerFn(m.mem, &Impl::on_error, impl_.get()), "CVodeSetErrHandlerFn");
  N_VConst(0.0, m.y);
  m.check(CVodeInit(m.mem, &Impl::rhs, 0.0, m.y), "CVodeInit");
  m.check(CVodeSetUserData(m.mem, impl_.get()), "CVodeSetUserData");
  m.check(CVodeSStolerances(m.mem, config.rtol, config.atol), "CVodeSStolerances");
  if (options.fixed_point) {
    m.check(CVodeSetNonlinearSolver(m.mem, m.NLS), "CVodeSetNonlinearSolver");
  } else {
    m.check(CVodeSetLinearSolver(m.mem, m.LS, m.A), "CVodeSetLinearSolver");
    if (m.system.jacobian) m.check(CVodeSetJacFn(m.mem, &Impl::jacobian), "CVodeSetJacFn");
  }
  if (options.max_order > 0) m.check(CVodeSetMaxOrd(m.mem, options.max_order), "CVodeSetMaxOrd");
  m.check(CVodeSetMaxNumSteps(m.mem, config.max_steps), "CVodeSetMaxNumSteps");
  if (config.max_step > 0.0) m.check(CVodeSetMaxStep(m.mem, config.max_step), "CVodeSetMaxStep");
  if (m.system.num_roots > 0) {
    m.check(CVodeRootInit(m.mem, m.system.num_roots, &Impl::roots), "CVodeRootInit");
    m.check(CVodeSetNoInactiveRootWarn(m.mem), "CVodeSetNoInactiveRootWarn");
  }
}

CvodeIntegrator::~CvodeIntegrator() = default;
CvodeIntegrator::CvodeIntegrator(CvodeIntegrator&&) noexcept = default;
CvodeIntegrator& CvodeIntegrator::operator=(CvodeIntegrator&&) noexcept = default;

void CvodeIntegrator::reset(double t0, const double* y0, double initial_step) {
  Impl& m = *impl_;
  m.add_counters(m.done);  // ReInit restarts CVODE's counters
  double* y = N_VGetArrayPointer(m.y);
  for (int i = 0; i < m.system.size; ++i) y[i] = y0[i];
  m.check(CVodeReInit(m.mem, t0, m.y), "CVodeReInit");
  m.check(CVodeSetInitStep(m.mem, initial_step > 0.0 ? initial_step : 0.0), "CVodeSetInitStep");
  m.t = t0;
  if (m.initialised) ++m.done.resets;
  m.initialised = true;
}

AdvanceResult CvodeIntegrator::advance(double t_out, double t_stop) {
  Impl& m = *impl_;
  if (!m.initialised) throw std::logic_error("CvodeIntegrator::advance before reset");
  AdvanceResult r;
  if (!(t_out > m.t)) {
    r.t = m.t;
    return r;
  }
  m.check(CVodeSetStopTime(m.mem, std::max(t_stop, t_out)), "CVodeSetStopTime");
  m.last_message.clear();
  m.warning.clear();
  double tret = m.t;
  const int flag = CVode(m.mem, t_out, m.y, &tret, CV_NORMAL);
  if (m.pending) {
    std::exception_ptr e = m.pending;
    m.pending = nullptr;
    std::rethrow_exception(e);
  }
  r.flag = flag;
  r.flag_name = cvode_flag_name(flag);
  if (flag >= 0 && !m.warning.empty()) {
    r.status = AdvanceStatus::Failed;
    r.flag = CV_WARNING;
    r.flag_name = "CV_WARNING";  // CVodeGetReturnFlagName knows no name for it
    r.message = m.warning + " (a warning is a failure here: the step size fell below rounding)";
    CVodeGetCurrentTime(m.mem, &tret);
    m.t = tret;
  } else if (flag == CV_ROOT_RETURN) {
    r.status = AdvanceStatus::Root;
    r.roots_found.assign(static_cast<std::size_t>(m.system.num_roots), 0);
    CVodeGetRootInfo(m.mem, r.roots_found.data());
    m.t = tret;
  } else if (flag >= 0) {
    r.status = AdvanceStatus::Reached;
    m.t = t_out;  // at the stop time, or interpolated there
  } else {
    r.status = AdvanceStatus::Failed;
    r.message = m.last_message;
    r.rhs_failed = flag == CV_RHSFUNC_FAIL || flag == CV_FIRST_RHSFUNC_ERR || flag == CV_REPTD_RHSFUNC_ERR ||
                   flag == CV_UNREC_RHSFUNC_ERR;
    // On failure CVODE leaves y at the farthest time it reached; report that time.
    CVodeGetCurrentTime(m.mem, &tret);
    m.t = tret;
  }
  r.t = m.t;
  return r;
}

const double* CvodeIntegrator::state() const { return N_VGetArrayPointer(impl_->y); }
double CvodeIntegrator::time() const { return impl_->t; }
int CvodeIntegrator::size() const { return impl_->system.size; }

double CvodeIntegrator::last_initial_step() const {
  double h = 0.0;
  if (impl_->initialised) CVodeGetActualInitStep(impl_->mem, &h);
  return h;
}

IntegratorStats CvodeIntegrator::stats() const {
  IntegratorStats s = impl_->done;
  impl_->add_counters(s);
  return s;
}

}  // namespace afsmc::sim
