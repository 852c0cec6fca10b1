#include "properties/loop_properties.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/special_values.hpp"
#include "control/compute_control.hpp"
#include "control/fuzzy_tuner.hpp"
#include "control/trajectory.hpp"
#include "properties/case_classes.hpp"
#include "properties/generators.hpp"
#include "simulation/metrics.hpp"
#include "simulation/run_scenario.hpp"

namespace afsmc::properties {

namespace {

// Each evaluation simulates (ms): shrinking stops after this many (deterministic, a count).
constexpr int kSimulationShrinkBudget = 150;
// RK4 steps per sample when the case has a step disturbance and the loop runs RK4: a step in the
// right-hand side inside an RK4 step errs by up to about |Δf| h / (2 M_ii) in q̇ (the jump's impulse
// weighted by the stages after it): with |Δf| ≤ [5, 10, 5], M_ii ≥ [160, 36, 24] at h = Ts/4 at most
// 3.5e-5, within the 1e-4 that CVODE at rtol 1e-8 is stated to agree to on 1 s (suite_config.hpp).
constexpr int kStepSubsteps = 4;

// The largest excess over a bound among joints and samples, and what it measures (described only when it
// becomes the largest).
struct WorstExcess {
  double value = -kInf;
  std::string what;
  template <class Describe>
  void offer(double v, const Describe& describe) {
    if (v > value) {
      value = v;
      what = describe();
    }
  }
};

model::Model<double> plant_of(const SuiteConfig& c, const Deviation& dev) {
  return model::Model<double>(c.plant.variant(), deviated(c.plant.parameters(), dev));
}

// The extreme diagonal entries of the plant's M over the q box enlarged by the error bounds, on a 5^3 grid
// (M of the lagrangian model depends on q3 only, convexly, so the grid's ends are exact there).
struct DiagonalRange {
  Vec3<double> max = Vec3<double>::Constant(-kInf), min = Vec3<double>::Constant(kInf);
  double off_diagonal = 0.0;  // max |M_ij|, i ≠ j, on the grid
};
DiagonalRange diagonal_range(const model::Model<double>& plant, const proofs::Region& r) {
  DiagonalRange d;
  const Vec3<double> lo = r.q_lo - r.e_max, hi = r.q_hi + r.e_max;
  constexpr int n = 5;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int k = 0; k < n; ++k) {
        const Vec3<double> t(a / (n - 1.0), b / (n - 1.0), k / (n - 1.0));
        const Vec3<double> q = lo + t.cwiseProduct(hi - lo);
        const Mat3<double> M = plant.M(q);
        for (int i = 0; i < 3; ++i) {
          d.max[i] = std::max(d.max[i], M(i, i));
          d.min[i] = std::min(d.min[i], M(i, i));
          for (int j = 0; j < 3; ++j)
            if (i != j) d.off_diagonal = std::max(d.off_diagonal, std::abs(M(i, j)));
        }
      }
  return d;
}

bool has_surface(const control::ControllerConfig& k) { return k.kind != control::ControllerKind::Ctc; }

Vec3<double> layer_of(const control::ControllerConfig& k) { return sim::boundary_layer(k); }

std::string status_text(const sim::SimulationResult& r) {
  return std::string("run ended ") + sim::to_string(r.status) + " at t = " + std::to_string(r.end_time) +
         " s: " + r.message;
}

// The s-based properties need a run that finished; a run that ended early broke the promise.
sim::SimulationResult simulate(const SuiteConfig& c, const control::ControllerConfig& k, const LoopCase& x) {
  return sim::simulate_closed_loop(loop_of(c, k, x, c.horizon));
}

}  // namespace

rc::Gen<LoopCase> loop_case(const SuiteConfig& c, double fext_scale, bool allow_step) {
  return rc::gen::build(
      first_field(&LoopCase::e0, tracking_error(c.region)),
      rc::gen::set(&LoopCase::trajectory, desired_trajectory(c.region)),
      rc::gen::set(&LoopCase::disturbance, disturbance_signal(c.fext_max, c.horizon, fext_scale, allow_step)),
      rc::gen::set(&LoopCase::dev, parameter_deviation(c.region.parameter_deviation)));
}

sim::ClosedLoopSystem loop_of(const SuiteConfig& c, const control::ControllerConfig& controller, const LoopCase& x,
                              double horizon) {
  sim::Scenario sc;
  sc.name = "property";
  sc.duration = horizon;
  sc.trajectory = x.trajectory;
  sc.disturbance = x.disturbance;
  const control::Reference<double> ref0 = control::desired(x.trajectory, 0.0);
  sc.q0 = ref0.q - x.e0.e;
  sc.qd0 = ref0.qd - x.e0.ed;
  sim::IntegratorConfig integrator = c.loop_integrator;
  if (integrator.method == sim::Method::Rk4 && x.disturbance.kind == control::DisturbanceKind::Step)
    integrator.rk4_substeps = std::max(integrator.rk4_substeps, kStepSubsteps);
  return sim::make_closed_loop(plant_of(c, x.dev), controller, sc, integrator);
}

ReachingBound reaching_bound(const SuiteConfig& c, const LoopCase& x) {
  const control::ControllerConfig& k = c.controller;
  ReachingBound b;
  if (k.kind == control::ControllerKind::Afsmc) {
    b.lambda_min = *std::min_element(k.fuzzy.output.begin(), k.fuzzy.output.end());
    b.lambda_max = *std::max_element(k.fuzzy.output.begin(), k.fuzzy.output.end());
  } else {
    const Vec3<double> l = control::controller_lambda(k, x.e0.e, x.e0.ed);
    b.lambda_min = l.minCoeff();
    b.lambda_max = l.maxCoeff();
  }
  const Vec3<double> lambda0 = control::controller_lambda(k, x.e0.e, x.e0.ed);
  b.s0 = control::sliding_surface(x.e0.e, x.e0.ed, lambda0);
  const DiagonalRange m = diagonal_range(plant_of(c, x.dev), c.region);
  const Vec3<double> phi = layer_of(k);
  // Outside the layer |sw| is 1 for sign and sat, at least tanh(1) for tanh.
  const double gain = k.switching.kind == control::Switching::Tanh ? std::tanh(1.0) : 1.0;
  for (int i = 0; i < 3; ++i) {
    const double s0 = std::abs(b.s0[i]), d = c.fext_max[i], K = k.switching.K[i];
    b.e_bar[i] = std::max(std::abs(x.e0.e[i]), s0 / b.lambda_min);
    const double ed_bar = s0 + b.lambda_max * b.e_bar[i];
    const double edd_bar = (K + d) / m.min[i] + b.lambda_max * ed_bar;
    const double rate =
        k.kind == control::ControllerKind::Afsmc
            ? control::fuzzy_slope_bound_e(k.fuzzy, i) * ed_bar + control::fuzzy_slope_bound_ed(k.fuzzy, i) * edd_bar
            : 0.0;
    b.eta[i] = m.min[i] > 0 ? (gain * K - d) / m.max[i] - rate * b.e_bar[i] : std::numeric_limits<double>::quiet_NaN();
    if (s0 <= phi[i]) b.t_reach[i] = 0.0;
    else b.t_reach[i] = b.eta[i] > 0 ? (s0 - phi[i]) / b.eta[i] : kInf;
  }
  return b;
}

Observation eval_loop_bounded(const SuiteConfig& c, const LoopCase& x) {
  const sim::SimulationResult r = simulate(c, c.controller, x);
  if (!r.ok()) return violated("trajectory bound (" + status_text(r) + ")");
  if (!has_surface(c.controller)) return at_most(0.0, 0.0, "run completed within the divergence bound");
  const ReachingBound b = reaching_bound(c, x);
  const Vec3<double> phi = layer_of(c.controller);
  const double ts = c.integrator.sample_time;
  WorstExcess excess{.what = "no joint with eta > 0: only completion within the divergence bound checked"};
  for (int i = 0; i < 3; ++i) {
    if (!(b.eta[i] > 0)) continue;
    const double ed_bar = std::abs(b.s0[i]) + b.lambda_max * b.e_bar[i];
    const double bound =
        1.02 * std::max(std::abs(x.e0.e[i]), std::max(std::abs(b.s0[i]), phi[i]) / b.lambda_min) + ts * ed_bar;
    for (const auto& smp : r.series) {
      excess.offer(std::abs(smp.e[i]) - bound, [&] {
        return "max over t of |e_" + std::to_string(i + 1) + "(t)| - bound (bound " + std::to_string(bound) +
               ", at t = " + std::to_string(smp.t) + ")";
      });
    }
  }
  if (excess.value == -kInf) return at_most(0.0, 0.0, excess.what);
  return at_most(excess.value, 0.0, excess.what);
}

Observation eval_loop_lyapunov(const SuiteConfig& c, const LoopCase& x) {
  const sim::SimulationResult r = simulate(c, c.controller, x);
  if (!r.ok()) return violated("V decrease (" + status_text(r) + ")");
  const Vec3<double> phi = layer_of(c.controller);
  double worst = -kInf;
  double at = 0.0;
  for (std::size_t k = 0; k + 1 < r.series.size(); ++k) {
    const auto& a = r.series[k];
    if (!((a.s.cwiseAbs() - phi).array() > 0.0).any()) continue;  // the rule of sim::compute_metrics
    const double rel = (r.series[k + 1].V - a.V) / std::max(std::abs(a.V), 1e-300);
    if (rel > worst) {
      worst = rel;
      at = a.t;
    }
  }
  if (worst == -kInf) return not_applicable("s never outside the boundary layer");
  // An increase below 10·rtol is within the integrator's local error (seen: 1.2e-8 at rtol 1e-8 where RK4
  // and CVODE at rtol 1e-12 show V decreasing), not evidence against the decrease.
  return at_most(
      worst, 10.0 * c.integrator.rtol,
      "max relative increase of V over a sample interval outside the layer (at t = " + std::to_string(at) + ")");
}

// The joints the reaching bound is judged on (the screen and the evaluation must agree): a positive predicted
// reaching time, two samples short of the horizon at the latest.
bool reaching_judged(const SuiteConfig& c, const ReachingBound& b, int i) {
  return b.t_reach[i] > 0 && b.t_reach[i] + 2 * c.integrator.sample_time < c.horizon;
}

std::optional<Observation> screen_loop_reaching(const SuiteConfig& c, const LoopCase& x) {
  const ReachingBound b = reaching_bound(c, x);
  bool any = false;
  for (int i = 0; i < 3; ++i) any = any || reaching_judged(c, b, i);
  if (!any)
    return not_applicable("no joint outside the layer with eta > 0 and a predicted reaching time within the horizon");
  return std::nullopt;
}

Observation eval_loop_reaching(const SuiteConfig& c, const LoopCase& x) {
  if (auto screened = screen_loop_reaching(c, x)) return *screened;
  const ReachingBound b = reaching_bound(c, x);
  const sim::SimulationResult r = simulate(c, c.controller, x);
  if (!r.ok()) return violated("reaching time - bound (" + status_text(r) + ")");
  const sim::Metrics m = sim::compute_metrics(r, layer_of(c.controller));
  WorstExcess worst;
  for (int i = 0; i < 3; ++i) {
    if (!reaching_judged(c, b, i)) continue;
    const auto& j = m.joint[static_cast<std::size_t>(i)];
    if (!j.reached) {
      return violated("joint " + std::to_string(i + 1) + " never reached the boundary layer within " +
                      std::to_string(c.horizon) + " s; the bound |s(0)|/eta predicts " + std::to_string(b.t_reach[i]) +
                      " s");
    }
    const double measured = j.reaching_time;
    worst.offer(measured - b.t_reach[i], [&] {
      return "reaching time of joint " + std::to_string(i + 1) + " (" + std::to_string(measured) +
             " s) minus the bound |s(0)|/eta (" + std::to_string(b.t_reach[i]) + " s)";
    });
  }
  return at_most(worst.value, 2 * c.integrator.sample_time, worst.what);
}

std::optional<Observation> screen_loop_ultimate(const SuiteConfig& c, const LoopCase& x) {
  const ReachingBound b = reaching_bound(c, x);
  bool any = false;
  for (int i = 0; i < 3; ++i) any = any || b.t_reach[i] < c.horizon;
  if (!any) return not_applicable("no joint with a predicted reaching time within the horizon");
  return std::nullopt;
}

Observation eval_loop_ultimate(const SuiteConfig& c, const LoopCase& x) {
  if (auto screened = screen_loop_ultimate(c, x)) return *screened;
  const ReachingBound b = reaching_bound(c, x);
  const double horizon = c.horizon, ts = c.integrator.sample_time;
  const sim::SimulationResult r = simulate(c, c.controller, x);
  if (!r.ok()) return violated("ultimate error (" + status_text(r) + ")");
  const Vec3<double> phi = layer_of(c.controller);
  WorstExcess worst;
  for (int i = 0; i < 3; ++i) {
    if (!(b.t_reach[i] < horizon)) continue;
    const double ed_bar = std::abs(b.s0[i]) + b.lambda_max * b.e_bar[i];
    for (const auto& smp : r.series) {
      if (smp.t < b.t_reach[i]) continue;
      const double bound = phi[i] / b.lambda_min + b.e_bar[i] * std::exp(-b.lambda_min * (smp.t - b.t_reach[i]));
      worst.offer(std::abs(smp.e[i]) - (1.02 * bound + ts * ed_bar), [&] {
        return "|e_" + std::to_string(i + 1) +
               "(t)| minus phi/lambda_min + E e^{-lambda_min (t - t_r)} at t = " + std::to_string(smp.t) +
               " (ultimate bound phi/lambda_min = " + std::to_string(phi[i] / b.lambda_min) + ")";
      });
    }
  }
  if (worst.value == -kInf) return not_applicable("no samples after the predicted reaching times");
  return at_most(worst.value, 0.0, worst.what);
}

Observation eval_loop_versus(const SuiteConfig& c, const LoopCase& x, control::ControllerKind baseline) {
  control::ControllerConfig afsmc = c.controller, other = c.controller;
  afsmc.kind = control::ControllerKind::Afsmc;
  other.kind = baseline;
  const sim::SimulationResult ra = simulate(c, afsmc, x), rb = simulate(c, other, x);
  const std::string name = control::to_string(baseline);
  if (!ra.ok() && !rb.ok())
    return not_evaluable("both runs failed: afsmc " + status_text(ra) + "; " + name + " " + status_text(rb));
  if (!ra.ok()) return violated("IAE(afsmc) - 1.01 IAE(" + name + ") (afsmc " + status_text(ra) + ")");
  if (!rb.ok()) return holds("the afsmc run completed, the " + name + " run did not (" + status_text(rb) + ")");
  auto iae = [](const sim::SimulationResult& r, const Vec3<double>& phi) {
    const sim::Metrics m = sim::compute_metrics(r, phi);
    return m.joint[0].iae + m.joint[1].iae + m.joint[2].iae;
  };
  const double a = iae(ra, layer_of(afsmc)), o = iae(rb, layer_of(other));
  return at_most(a - 1.01 * o, 1e-9,
                 "IAE(afsmc) = " + std::to_string(a) + " vs IAE(" + name + ") = " + std::to_string(o) +
                     ": IAE(afsmc) - 1.01 IAE(" + name + ")");
}

std::vector<Property> loop_properties(const SuiteConfig& c, double fext_scale) {
  const auto gen = loop_case(c, fext_scale);
  const auto classes = [c](const LoopCase& x) { classify_loop_case(c, x); };
  std::vector<Property> out;
  out.push_back(make_property(
      meta("P.loop.bounded", "Lyapunov stability (Section 3)", {},
           "the run completes without divergence or a refused M, and |e_i(t)| stays within "
           "max(|e_i(0)|, max(|s_i(0)|, phi_i)/lambda_min) where eta_i > 0",
           "excess of |e_i(t)| over its bound"),
      gen, [c](const LoopCase& x) { return eval_loop_bounded(c, x); }, classes));
  if (has_surface(c.controller)) {
    out.push_back(make_property(
        meta("P.loop.lyapunov_decrease", "eq. (5), eq. (10): V decreasing", {PaperItem::Eq5, PaperItem::Eq10},
             "V = 1/2 s^T M s does not increase (by more than 10 rtol, the integrator's "
             "local accuracy) over any sample interval that starts outside the boundary layer",
             "max relative increase of V", true, 100),
        gen, [c](const LoopCase& x) { return eval_loop_lyapunov(c, x); }, classes));
    out.push_back(make_screened_property(
        meta("P.loop.reaching_time", "t_r <= |s(0)|/eta", {},
             "each joint with eta_i > 0 reaches the boundary layer by (|s_i(0)| - phi_i)/eta_i",
             "measured - predicted reaching time [s]", true, 100),
        gen, [c](const LoopCase& x) { return screen_loop_reaching(c, x); },
        [c](const LoopCase& x) { return eval_loop_reaching(c, x); }, classes));
    out.push_back(make_screened_property(
        meta("P.loop.ultimate_error", "|e_i| <= phi_i/lambda_min", {},
             "after the predicted reaching time, |e_i(t)| <= phi_i/lambda_min + "
             "E_i exp(-lambda_min (t - t_r))",
             "excess of |e_i(t)| over the ultimate bound", true, 100),
        gen, [c](const LoopCase& x) { return screen_loop_ultimate(c, x); },
        [c](const LoopCase& x) { return eval_loop_ultimate(c, x); }, classes));
  }
  // The paper's performance claims (Section 5): reported, not gated (Property::gating).
  Property versus_smc = meta("P.loop.afsmc_vs_smc", "Section 5: better than conventional SMC", {PaperItem::Section5},
                             "on equal terms, the AFSMC's total IAE is at most the constant-lambda SMC's (+1 %)",
                             "IAE(afsmc) - 1.01 IAE(smc)");
  Property versus_ctc = meta("P.loop.afsmc_vs_ctc", "Section 5: better than computed torque", {PaperItem::Section5},
                             "on equal terms, the AFSMC's total IAE is at most the computed-torque PD's (+1 %)",
                             "IAE(afsmc) - 1.01 IAE(ctc)");
  versus_smc.gating = versus_ctc.gating = false;
  out.push_back(make_property(
      versus_smc, gen, [c](const LoopCase& x) { return eval_loop_versus(c, x, control::ControllerKind::Smc); },
      classes));
  out.push_back(make_property(
      versus_ctc, gen, [c](const LoopCase& x) { return eval_loop_versus(c, x, control::ControllerKind::Ctc); },
      classes));
  for (auto& p : out) {
    p.shrink_budget = kSimulationShrinkBudget;
    p.simulates = true;
    // P.loop.lyapunov_decrease discards most cases after simulating them (s never leaves the layer: 1580
    // of 1680 on the default study), each discard a replay: it evaluates inline.
    p.speculate = p.id != "P.loop.lyapunov_decrease";
  }
  return out;
}

}  // namespace afsmc::properties
