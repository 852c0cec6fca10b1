#include "simulation/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/all_finite.hpp"
#include "common/errors.hpp"
#include "common/limits.hpp"
#include "common/text.hpp"
#include "control/sliding_surface.hpp"
#include "simulation/cvode_integrator.hpp"
#include "simulation/cvode_options.hpp"
#include "simulation/plant_ode.hpp"
#include "simulation/rk4.hpp"

namespace afsmc::sim {

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::Ok: return "ok";
    case RunStatus::MassMatrixSingular: return "mass_matrix_singular";
    case RunStatus::MassMatrixIndefinite: return "mass_matrix_indefinite";
    case RunStatus::MassMatrixNonFinite: return "mass_matrix_nonfinite";
    case RunStatus::Diverged: return "diverged";
    case RunStatus::IntegratorError: return "integrator_error";
    case RunStatus::NonFinite: return "nonfinite";
    case RunStatus::Exception: return "exception";
  }
  return "unknown";
}

namespace {

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

RunStatus status_of(model::MassStatus m) {
  switch (m) {
    case model::MassStatus::Ok: return RunStatus::Ok;
    case model::MassStatus::NonFinite: return RunStatus::MassMatrixNonFinite;
    case model::MassStatus::Singular: return RunStatus::MassMatrixSingular;
    case model::MassStatus::Indefinite: return RunStatus::MassMatrixIndefinite;
  }
  return RunStatus::MassMatrixNonFinite;
}

void validate(const ClosedLoopSystem& loop) {
  const IntegratorConfig& c = loop.integrator;
  auto positive = [](double v, const char* field) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw InputError(field, "must be a positive finite number, got " + fmt("%g", v));
  };
  positive(c.sample_time, "integrator.sample_time");
  positive(c.rtol, "integrator.rtol");
  positive(c.atol, "integrator.atol");
  positive(c.divergence_bound, "integrator.divergence_bound");
  positive(loop.duration, "scenario.duration");
  // Bounded before the count is cast to an integer and reserved (study::validate names the keys earlier).
  if (!(loop.duration / c.sample_time <= static_cast<double>(limits::kMaxSamplesPerRun)))
    throw InputError("integrator.sample_time",
                     "scenario.duration / integrator.sample_time = " + format_number(loop.duration / c.sample_time) +
                         " samples per run, more than the limit " + std::to_string(limits::kMaxSamplesPerRun));
  if (!(c.max_step >= 0.0) || !std::isfinite(c.max_step))
    throw InputError("integrator.max_step", "must be ≥ 0 (0 = no limit)");
  if (c.max_steps <= 0) throw InputError("integrator.max_steps", "must be positive");
  if (!loop.q0.allFinite()) throw InputError("scenario.q0", "must be finite");
  if (!loop.qd0.allFinite()) throw InputError("scenario.qd0", "must be finite");
  if (c.rk4_substeps < 1) throw InputError("integrator.rk4_substeps", "must be >= 1");
  if (c.mode == Mode::Continuous && loop.controller_discontinuous) {
    throw InputError("integrator.mode",
                     "continuous mode needs a smooth controller, but controller.switching is sign (a discontinuous "
                     "right-hand side CVODE cannot integrate reliably); use mode = sampled-data or switching sat/tanh");
  }
  if (!loop.controller) throw std::invalid_argument("simulate_closed_loop: no controller");
  if (!loop.reference) throw std::invalid_argument("simulate_closed_loop: no reference");
}

// Ends the run: status, message, time.
void fail(SimulationResult& r, RunStatus s, double t, const std::string& what) {
  r.status = s;
  r.end_time = t;
  r.message = std::string(to_string(s)) + " at t = " + fmt("%.9g", t) + " s: " + what;
}

// The first step after a restart: the last one, allowed to grow ×2 per sample so that it can follow
// the dynamics up as well as down (error-test failures shrink it). Saves CVODE's estimate, which costs
// several right-hand-side evaluations at every one of the thousands of restarts.
double next_initial_step(double last, double ts) { return std::min(2.0 * last, ts); }

template <class Integrator>
class Runner {
 public:
  Runner(const ClosedLoopSystem& loop, PlantOde& ode, Integrator& integrator, bool restart_each_sample = true)
      : loop_(loop), ode_(ode), integ_(integrator), restart_(restart_each_sample) {}

  SimulationResult run() {
    SimulationResult r;
    const double ts = loop_.integrator.sample_time;
    const bool sampled = loop_.integrator.mode == Mode::SampledData;
    r.torque_held = sampled;
    const long n = std::max(1L, static_cast<long>(std::ceil(loop_.duration / ts - 1e-9)));
    r.series.reserve(static_cast<std::size_t>(n + 1));

    double y[kStateSize];
    for (int i = 0; i < 3; ++i) {
      y[i] = loop_.q0[i];
      y[3 + i] = loop_.qd0[i];
    }
    if (!sampled || !restart_) integ_.reset(0.0, y);
    double h0 = 0.0;  // first interval: let the integrator estimate its first step
    for (long k = 0;; ++k) {
      const double t = k == n ? loop_.duration : static_cast<double>(k) * ts;
      Sample smp;
      if (!take_sample(r, t, y, smp)) break;
      r.series.push_back(smp);
      r.end_time = t;
      if (k == n) break;
      const double t_next = k + 1 == n ? loop_.duration : static_cast<double>(k + 1) * ts;
      if (sampled) {
        ode_.held_tau = smp.tau;               // zero-order hold
        if (restart_) integ_.reset(t, y, h0);  // τ jumps at t: restart without the old step history
      }
      ode_.clear_refusal();
      // Sampled-data: τ changes at t_next, so no step may cross it. Continuous: interpolate.
      const AdvanceResult a = integ_.advance(t_next, sampled ? t_next : loop_.duration);
      if (a.status == AdvanceStatus::Root) {
        on_root(r, a);
        break;
      }
      if (a.status == AdvanceStatus::Failed) {
        on_failure(r, a);
        break;
      }
      for (int i = 0; i < kStateSize; ++i) y[i] = integ_.state()[i];
      h0 = next_initial_step(integ_.last_initial_step(), ts);
    }
    r.stats = integ_.stats();
    if (r.ok()) r.message = "ok";
    return r;
  }

 private:
  // Checks the state at a sample and evaluates the controller; false (and a status) when the run ends.
  bool take_sample(SimulationResult& r, double t, const double* y, Sample& smp) {
    smp.t = t;
    smp.q = Vec3<double>(y[0], y[1], y[2]);
    smp.qd = Vec3<double>(y[3], y[4], y[5]);
    r.end_q = smp.q;
    r.end_qd = smp.qd;
    if (!all_finite(smp.q) || !all_finite(smp.qd)) {
      fail(r, RunStatus::NonFinite, t, "plant state not finite");
      return false;
    }
    const double bound = loop_.integrator.divergence_bound;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(smp.q[i]) > bound || std::abs(smp.qd[i]) > bound) {
        fail(r, RunStatus::Diverged, t,
             fmt("joint %.0f: |q| = %.6g, |q̇| = %.6g", i + 1.0, std::abs(smp.q[i]), std::abs(smp.qd[i])) +
                 fmt(" beyond the divergence bound %g", bound));
        return false;
      }
    }
    const Mat3<double> M = loop_.plant.M(smp.q);
    if (model::mass_status(M) != model::MassStatus::Ok) {
      const model::MassCheck mass = model::check_mass_matrix(M);  // the figures for the message
      fail(r, status_of(mass.status), t,
           std::string("plant ") + model::to_string(mass.status) +
               fmt(" (least eigenvalue of (M+Mᵀ)/2 = %.6g, det M = %.6g)", mass.min_eig_sym, mass.det));
      return false;
    }
    const control::Reference<double> ref = loop_.reference(t);
    const control::ControlOutput<double> out = loop_.controller(t, smp.q, smp.qd, ref);
    smp.q_des = ref.q;
    smp.qd_des = ref.qd;
    smp.e = out.e;
    smp.s = out.s;
    smp.lambda = out.lambda;
    smp.tau = out.tau;
    smp.f_ext = ode_.disturbance(t, smp.q, smp.qd);
    if (!all_finite(ref.q) || !all_finite(ref.qd) || !all_finite(ref.qdd)) {
      fail(r, RunStatus::NonFinite, t, "reference not finite");
      return false;
    }
    if (!all_finite(out.tau) || !all_finite(out.s) || !all_finite(out.lambda)) {
      fail(r, RunStatus::NonFinite, t, "controller output not finite");
      return false;
    }
    if (!all_finite(smp.f_ext)) {
      fail(r, RunStatus::NonFinite, t, "disturbance not finite");
      return false;
    }
    smp.V = control::lyapunov_value(smp.s, M);  // eq. (5)
    return true;
  }

  void keep_end_state(SimulationResult& r) const {
    const double* y = integ_.state();
    r.end_q = Vec3<double>(y[0], y[1], y[2]);
    r.end_qd = Vec3<double>(y[3], y[4], y[5]);
  }

  void on_root(SimulationResult& r, const AdvanceResult& a) {
    keep_end_state(r);
    const double* y = integ_.state();
    const model::MassCheck m = model::check_mass_matrix(loop_.plant.M(Vec3<double>(y[0], y[1], y[2])));
    // At the located root λ_min is 0 to within the root tolerance; it may read as a tiny positive.
    const RunStatus s = m.status == model::MassStatus::Ok ? RunStatus::MassMatrixIndefinite : status_of(m.status);
    r.flag_name = a.flag_name;
    fail(r, s, a.t,
         "least eigenvalue of the plant's (M+Mᵀ)/2 crossed 0 (" + a.flag_name +
             fmt("; it is %.3g there", m.min_eig_sym) + fmt(", q = (%.6g, %.6g, ", y[0], y[1]) + fmt("%.6g))", y[2]));
  }

  void on_failure(SimulationResult& r, const AdvanceResult& a) {
    keep_end_state(r);  // where the integrator got to
    r.flag_name = a.flag_name;
    const PlantOde::Refusal& why = ode_.last_refusal();
    const std::string flag = a.flag_name + " (" + std::to_string(a.flag) + ")";
    if (a.rhs_failed && why.status != RunStatus::Ok) {
      // The integrator gave up because the right-hand side kept refusing: that refusal is the cause.
      fail(r, why.status, a.t, why.what + fmt(" at t = %.9g s; integrator: ", why.t) + flag);
    } else {
      const std::string refusal = why.status != RunStatus::Ok ? "; last right-hand-side refusal: " + why.what : "";
      fail(r, RunStatus::IntegratorError, a.t, flag + (a.message.empty() ? "" : ": " + a.message) + refusal);
    }
  }

  const ClosedLoopSystem& loop_;
  PlantOde& ode_;
  Integrator& integ_;
  bool restart_;
};

}  // namespace

double definiteness_margin(const Mat3<double>& M) {
  if (!all_finite(M)) return -1.0;  // a non-finite M counts as crossed
  const Mat3<double> S = 0.5 * (M + M.transpose());
  const double d1 = S(0, 0);
  if (!(d1 > 0.0)) return d1;
  const double l10 = S(1, 0) / d1, l20 = S(2, 0) / d1;
  const double d2 = S(1, 1) - l10 * S(1, 0);
  if (!(d2 > 0.0)) return d2;
  const double l21 = (S(2, 1) - l20 * S(1, 0)) / d2;
  const double d3 = S(2, 2) - l20 * S(2, 0) - l21 * l21 * d2;
  return std::min({d1, d2, d3});
}

SimulationResult simulate_closed_loop(const ClosedLoopSystem& loop) {
  validate(loop);
  PlantOde ode(loop);
  if (loop.integrator.method == Method::Rk4) {
    BasicRk4Integrator<PlantSystem> integ(PlantSystem{&ode},
                                          loop.integrator.sample_time / loop.integrator.rk4_substeps);
    return Runner<BasicRk4Integrator<PlantSystem>>(loop, ode, integ).run();
  }
  CvodeIntegrator integ(make_system(ode, loop.integrator.mode == Mode::SampledData), loop.integrator);
  return Runner<CvodeIntegrator>(loop, ode, integ).run();
}

SimulationResult simulate_closed_loop(const ClosedLoopSystem& loop, const CvodeOptions& cvode) {
  validate(loop);
  PlantOde ode(loop);
  CvodeIntegrator integ(make_system(ode, loop.integrator.mode == Mode::SampledData), loop.integrator, cvode);
  return Runner<CvodeIntegrator>(loop, ode, integ, cvode.restart_each_sample).run();
}

}  // namespace afsmc::sim
