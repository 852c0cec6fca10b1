// The Ipopt layer on problems with known optima, and Ipopt's derivative checker on it.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <sys/resource.h>

#include "proofs/ipopt_clock.hpp"
#include "proofs/ipopt_problem.hpp"
#include "proofs/objectives.hpp"
#include "proofs/search.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::proofs;

namespace {

// max f(x) over [lo, hi], one variable, no constraint.
SmoothProblem maximise(double lo, double hi, AutoDiff (*f)(const AutoDiff&)) {
  SmoothProblem p;
  p.x_lower = {lo};
  p.x_upper = {hi};
  p.sense = Sense::Maximize;
  p.evaluate = [f](const std::vector<AutoDiff>& x, AutoDiff& out, std::vector<AutoDiff>&) {
    out = f(x[0]);
    return true;
  };
  return p;
}

// min (x−1)² + (y−2)²  s.t.  x + y ≤ 2, box [−5, 5]²: optimum (0.5, 1.5), f = 0.5.
SmoothProblem constrained_quadratic() {
  SmoothProblem p;
  p.x_lower = {-5.0, -5.0};
  p.x_upper = {5.0, 5.0};
  p.g_lower = {-1e19};
  p.g_upper = {2.0};
  p.evaluate = [](const std::vector<AutoDiff>& x, AutoDiff& f, std::vector<AutoDiff>& g) {
    f = AutoDiff((x[0] - 1.0) * (x[0] - 1.0) + (x[1] - 2.0) * (x[1] - 2.0));
    g[0] = AutoDiff(x[0] + x[1]);
    return true;
  };
  return p;
}

// The default study's proof system and its search settings at one start per cell, in this process.
struct DefaultSearch {
  study::Study study = study::default_study();
  ProofSystem sys{model::Model<double>(study.plant.variant, study.plant.params), study.controller, study.region,
                  study.proof};
  SearchSettings settings = one_start(search_settings(study.proof));
  static SearchSettings one_start(SearchSettings s) {
    s.starts = 1;
    s.workers = 1;
    return s;
  }
};

}  // namespace

TEST_CASE("a constrained quadratic reaches its known optimum") {
  const SmoothProblem p = constrained_quadratic();
  const SolveResult r = solve(p, {4.0, -3.0}, SolverOptions{});
  CHECK(r.status == SolveStatus::Succeeded);
  CHECK(converged(r.status));
  REQUIRE(r.x.size() == 2);
  CHECK(r.x[0] == Approx(0.5).margin(1e-6));
  CHECK(r.x[1] == Approx(1.5).margin(1e-6));
  CHECK(r.objective == Approx(0.5).margin(1e-8));
  CHECK(r.violation <= 1e-7);  // Ipopt relaxes bounds by bound_relax_factor (1e-8 relative)
  CHECK(r.evaluations > 0);
  CHECK(r.iterations > 0);
}

TEST_CASE("maximisation is minimisation of the negated objective") {
  // max on [−2, 3] at π/2
  const SmoothProblem p = maximise(-2.0, 3.0, [](const AutoDiff& x) {
    using std::sin;
    return AutoDiff(sin(x));
  });
  const SolveResult r = solve(p, {0.3}, SolverOptions{});
  CHECK(converged(r.status));
  CHECK(r.x[0] == Approx(M_PI / 2).margin(1e-5));
  CHECK(r.objective == Approx(1.0).margin(1e-9));
}

TEST_CASE("multi-start reports every start and picks the best local optimum") {
  // f = sin(3x) + 0.1x on [−3, 3]: several local maxima; the global one is the rightmost.
  const SmoothProblem p = maximise(-3.0, 3.0, [](const AutoDiff& x) {
    using std::sin;
    return AutoDiff(sin(3.0 * x) + 0.1 * x);
  });
  const MultiStartResult m = multi_start(p, 12, 5, SolverOptions{});
  REQUIRE(m.runs.size() == 12);
  REQUIRE(m.best >= 0);
  CHECK(m.all_converged());
  CHECK(m.statuses().size() == 12);
  double best_seen = -1e9;
  for (const auto& r : m.runs) best_seen = std::max(best_seen, r.objective);
  CHECK(m.runs[m.best].objective == best_seen);
  // The global maximiser: 3 cos(3x) + 0.1 = 0 with 3x just past 5π/2.
  CHECK(m.runs[m.best].x[0] == Approx((2.5 * M_PI + std::asin(1.0 / 30.0)) / 3).margin(1e-5));
  // Deterministic: the same seed gives the same runs.
  const MultiStartResult again = multi_start(p, 12, 5, SolverOptions{});
  for (std::size_t k = 0; k < m.runs.size(); ++k) CHECK(again.runs[k].x == m.runs[k].x);
}

TEST_CASE("a problem that cannot be evaluated at its start does not converge") {
  SmoothProblem p;
  p.x_lower = {-1.0};
  p.x_upper = {1.0};
  p.evaluate = [](const std::vector<AutoDiff>& x, AutoDiff& f, std::vector<AutoDiff>&) {
    f = x[0];
    return false;
  };
  const SolveResult r = solve(p, {0.0}, SolverOptions{});
  CHECK_FALSE(converged(r.status));
  CHECK(std::isnan(r.objective));
}

TEST_CASE("Ipopt's derivative checker accepts AutoDiff derivatives and catches wrong ones") {
  SolverOptions o;
  o.derivative_test = true;
  o.max_iterations = 0;
  const SolveResult good = solve(constrained_quadratic(), {0.3, -0.7}, o);
  CHECK(good.derivative_errors == 0);
  CHECK(good.derivative_report.find("No errors detected") != std::string::npos);

  // Derivatives dropped on purpose: the value is right, the gradient is zero.
  SmoothProblem bad = constrained_quadratic();
  bad.evaluate = [](const std::vector<AutoDiff>& x, AutoDiff& f, std::vector<AutoDiff>& g) {
    f = AutoDiff((x[0].value() - 1.0) * (x[0].value() - 1.0));
    f.derivatives().setZero();
    g[0] = AutoDiff(x[0] + x[1]);
    return true;
  };
  const SolveResult caught = solve(bad, {0.3, -0.7}, o);
  INFO(caught.derivative_report);
  CHECK(caught.derivative_errors >= 1);
}

TEST_CASE("getrusage is answered by the monotonic clock inside a solve only, with the same solve") {
  rusage real{};
  REQUIRE(getrusage(RUSAGE_SELF, &real) == 0);
  CHECK(real.ru_maxrss > 0);  // the system call's answer: the substitute leaves every other field 0
  CHECK_FALSE(ipopt_clock_substituted());
  {
    const IpoptClockScope scope;
    CHECK(ipopt_clock_substituted());
    rusage a{}, b{};
    REQUIRE(getrusage(RUSAGE_SELF, &a) == 0);
    REQUIRE(getrusage(RUSAGE_SELF, &b) == 0);
    CHECK(a.ru_maxrss == 0);
    CHECK(b.ru_utime.tv_sec * 1000000 + b.ru_utime.tv_usec >= a.ru_utime.tv_sec * 1000000 + a.ru_utime.tv_usec);
    {
      const IpoptClockScope off(false);  // a nested scope can restore the system call
      CHECK_FALSE(ipopt_clock_substituted());
    }
    CHECK(ipopt_clock_substituted());
  }
  CHECK_FALSE(ipopt_clock_substituted());

  // Ipopt's own calls reach the substitute (the executable's getrusage is the one libipopt binds to), and
  // the iterates do not depend on which clock answered.
  const SmoothProblem p = constrained_quadratic();
  SolverOptions with;
  SolverOptions without;
  without.substitute_clock = false;
  const unsigned long long before = ipopt_clock_answers();
  const SolveResult a = solve(p, {4.0, -3.0}, with);
  const unsigned long long during = ipopt_clock_answers() - before;
  CHECK(during > 10);
  const SolveResult b = solve(p, {4.0, -3.0}, without);
  CHECK(ipopt_clock_answers() - before == during);
  CHECK(a.status == b.status);
  CHECK(a.x == b.x);
  CHECK(a.iterations == b.iterations);
  CHECK(a.evaluations == b.evaluations);
}

TEST_CASE("the dense KKT solver and MUMPS reach the same optima") {
  SolverOptions dense, mumps;
  mumps.linear_solver = LinearSolver::Mumps;
  const SmoothProblem p = constrained_quadratic();
  for (const std::vector<double>& x0 : {std::vector<double>{4.0, -3.0}, {-5.0, 5.0}, {0.0, 0.0}}) {
    const SolveResult a = solve(p, x0, dense), b = solve(p, x0, mumps);
    CHECK(a.status == SolveStatus::Succeeded);
    CHECK(b.status == SolveStatus::Succeeded);
    CHECK(a.objective == Approx(b.objective).margin(1e-9));
    CHECK(a.x[0] == Approx(b.x[0]).margin(1e-7));
    CHECK(a.x[1] == Approx(b.x[1]).margin(1e-7));
  }
  // Several local optima: each start ends at the same one under both solvers.
  const SmoothProblem wavy = maximise(-3.0, 3.0, [](const AutoDiff& x) {
    using std::sin;
    return AutoDiff(sin(3.0 * x) - 0.1 * x * x);
  });
  const MultiStartResult a = multi_start(wavy, 12, 7, dense), b = multi_start(wavy, 12, 7, mumps);
  REQUIRE(a.runs.size() == b.runs.size());
  for (std::size_t k = 0; k < a.runs.size(); ++k)
    CHECK(a.runs[k].objective == Approx(b.runs[k].objective).margin(1e-8));
}

TEST_CASE("an ipopt.opt in the working directory does not change a solve") {
  const std::filesystem::path here = std::filesystem::current_path();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "afsmc-ipopt-opt-test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ipopt.opt") << "max_iter 1\nlinear_solver nonexistent\n";
  std::filesystem::current_path(dir);
  const SolveResult r = solve(constrained_quadratic(), {4.0, -3.0}, SolverOptions{});
  std::filesystem::current_path(here);
  std::filesystem::remove_all(dir);
  CHECK(r.status == SolveStatus::Succeeded);
  CHECK(r.iterations > 1);
}

TEST_CASE("the default study's dV/dt search finds the same worst value with the dense solver and with MUMPS") {
  const DefaultSearch d;
  SearchSettings settings = d.settings;
  const Objective objective = vdot_objective(d.sys);
  const SearchOutcome dense = worst_case_search(d.sys, objective, settings);
  settings.solver.linear_solver = LinearSolver::Mumps;
  const SearchOutcome mumps = worst_case_search(d.sys, objective, settings);
  CHECK(dense.best() == Approx(mumps.best()).epsilon(1e-6));
  CHECK(dense.best() < 0);
}

namespace {

// min Σ (x_i − i/100)² + x_0 x_{n−1} over [−1, 1]^n with the first `fixed` variables fixed at 0.3 (equal bounds),
// on both widths; `narrow_fails` makes the narrow function unevaluable, so that a test sees which one ran.
SmoothProblem coupled_quadratic(int n, int fixed, bool narrow_fails) {
  SmoothProblem p;
  p.x_lower.assign(n, -1.0);
  p.x_upper.assign(n, 1.0);
  for (int i = 0; i < fixed; ++i) p.x_lower[i] = p.x_upper[i] = 0.3;
  const auto f = [n](const auto& x, auto& out, auto&) {
    using AD = std::decay_t<decltype(out)>;
    AD sum(0.0);
    sum.derivatives().setZero();
    for (int i = 0; i < n; ++i) sum = AD(sum + (x[i] - 0.01 * i) * (x[i] - 0.01 * i));
    out = AD(sum + x[0] * x[n - 1]);
    return true;
  };
  p.evaluate = f;
  p.evaluate_narrow = [f, narrow_fails](const std::vector<NarrowAutoDiff>& x, NarrowAutoDiff& out,
                                        std::vector<NarrowAutoDiff>& g) { return f(x, out, g) && !narrow_fails; };
  return p;
}

std::vector<double> start_of(int n) {
  std::vector<double> x0(n, -0.5);
  for (int i = 0; i < n && i < 8; ++i) x0[i] = 0.3;
  return x0;
}

}  // namespace

TEST_CASE("the narrow AutoDiff serves up to 16 free variables, with the wide one's iterates bit for bit") {
  // 24 variables, 8 fixed: 16 free, the narrow function serves; the same solve without it gives the same bits.
  SmoothProblem with_narrow = coupled_quadratic(24, 8, false);
  SmoothProblem wide_only = with_narrow;
  wide_only.evaluate_narrow = nullptr;
  const SolveResult a = solve(with_narrow, start_of(24), SolverOptions{});
  const SolveResult b = solve(wide_only, start_of(24), SolverOptions{});
  REQUIRE(a.status == SolveStatus::Succeeded);
  CHECK(a.x == b.x);
  CHECK(a.iterations == b.iterations);
  CHECK(a.evaluations == b.evaluations);
  CHECK(a.x[23] == Approx(0.23 - 0.15).margin(1e-6));  // ∂/∂x_23: 2(x − 0.23) + x_0 = 0 with x_0 = 0.3 fixed
  // Which function ran: a narrow one that cannot be evaluated fails the solve at 16 free variables, and is
  // passed over at 17 (the wide one runs).
  CHECK_FALSE(converged(solve(coupled_quadratic(24, 8, true), start_of(24), SolverOptions{}).status));
  CHECK(solve(coupled_quadratic(24, 7, true), start_of(24), SolverOptions{}).status == SolveStatus::Succeeded);
}

TEST_CASE("the default study's searches give the same optima on the narrow AutoDiff as on the wide one") {
  const DefaultSearch d;
  SearchSettings settings = d.settings;
  Objective objective = vdot_objective(d.sys);
  REQUIRE(objective.ad_narrow);
  const SearchOutcome narrow = worst_case_search(d.sys, objective, settings);
  objective.ad_narrow = nullptr;
  const SearchOutcome wide = worst_case_search(d.sys, objective, settings);
  CHECK(narrow.ipopt_best == wide.ipopt_best);
  CHECK(narrow.ipopt_point == wide.ipopt_point);
  CHECK(narrow.ipopt_evaluations == wide.ipopt_evaluations);
}
