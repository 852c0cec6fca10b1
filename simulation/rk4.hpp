#pragma once
// Classical fixed-step fourth-order Runge–Kutta on the same OdeSystem as CvodeIntegrator, with the
// same reset/advance interface: the reference the tests and benchmarks compare CVODE against.
// Roots are detected as a sign change between step ends and then located by bisection on the length
// of a partial RK4 step from the step's start (the closed loop's definiteness root ends a run at the
// crossing, not at the next sample, as with CVODE); the state returned is the one just past the root.
// On any system with OdeSystem's members (size, rhs, num_roots, roots): the closed loop passes its PlantOde
// itself (PlantSystem, plant_ode.hpp), so that its four right-hand sides and two roots per step are direct
// calls, not std::function's.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "simulation/ode.hpp"

namespace afsmc::sim {

// An OdeSystem's callbacks are checked when it is given; a system type of its own has member functions, and its
// sizes are compile-time constants.
inline void check_system(const OdeSystem& s) {
  if (s.size <= 0 || !s.rhs) throw std::invalid_argument("Rk4Integrator: empty ODE");
  if (s.num_roots > 0 && !s.roots) throw std::invalid_argument("Rk4Integrator: root count without roots");
}
template <class System>
void check_system(const System&) {
  static_assert(System::size > 0 && System::num_roots >= 0, "Rk4Integrator: empty ODE");
}

template <class System>
class BasicRk4Integrator {
 public:
  // `step`: the largest step; each advance() splits its interval into equal steps no larger.
  BasicRk4Integrator(System system, double step)
      : sys_(std::move(system)),
        h_(step),
        y_(n()),
        k1_(n()),
        k2_(n()),
        k3_(n()),
        k4_(n()),
        tmp_(n()),
        g_prev_(static_cast<std::size_t>(sys_.num_roots)),
        g_(static_cast<std::size_t>(sys_.num_roots)) {
    check_system(sys_);
    if (!(step > 0.0) || !std::isfinite(step)) throw std::invalid_argument("Rk4Integrator: step must be positive");
  }

  void reset(double t0, const double* y0, double /*initial_step*/ = 0.0) {
    t_ = t0;
    for (std::size_t i = 0; i < n(); ++i) y_[i] = y0[i];
    if (sys_.num_roots > 0) sys_.roots(t_, y_.data(), g_prev_.data());
    if (started_) ++stats_.resets;  // the first reset is a start, not a restart
    started_ = true;
  }

  AdvanceResult advance(double t_out, double /*t_stop*/) { return advance(t_out); }  // always lands on t_out
  AdvanceResult advance(double t_out) {
    AdvanceResult r;
    r.t = t_;
    if (!(t_out > t_)) return r;
    const long steps = std::max(1L, static_cast<long>(std::ceil((t_out - t_) / h_ - 1e-9)));
    const double t_start = t_;
    const double h = (t_out - t_start) / static_cast<double>(steps);
    for (long k = 0; k < steps; ++k) {
      if (sys_.num_roots > 0) y_start_ = y_;  // the bracket's left end, should a root be found in this step
      const double t_step = t_;
      const int flag = step(t_, h);
      if (flag != 0) {
        r.status = AdvanceStatus::Failed;
        r.flag = flag;
        r.flag_name = "RK4_RHS_FAIL";
        r.rhs_failed = true;
        r.message = "right-hand side returned " + std::to_string(flag) + " at t = " + std::to_string(t_);
        r.t = t_;
        return r;
      }
      t_ = k + 1 == steps ? t_out : t_start + static_cast<double>(k + 1) * h;
      if (sys_.num_roots > 0 && found_root(r)) {
        locate_root(t_step, r);
        r.t = t_;
        return r;
      }
    }
    r.t = t_;
    return r;
  }

  const double* state() const { return y_.data(); }
  double time() const { return t_; }
  int size() const { return sys_.size; }
  IntegratorStats stats() const { return stats_; }
  double last_initial_step() const { return h_; }

 private:
  std::size_t n() const { return static_cast<std::size_t>(sys_.size); }

  // One RK4 step from (t, y_) of length h; y_ unchanged on failure.
  int step(double t, double h) {
    const std::size_t m = n();
    int f = sys_.rhs(t, y_.data(), k1_.data());
    for (std::size_t i = 0; f == 0 && i < m; ++i) tmp_[i] = y_[i] + 0.5 * h * k1_[i];
    if (f == 0) f = sys_.rhs(t + 0.5 * h, tmp_.data(), k2_.data());
    for (std::size_t i = 0; f == 0 && i < m; ++i) tmp_[i] = y_[i] + 0.5 * h * k2_[i];
    if (f == 0) f = sys_.rhs(t + 0.5 * h, tmp_.data(), k3_.data());
    for (std::size_t i = 0; f == 0 && i < m; ++i) tmp_[i] = y_[i] + h * k3_[i];
    if (f == 0) f = sys_.rhs(t + h, tmp_.data(), k4_.data());
    stats_.rhs_evals += 4;
    if (f != 0) return f;
    for (std::size_t i = 0; i < m; ++i) y_[i] += h / 6.0 * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
    ++stats_.steps;
    return 0;
  }

  // r.roots_found is allocated at the first crossing only: a step without one (every step but a run's last)
  // allocates nothing.
  bool found_root(AdvanceResult& r) {
    sys_.roots(t_, y_.data(), g_.data());
    ++stats_.root_evals;
    bool any = false;
    for (std::size_t j = 0; j < g_.size(); ++j) {
      const bool crossed = (g_prev_[j] > 0.0 && g_[j] <= 0.0) || (g_prev_[j] < 0.0 && g_[j] >= 0.0);
      if (crossed) {
        if (!any) r.roots_found.assign(g_.size(), 0);
        r.roots_found[j] = g_[j] > g_prev_[j] ? 1 : -1;
        any = true;
      }
      g_prev_[j] = g_[j];
    }
    if (any) {
      r.status = AdvanceStatus::Root;
      r.flag_name = "RK4_ROOT";
    }
    return any;
  }

  // The root found in the step that started at (t0, y_start_) and ended at t_: bisects the length of a
  // partial step until the bracket is a few ulps of t wide, and leaves t_, y_ at its right end (the
  // first state found past the root). A refusal of the right-hand side inside the bracket keeps the end.
  void locate_root(double t0, const AdvanceResult& found) {
    const std::vector<double> y_end = y_;
    const double t_end = t_;
    std::vector<double> g_start(g_.size()), y_hi = y_end;
    double lo = 0.0, hi = t_end - t0;
    y_ = y_start_;
    sys_.roots(t0, y_.data(), g_start.data());
    for (int it = 0; it < 60 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * std::abs(t_end); ++it) {
      const double mid = 0.5 * (lo + hi);
      y_ = y_start_;
      if (step(t0, mid) != 0) break;
      sys_.roots(t0 + mid, y_.data(), g_.data());
      ++stats_.root_evals;
      bool crossed = false;
      for (std::size_t j = 0; j < g_.size(); ++j) {
        if (found.roots_found[j] == 0) continue;
        crossed = crossed || (g_start[j] > 0.0 && g_[j] <= 0.0) || (g_start[j] < 0.0 && g_[j] >= 0.0);
      }
      if (crossed) {
        hi = mid;
        y_hi = y_;
      } else {
        lo = mid;
      }
    }
    y_ = y_hi;
    t_ = hi == t_end - t0 ? t_end : t0 + hi;
    sys_.roots(t_, y_.data(), g_prev_.data());
  }

  System sys_;
  double h_;
  double t_ = 0.0;
  bool started_ = false;
  std::vector<double> y_, y_start_, k1_, k2_, k3_, k4_, tmp_, g_prev_, g_;
  IntegratorStats stats_;
};

using Rk4Integrator = BasicRk4Integrator<OdeSystem>;

}  // namespace afsmc::sim
