#include "proofs/ipopt_problem.hpp"

#include <HSLLoader.h>
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

#include "proofs/ipopt_clock.hpp"

namespace afsmc::proofs {

const char* to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::Succeeded: return "succeeded";
    case SolveStatus::AcceptableLevel: return "solved to acceptable level";
    case SolveStatus::Infeasible: return "infeasible problem detected";
    case SolveStatus::SearchDirectionTooSmall: return "search direction too small";
    case SolveStatus::Diverging: return "diverging iterates";
    case SolveStatus::UserStop: return "user requested stop";
    case SolveStatus::FeasiblePointFound: return "feasible point found";
    case SolveStatus::MaxIterations: return "maximum iterations exceeded";
    case SolveStatus::RestorationFailed: return "restoration failed";
    case SolveStatus::ErrorInStepComputation: return "error in step computation";
    case SolveStatus::CpuTimeExceeded: return "maximum CPU time exceeded";
    case SolveStatus::NotEnoughDegreesOfFreedom: return "not enough degrees of freedom";
    case SolveStatus::InvalidProblemDefinition: return "invalid problem definition";
    case SolveStatus::InvalidOption: return "invalid option";
    case SolveStatus::InvalidNumber: return "invalid number detected";
    case SolveStatus::UnrecoverableException: return "unrecoverable exception";
    case SolveStatus::NonIpoptException: return "non-Ipopt exception thrown";
    case SolveStatus::InsufficientMemory: return "insufficient memory";
    case SolveStatus::InternalError: return "internal error";
    case SolveStatus::NotRun: return "not run";
  }
  return "unknown";
}

bool converged(SolveStatus s) { return s == SolveStatus::Succeeded || s == SolveStatus::AcceptableLevel; }

namespace {

SolveStatus from_ipopt(Ipopt::ApplicationReturnStatus s) {
  using namespace Ipopt;
  switch (s) {
    case Solve_Succeeded: return SolveStatus::Succeeded;
    case Solved_To_Acceptable_Level: return SolveStatus::AcceptableLevel;
    case Infeasible_Problem_Detected: return SolveStatus::Infeasible;
    case Search_Direction_Becomes_Too_Small: return SolveStatus::SearchDirectionTooSmall;
    case Diverging_Iterates: return SolveStatus::Diverging;
    case User_Requested_Stop: return SolveStatus::UserStop;
    case Feasible_Point_Found: return SolveStatus::FeasiblePointFound;
    case Maximum_Iterations_Exceeded: return SolveStatus::MaxIterations;
    case Restoration_Failed: return SolveStatus::RestorationFailed;
    case Error_In_Step_Computation: return SolveStatus::ErrorInStepComputation;
    case Maximum_CpuTime_Exceeded: return SolveStatus::CpuTimeExceeded;
    case Not_Enough_Degrees_Of_Freedom: return SolveStatus::NotEnoughDegreesOfFreedom;
    case Invalid_Problem_Definition: return SolveStatus::InvalidProblemDefinition;
    case Invalid_Option: return SolveStatus::InvalidOption;
    case Invalid_Number_Detected: return SolveStatus::InvalidNumber;
    case Unrecoverable_Exception: return SolveStatus::UnrecoverableException;
    case NonIpopt_Exception_Thrown: return SolveStatus::NonIpoptException;
    case Insufficient_Memory: return SolveStatus::InsufficientMemory;
    case Internal_Error: return SolveStatus::InternalError;
  }
  return SolveStatus::InternalError;
}

// Everything f, ∇f, g and ∂g/∂x at one point, from one AutoDiff evaluation.
struct Evaluation {
  bool ok = false;
  double f = 0.0;
  std::vector<double> grad;
  std::vector<double> g;
  std::vector<double> jac;  // dense, row-major m × n
};

// Which AutoDiff evaluates a problem, and the derivative slot of each of its variables (−1: a constant).
// Fixed once per problem: the narrow function where it is given and at most kNarrowDerivatives variables are
// free (then only those get slots), else the wide one with every variable in its own slot.
struct DerivativeSlots {
  bool narrow = false;
  std::vector<int> slot;
};

DerivativeSlots derivative_slots(const SmoothProblem& p, bool every_partial = false) {
  DerivativeSlots d;
  int free = 0;
  for (int i = 0; i < p.size(); ++i) free += p.x_lower[i] != p.x_upper[i];
  d.narrow = !every_partial && p.evaluate_narrow && free <= kNarrowDerivatives;
  d.slot.assign(static_cast<std::size_t>(p.size()), -1);
  int next = 0;
  for (int i = 0; i < p.size(); ++i)
    if (!d.narrow || p.x_lower[i] != p.x_upper[i]) d.slot[i] = next++;
  return d;
}

template <class AD>
Evaluation evaluate_on(const SmoothFunctionOn<AD>& fn, const SmoothProblem& p, const std::vector<int>& slot,
                       const double* x) {
  const int n = p.size(), m = p.constraints();
  std::vector<AD> xa(n);
  for (int i = 0; i < n; ++i) {
    xa[i] = AD(x[i]);
    xa[i].derivatives().setZero();
    if (slot[i] >= 0) xa[i].derivatives()[slot[i]] = 1.0;
  }
  AD f(0.0);
  f.derivatives().setZero();
  std::vector<AD> g(m, AD(0.0));
  for (auto& gi : g) gi.derivatives().setZero();
  Evaluation e;
  if (!fn(xa, f, g)) return e;
  const auto partial = [&](const AD& y, int i) { return slot[i] >= 0 ? y.derivatives()[slot[i]] : 0.0; };
  e.f = f.value();
  e.grad.resize(n);
  for (int i = 0; i < n; ++i) e.grad[i] = partial(f, i);
  e.g.resize(m);
  e.jac.resize(static_cast<std::size_t>(m) * n);
  bool finite = std::isfinite(e.f);
  for (int i = 0; i < n; ++i) finite = finite && std::isfinite(e.grad[i]);
  for (int j = 0; j < m; ++j) {
    e.g[j] = g[j].value();
    finite = finite && std::isfinite(e.g[j]);
    for (int i = 0; i < n; ++i) {
      e.jac[static_cast<std::size_t>(j) * n + i] = partial(g[j], i);
      finite = finite && std::isfinite(e.jac[static_cast<std::size_t>(j) * n + i]);
    }
  }
  e.ok = finite;
  return e;
}

Evaluation evaluate_at(const SmoothProblem& p, const DerivativeSlots& d, const double* x) {
  return d.narrow ? evaluate_on(p.evaluate_narrow, p, d.slot, x) : evaluate_on(p.evaluate, p, d.slot, x);
}

// Collects what Ipopt's derivative checker prints (category J_NLP), so that a test can read its verdict.
class CaptureJournal : public Ipopt::Journal {
 public:
  CaptureJournal() : Ipopt::Journal("afsmc-capture", Ipopt::J_NONE) { SetPrintLevel(Ipopt::J_NLP, Ipopt::J_WARNING); }
  const std::string& text() const { return text_; }

 protected:
  void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* str) override { text_ += str; }
  void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* fmt, va_list ap) override {
    char buf[1024];
    va_list copy;
    va_copy(copy, ap);
    const int len = std::vsnprintf(buf, sizeof buf, fmt, copy);
    va_end(copy);
    if (len >= 0) text_.append(buf, std::min<std::size_t>(static_cast<std::size_t>(len), sizeof buf - 1));
  }
  void FlushBufferImpl() override {}

 private:
  std::string text_;
};

class Tnlp : public Ipopt::TNLP {
 public:
  Tnlp(const SmoothProblem& p, const std::vector<double>& x0) : p_(p), slots_(derivative_slots(p)), x0_(x0) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = p_.size();
    m = p_.constraints();
    nnz_jac = n * m;
    nnz_h = 0;  // limited-memory quasi-Newton: no exact Hessian
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    for (int i = 0; i < n; ++i) {
      xl[i] = p_.x_lower[i];
      xu[i] = p_.x_upper[i];
    }
    for (int j = 0; j < m; ++j) {
      gl[j] = p_.g_lower[j];
      gu[j] = p_.g_upper[j];
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool, Ipopt::Number*) override {
    if (init_x) std::copy(x0_.begin(), x0_.begin() + n, x);
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number& f) override {
    if (!update(x, new_x)) return false;
    f = sign() * cache_.f;
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad) override {
    if (!update(x, new_x)) return false;
    for (int i = 0; i < n; ++i) grad[i] = sign() * cache_.grad[i];
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override {
    if (!update(x, new_x)) return false;
    std::copy(cache_.g.begin(), cache_.g.begin() + m, g);
    return true;
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index, Ipopt::Index* row,
                  Ipopt::Index* col, Ipopt::Number* values) override {
    if (values == nullptr) {  // structure: dense
      for (int j = 0; j < m; ++j)
        for (int i = 0; i < n; ++i) {
          row[j * n + i] = j;
          col[j * n + i] = i;
        }
      return true;
    }
    if (!update(x, new_x)) return false;
    std::copy(cache_.jac.begin(), cache_.jac.end(), values);
    return true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_final_.assign(x, x + n);
  }

  const std::vector<double>& x_final() const { return x_final_; }
  std::size_t evaluations() const { return evaluations_; }
  int iterations() const { return iterations_; }

 private:
  double sign() const { return p_.sense == Sense::Maximize ? -1.0 : 1.0; }
  // One AutoDiff evaluation per distinct point; Ipopt asks for f, ∇f, g, J separately.
  bool update(const Ipopt::Number* x, bool /*new_x: the point itself is compared*/) {
    const int n = p_.size();
    if (have_ && std::equal(x, x + n, cache_x_.begin())) return cache_.ok;
    cache_x_.assign(x, x + n);
    cache_ = evaluate_at(p_, slots_, x);
    have_ = true;
    ++evaluations_;
    return cache_.ok;
  }

  const SmoothProblem& p_;
  const DerivativeSlots slots_;
  std::vector<double> x0_;
  std::vector<double> cache_x_;
  Evaluation cache_;
  bool have_ = false;
  std::size_t evaluations_ = 0;
  int iterations_ = 0;
  std::vector<double> x_final_;
};

int count_derivative_errors(const std::string& report) {
  int errors = 0;
  const char* key = "Derivative checker detected ";
  const auto pos = report.find(key);
  if (pos != std::string::npos) errors = std::atoi(report.c_str() + pos + std::strlen(key));
  else if (report.find("No errors detected by derivative checker") == std::string::npos) errors = -1;  // no verdict
  return errors;
}

void check_problem(const SmoothProblem& p) {
  if (p.size() < 1 || p.size() > kMaxDerivatives) throw std::invalid_argument("SmoothProblem: 1 ≤ n ≤ 32 variables");
  assert(p.size() <= kMaxDerivatives);
  if (p.x_upper.size() != p.x_lower.size() || p.g_upper.size() != p.g_lower.size() || !p.evaluate)
    throw std::invalid_argument("SmoothProblem: inconsistent bounds or no function");
}

// Ipopt's MA27 entry points are served by proofs/ma27_interface.cpp's library, loaded once per process (the
// loader's handle is Ipopt's own state); a library that does not load is an installation error.
void load_dense_solver() {
  static std::once_flag once;
  static std::string failure;
  std::call_once(once, [] {
    char message[512] = "";
    if (LSL_loadHSL(AFSMC_KKT_SOLVER_LIBRARY, message, sizeof message) != 0)
      failure = std::string("the KKT solver library " AFSMC_KKT_SOLVER_LIBRARY " did not load: ") + message;
  });
  if (!failure.empty()) throw std::runtime_error(failure);
}

// Ipopt's table of registered options, built once per thread: IpoptApplication's default constructor
// registers every option anew (≈ 140 µs, the same table each time), as long as a short solve takes. The
// table is only read after registration. One per thread: SmartPtr's reference count is not atomic.
Ipopt::SmartPtr<Ipopt::RegisteredOptions> registered_options() {
  thread_local const Ipopt::SmartPtr<Ipopt::RegisteredOptions> table = [] {
    Ipopt::SmartPtr<Ipopt::RegisteredOptions> t = new Ipopt::RegisteredOptions();
    Ipopt::IpoptApplication::RegisterAllIpoptOptions(t);
    return t;
  }();
  return table;
}

// What IpoptApplication(console) sets up, on the shared table: a journalist of its own (console output only
// when printing) and an empty options list bound to both.
Ipopt::SmartPtr<Ipopt::IpoptApplication> new_application(bool console) {
  Ipopt::SmartPtr<Ipopt::Journalist> journalist = new Ipopt::Journalist();
  if (console)
    journalist->AddFileJournal("console", "stdout", Ipopt::J_ITERSUMMARY)->SetPrintLevel(Ipopt::J_DBG, Ipopt::J_NONE);
  Ipopt::SmartPtr<Ipopt::OptionsList> options = new Ipopt::OptionsList();
  const Ipopt::SmartPtr<Ipopt::RegisteredOptions> table = registered_options();
  options->SetJournalist(journalist);
  options->SetRegisteredOptions(table);
  return new Ipopt::IpoptApplication(table, options, journalist);
}

}  // namespace

double evaluate_value(const SmoothProblem& p, const std::vector<double>& x, std::vector<double>* g) {
  check_problem(p);
  const Evaluation e = evaluate_at(p, derivative_slots(p), x.data());
  if (g) *g = e.g;
  return e.ok ? e.f : std::numeric_limits<double>::quiet_NaN();
}

double constraint_violation(const SmoothProblem& p, const std::vector<double>& x) {
  check_problem(p);
  const Evaluation e = evaluate_at(p, derivative_slots(p), x.data());
  if (!e.ok) return std::numeric_limits<double>::infinity();
  double v = 0.0;
  for (int i = 0; i < p.size(); ++i) v = std::max({v, p.x_lower[i] - x[i], x[i] - p.x_upper[i]});
  for (int j = 0; j < p.constraints(); ++j) v = std::max({v, p.g_lower[j] - e.g[j], e.g[j] - p.g_upper[j]});
  return v;
}

SolveResult solve(const SmoothProblem& p, const std::vector<double>& x0, const SolverOptions& o) {
  check_problem(p);
  if (o.linear_solver == LinearSolver::Dense) load_dense_solver();
  const IpoptClockScope clock(o.substitute_clock);
  SolveResult r;
  r.x = x0;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new_application(o.print_level > 0);
  Ipopt::SmartPtr<CaptureJournal> capture = new CaptureJournal();
  app->Jnlst()->AddJournal(Ipopt::GetRawPtr(capture));
  auto opt = app->Options();
  opt->SetStringValue("sb", "yes");
  if (o.linear_solver == LinearSolver::Dense) {
    opt->SetStringValue("linear_solver", "ma27");
    opt->SetStringValue("linear_system_scaling", "none");  // MC19 is HSL's: not in the library
  } else {
    opt->SetIntegerValue("mumps_mem_percent", 5);  // MUMPS would reserve 10x its estimate per factorisation
  }
  opt->SetIntegerValue("print_level", o.print_level);
  opt->SetIntegerValue("max_iter", o.max_iterations);
  opt->SetNumericValue("tol", o.tolerance);
  opt->SetNumericValue("constr_viol_tol", o.constraint_tolerance);
  opt->SetStringValue("hessian_approximation", "limited-memory");
  opt->SetStringValue("limited_memory_aug_solver", o.extended_quasi_newton_system ? "extended" : "sherman-morrison");
  if (o.sr1_update) opt->SetStringValue("limited_memory_update_type", "sr1");
  opt->SetNumericValue("acceptable_tol", o.acceptable_tolerance);
  opt->SetIntegerValue("acceptable_iter", o.acceptable_iterations);
  if (o.normalise_objective) {
    // over every partial, the fixed variables' too (as it was before the narrow AutoDiff: the same scale)
    const Evaluation e0 = evaluate_at(p, derivative_slots(p, true), x0.data());
    double scale = 1.0;
    if (e0.ok) {
      scale = std::max(scale, std::abs(e0.f));
      for (double gi : e0.grad) scale = std::max(scale, std::abs(gi));
    }
    opt->SetNumericValue("obj_scaling_factor", 1.0 / scale);
    opt->SetStringValue("nlp_scaling_method", "none");
  }
  if (o.derivative_test) {
    opt->SetStringValue("derivative_test", "first-order");
    opt->SetNumericValue("derivative_test_tol", o.derivative_test_tolerance);
    opt->SetNumericValue("derivative_test_perturbation", o.derivative_test_perturbation);
  }
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {  // "": no ipopt.opt from the working directory
    r.status = SolveStatus::InvalidOption;
    return r;
  }
  Ipopt::SmartPtr<Tnlp> nlp = new Tnlp(p, x0);
  r.status = from_ipopt(app->OptimizeTNLP(Ipopt::GetRawPtr(nlp)));
  r.evaluations = nlp->evaluations();
  r.iterations = nlp->iterations();
  if (!nlp->x_final().empty()) r.x = nlp->x_final();
  r.objective = evaluate_value(p, r.x);
  r.violation = constraint_violation(p, r.x);
  if (o.derivative_test) {
    r.derivative_report = capture->text();
    r.derivative_errors = count_derivative_errors(r.derivative_report);
  }
  return r;
}

std::vector<double> uniform_start(const SmoothProblem& p, Rng& rng) {
  std::vector<double> x(p.size());
  for (int i = 0; i < p.size(); ++i) x[i] = rng.uniform(p.x_lower[i], p.x_upper[i]);
  return x;
}

bool MultiStartResult::all_converged() const {
  if (runs.empty()) return false;
  return std::all_of(runs.begin(), runs.end(), [](const SolveResult& r) { return converged(r.status); });
}

std::vector<std::string> MultiStartResult::statuses() const {
  std::vector<std::string> s;
  for (const auto& r : runs) s.emplace_back(to_string(r.status));
  return s;
}

MultiStartResult multi_start(const SmoothProblem& p, int starts, std::uint64_t seed, const SolverOptions& o,
                             const StartGenerator& generator) {
  MultiStartResult m;
  const double tol = 10.0 * o.constraint_tolerance;
  for (int k = 0; k < starts; ++k) {
    Rng rng(derive_seed(seed, static_cast<std::uint64_t>(k)));
    const std::vector<double> x0 = generator ? generator(rng) : uniform_start(p, rng);
    SolveResult r = solve(p, x0, o);
    m.evaluations += r.evaluations;
    if (r.feasible(tol) && std::isfinite(r.objective)) {
      const bool better = m.best < 0 || (p.sense == Sense::Maximize ? r.objective > m.runs[m.best].objective
                                                                    : r.objective < m.runs[m.best].objective);
      if (better) m.best = k;
    }
    m.runs.push_back(std::move(r));
  }
  return m;
}

}  // namespace afsmc::proofs
