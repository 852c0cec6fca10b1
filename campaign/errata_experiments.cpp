#include "campaign/errata_experiments.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "campaign/collect.hpp"
#include "common/rng.hpp"
#include "common/special_values.hpp"
#include "common/text_format.hpp"
#include "control/compute_control.hpp"
#include "control/switching.hpp"
#include "control/trajectory.hpp"
#include "control/validate.hpp"
#include "proofs/closed_loop.hpp"
#include "proofs/obligations.hpp"
#include "proofs/paper_terms.hpp"
#include "simulation/metrics.hpp"
#include "simulation/run_scenario.hpp"

namespace afsmc::campaign {
namespace {

// The first scenario with a constant target (Figures 3-4), or nullptr.
const sim::Scenario* constant_target_scenario(const study::Study& s) {
  for (const auto& sc : s.scenarios)
    if (sc.trajectory.kind == control::TrajectoryKind::Constant) return &sc;
  return nullptr;
}

// The largest disturbance bound over the study's scenarios (|f_ext,i| <= amplitude_i for every kind).
Vec3<double> scenario_disturbance_bound(const study::Study& s) {
  Vec3<double> f = Vec3<double>::Zero();
  for (const auto& sc : s.scenarios)
    if (sc.disturbance.kind != control::DisturbanceKind::None) f = f.cwiseMax(sc.disturbance.amplitude.cwiseAbs());
  return f;
}

void record_run_end(Evidence& e, const sim::SimulationResult& r) {
  e.counterexample["t"] = {r.end_time};
  e.counterexample["q"] = std_vector(r.end_q);
  e.counterexample["qd"] = std_vector(r.end_qd);
}

// The paper as printed, simulated: plant and nominal model eq. (2), law eq. (3), sign switching.
Evidence printed_simulation(const study::Study& s) {
  Evidence e = make_evidence("errata.eq2.printed_simulation", "eq. (2), eq. (3)", {PaperItem::Eq2, PaperItem::Eq3},
                             "the paper as printed (plant and nominal model eq. (2), law eq. (3), sign switching) "
                             "runs the constant target of Section 4 to its end");
  e.strength = Strength::Simulated;
  e.worst_label = "simulated time reached [s] (of the scenario's duration)";
  const sim::Scenario* sc = constant_target_scenario(s);
  if (!sc) {
    e.notes.push_back("the study has no scenario with a constant target: nothing was run");
    return e;
  }
  const model::Model<double> plant(model::Variant::Printed, s.plant.params);
  control::ControllerConfig c = control::with_kind(s.controller, control::ControllerKind::Afsmc);
  c.law = control::Law::Printed;
  c.switching.kind = control::Switching::Sign;
  c.nominal_variant = model::Variant::Printed;
  c.nominal = s.plant.params;
  const sim::SimulationResult r = sim::run_scenario(plant, c, *sc, s.integrator);
  const sim::Metrics m = sim::compute_metrics(r, Vec3<double>::Zero());
  e.region = "scenario \"" + sc->name + "\" (" + fmt_num(sc->duration) +
             " s) from q(0) = " + fmt_vec(std_vector(sc->q0)) + " to the target " +
             fmt_vec(std_vector(sc->trajectory.target));
  e.samples = r.series.size();
  e.worst = r.end_time;
  e.tolerance = sc->duration;
  e.solver_status.push_back(sim::to_string(r.status));
  e.notes.push_back(std::string("run: ") + sim::to_string(r.status) + " (" + r.message + ")");
  for (int i = 0; i < 3; ++i) {
    const auto& j = m.joint[static_cast<std::size_t>(i)];
    e.figures["peak_torque_joint" + std::to_string(i + 1)] = j.peak_torque;
    e.figures["overshoot_pct_joint" + std::to_string(i + 1)] = j.overshoot_pct;
  }
  e.figures["end_time"] = r.end_time;
  record_run_end(e, r);
  if (r.ok()) {
    e.verdict = Verdict::Pass;
  } else if (r.status == sim::RunStatus::IntegratorError) {
    e.verdict = Verdict::Inconclusive;
  } else {
    e.verdict = Verdict::Fail;
    // Where the printed M stops the run, its least eigenvalue there.
    const Mat3<double> M = plant.M(r.end_q);
    const double lmin = Eigen::SelfAdjointEigenSolver<Mat3<double>>(0.5 * (M + M.transpose())).eigenvalues().minCoeff();
    e.figures["min_eigenvalue_sym_M_at_end"] = lmin;
  }
  return e;
}

// eq. (3): the printed law against the derived one, both on the consistent plant with the exact nominal
// model: identity (8) by obligation O8 (proofs/), and the constant-target scenario.
void law_experiments(const study::Study& s, std::vector<Evidence>& out) {
  const sim::Scenario* sc = constant_target_scenario(s);
  const model::Model<double> plant(model::Variant::Lagrangian, s.plant.params);
  for (control::Law law : {control::Law::Printed, control::Law::Derived}) {
    const std::string name = control::to_string(law);
    control::ControllerConfig c = control::with_kind(s.controller, control::ControllerKind::Afsmc);
    c.law = law;
    c.nominal_variant = model::Variant::Lagrangian;
    c.nominal = s.plant.params;

    const proofs::ProofSystem sys{plant, c, s.region, s.proof};
    for (Evidence e : proofs::prove_o8(sys)) {
      if (e.id != "O8.nominal") continue;
      e.id = "errata.eq3." + name + "_law.O8";
      e.equation = "eq. (3), eq. (8)";
      e.paper_items = {PaperItem::Eq3, PaperItem::Eq8};
      e.notes.insert(e.notes.begin(), "obligation O8.nominal for the " + name + " law on the consistent plant");
      out.push_back(std::move(e));
    }

    Evidence e = make_evidence("errata.eq3." + name + "_law.simulation", "eq. (3)", {PaperItem::Eq3},
                               "under the " + name + " law (AFSMC, " + control::to_string(s.controller.switching.kind) +
                                   " switching) the consistent plant stays bounded and every tracking error ends "
                                   "smaller than it started (constant target of Section 4)");
    e.strength = Strength::Simulated;
    e.worst_label = "largest |e_i(end)| / |e_i(0)| over the joints (inf: the run did not end ok)";
    e.tolerance = 1.0;
    if (!sc) {
      e.notes.push_back("the study has no scenario with a constant target: nothing was run");
      out.push_back(std::move(e));
      continue;
    }
    e.region = "scenario \"" + sc->name + "\" (" + fmt_num(sc->duration) + " s) on the lagrangian plant";
    const sim::SimulationResult r = sim::run_scenario(plant, c, *sc, s.integrator);
    e.samples = r.series.size();
    e.solver_status.push_back(sim::to_string(r.status));
    e.notes.push_back(std::string("run: ") + sim::to_string(r.status) + " (" + r.message + "), end time " +
                      fmt_num(r.end_time) + " s");
    double worst = r.ok() ? 0.0 : kInf;
    if (!r.series.empty()) {
      for (int i = 0; i < 3; ++i) {
        const double e0 = std::abs(r.series.front().e[i]), e1 = std::abs(r.series.back().e[i]);
        e.figures["initial_abs_error_joint" + std::to_string(i + 1)] = e0;
        e.figures["final_abs_error_joint" + std::to_string(i + 1)] = e1;
        if (r.ok()) worst = std::max(worst, e0 > 0 ? e1 / e0 : (e1 > 0 ? kInf : 0.0));
      }
      const auto& last = r.series.back();
      e.counterexample["t"] = {last.t};
      e.counterexample["q"] = std_vector(last.q);
      e.counterexample["qd"] = std_vector(last.qd);
    }
    e.worst = worst;
    if (r.status == sim::RunStatus::IntegratorError) e.verdict = Verdict::Inconclusive;
    else e.verdict = r.ok() && worst < 1.0 ? Verdict::Pass : Verdict::Fail;
    out.push_back(std::move(e));
  }
}

double spectral_norm(const Mat3<double>& a) { return Eigen::JacobiSVD<Mat3<double>>(a).singularValues()(0); }

// A uniform point of the region box with every |s_i| >= margin.
proofs::RegionPoint<double> draw_point(const proofs::ProofSystem& sys, Rng& rng, const std::vector<double>& lo,
                                       const std::vector<double>& hi, std::vector<double>& x) {
  for (int k = 0; k < proofs::kRegionVariables; ++k) x[static_cast<std::size_t>(k)] = rng.uniform(lo[k], hi[k]);
  (void)sys;
  return proofs::unpack_point(x);
}

// "(10) ensures dV/dt < 0 for all s != 0", on the paper's scope.
Evidence eq10_global(const study::Study& s) {
  Evidence e = make_evidence("errata.eq10.global", "eq. (10)", {PaperItem::Eq10},
                             "with the configured K, condition (10) holds and dV/dt < 0 for all s != 0 (the paper's "
                             "statement, read on the model workspace, not on the study's region)");
  e.strength = Strength::Sampled;
  const proofs::Region scope = paper_scope_region();
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  const proofs::ProofSystem sys{plant, s.controller, scope, s.proof};
  e.region = proofs::describe_region(scope) + "; plant " + model::to_string(plant.variant()) + ", controller " +
             control::to_string(s.controller.kind) + " (law " + control::to_string(s.controller.law) + ", " +
             control::to_string(s.controller.switching.kind) +
             ", K = " + fmt_vec(std_vector(s.controller.switching.K)) + ")";
  const std::uint64_t seed = derive_seed(s.proof.seed, 1010);
  e.seed = seed;
  std::vector<double> lo, hi, x(proofs::kRegionVariables);
  proofs::region_bounds(scope, lo, hi);
  Rng rng(seed);
  const std::size_t n = std::max<std::size_t>(4096, 8 * static_cast<std::size_t>(s.proof.samples));
  // (a) beta1 = sup |Mdot| from below (sampled: a lower bound makes the refutation of (10) conservative);
  // (b) the largest dV/dt found where some |s_i| >= phi_i.
  double beta1_low = 0.0, vmax = -kInf;
  std::vector<double> vmax_at;
  std::size_t evaluated = 0, refused = 0, outside = 0;
  const bool layer = s.controller.switching.kind != control::Switching::Sign;
  for (std::size_t k = 0; k < n; ++k) {
    const proofs::RegionPoint<double> p = draw_point(sys, rng, lo, hi, x);
    beta1_low = std::max(beta1_low, spectral_norm(plant.Mdot(p.q, p.qd)));
    const proofs::ClosedLoopPoint<double> c = proofs::closed_loop(sys, p);
    if (!c.ok) {
      ++refused;
      continue;
    }
    ++evaluated;
    bool out_of_layer = !layer;
    for (int i = 0; i < 3; ++i) out_of_layer |= std::abs(c.u.s[i]) >= s.controller.switching.phi[i];
    if (!out_of_layer || !std::isfinite(c.Vdot)) continue;
    ++outside;
    if (c.Vdot > vmax) {
      vmax = c.Vdot;
      vmax_at = x;
    }
  }
  e.samples = evaluated;
  e.figures["beta1_lower_bound_workspace"] = beta1_low;
  e.figures["points_refused_by_the_plant"] = static_cast<double>(refused);
  e.figures["points_outside_boundary_layer"] = static_cast<double>(outside);
  // (10) along s = rho (1, 1, 1)/sqrt(3), e = 0: LHS = sum K_i |s_i| sw <= rho sum K_i / sqrt(3), RHS >= 1/2 beta1
  // rho^2.
  const double sumK = s.controller.switching.K.sum();
  const double rho_star = eq10_crossing_radius(sumK, beta1_low);
  e.figures["rho_star"] = rho_star;
  e.notes.push_back(
      "(10) along the ray s = rho (1,1,1)/sqrt(3): LHS <= rho sum K_i / sqrt(3) = " + fmt_num(sumK / std::sqrt(3.0)) +
      " rho grows linearly, RHS >= 1/2 beta1 rho^2 with beta1 >= " + fmt_num(beta1_low) +
      " (sampled over the workspace) quadratically: (10) fails for every |s| > rho* = " + fmt_num(rho_star) +
      ", for any fixed K");
  e.worst_label = "max dV/dt found outside the boundary layer over the paper-scope region (sampled)";
  e.tolerance = 0.0;
  e.worst = std::isfinite(vmax) ? vmax : kNaN;
  if (!vmax_at.empty()) e.counterexample = proofs::describe_point(vmax_at);
  if (std::isfinite(vmax) && vmax >= 0.0)
    e.notes.push_back("the conclusion itself fails: dV/dt = " + fmt_num(vmax) +
                      " >= 0 at a sampled point outside the "
                      "boundary layer (counterexample below)");
  else
    e.notes.push_back(
        "no sampled point with dV/dt >= 0 outside the boundary layer; the refutation rests on (10) alone");
  // FAIL: (10) cannot hold for all s with a fixed K (always, once beta1 > 0), or dV/dt >= 0 was found.
  if (std::isfinite(rho_star) || (std::isfinite(vmax) && vmax >= 0.0)) e.verdict = Verdict::Fail;
  else if (evaluated == 0) e.verdict = Verdict::Inconclusive;
  else e.verdict = Verdict::Pass;
  return e;
}

// beta2 = sup |lambdadot| grows with K (through edd = qdd_des - qdd, qdd driven by K sw(s)): sampled over
// the study's region for K scaled by 1, 10 and 100, with (10) at the region's largest s and e.
Evidence k_scaling(const study::Study& s) {
  Evidence e = make_evidence("errata.k_scaling", "eq. (10)", {PaperItem::Eq10},
                             "beta2 = sup |lambdadot| is a constant independent of K, as (10) treats it when K is "
                             "chosen to dominate beta2 mu |s| |e|");
  e.strength = Strength::Sampled;
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  e.region = proofs::describe_region(s.region) + " (the study's region)";
  const std::uint64_t seed = derive_seed(s.proof.seed, 1011);
  e.seed = seed;
  std::vector<double> lo, hi, x(proofs::kRegionVariables);
  proofs::region_bounds(s.region, lo, hi);
  const std::size_t n = static_cast<std::size_t>(std::max(512, s.proof.samples));
  if (s.controller.kind != control::ControllerKind::Afsmc) {
    e.notes.push_back("constant lambda: lambdadot = 0 for every K");
    e.verdict = Verdict::Pass;
    return e;
  }
  double first = kNaN, last = kNaN;
  std::size_t evaluated = 0;
  // (10) at the region's corner: |e_i| = e_max,i, s_i = ed_max,i + lambda_max e_max,i (the largest s there).
  const auto& R = s.region;
  const double lambda_max = *std::max_element(s.controller.fuzzy.output.begin(), s.controller.fuzzy.output.end());
  const Vec3<double> s_hat = R.ed_max + lambda_max * R.e_max;
  for (double scale : {1.0, 10.0, 100.0}) {
    proofs::ProofSystem sys{plant, s.controller, s.region, s.proof};
    sys.controller.switching.K *= scale;
    Rng rng(seed);  // the same points for every scale
    double beta2 = 0.0, beta1 = 0.0, mu = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const proofs::RegionPoint<double> p = draw_point(sys, rng, lo, hi, x);
      const proofs::ClosedLoopPoint<double> c = proofs::closed_loop(sys, p);
      if (!c.ok) continue;
      ++evaluated;
      beta2 = std::max(beta2, c.lambda_rate.cwiseAbs().maxCoeff());
      beta1 = std::max(beta1, spectral_norm(c.Mdot));
      mu = std::max(mu, spectral_norm(c.M));
    }
    double lhs = 0.0;
    for (int i = 0; i < 3; ++i)
      lhs += sys.controller.switching.K[i] * s_hat[i] *
             value_of(
                 control::switching_function(sys.controller.switching.kind, s_hat[i], sys.controller.switching.phi[i]));
    const double rhs = beta2 * mu * s_hat.norm() * R.e_max.norm() + 0.5 * beta1 * s_hat.squaredNorm();
    const std::string tag = "x" + fmt_num(scale);
    e.figures["beta2_K" + tag] = beta2;
    e.figures["lhs10_corner_K" + tag] = lhs;
    e.figures["rhs10_corner_K" + tag] = rhs;
    if (scale == 1.0) first = beta2;
    last = beta2;
  }
  e.figures["corner_norm_s"] = s_hat.norm();
  e.figures["corner_norm_e"] = R.e_max.norm();
  e.samples = evaluated;
  e.worst_label = "beta2(100 K) / beta2(K) (sampled lower bounds of the sups, same points)";
  e.worst = first > 0 ? last / first : kNaN;
  e.tolerance = 1.0;
  e.notes.push_back(
      "beta2 multiplies mu |s| |e| on the right of (10): it grows in proportion to K, so raising K "
      "raises both sides of (10) and their ratio tends to a constant; whether (10) holds for large K "
      "then depends on |e| (the region), not on K");
  e.verdict = std::isfinite(e.worst) ? (e.worst > 1.0 ? Verdict::Fail : Verdict::Pass) : Verdict::Inconclusive;
  return e;
}

// eq. (9) without the disturbance: at e = 0 the exact-model loop gives dV/dt = -sum K_i s_i sw(s_i) + s^T f_ext
// (f_ext enters q_dd with a minus sign, e_dd = q_dd_des - q_dd with a plus), RHS(9) = -sum K_i s_i sw(s_i) +
// 1/2 beta1 |s|^2, so dV/dt - RHS(9) = s^T f_ext - 1/2 beta1 |s|^2 > 0 for f_ext = f_max sign(s) and |s| small,
// whatever the finite beta1.
Evidence eq9_disturbance(const study::Study& s, const std::vector<Evidence>* obligations) {
  Evidence e = make_evidence("errata.eq9.disturbance", "eq. (9), eq. (10)", {PaperItem::Eq9, PaperItem::Eq10},
                             "eq. (9) bounds dV/dt with the scenarios' own disturbance bound |f_ext| <= f_max (it has "
                             "no s^T f_ext term)");
  e.strength = Strength::Sampled;
  const Vec3<double> fmax = scenario_disturbance_bound(s);
  double beta1 = kNaN;
  if (obligations)
    for (const auto& o : *obligations)
      if (o.id == "O9.bound")
        if (auto it = o.figures.find("beta1"); it != o.figures.end()) beta1 = it->second;
  e.figures["f_max_1"] = fmax[0];
  e.figures["f_max_2"] = fmax[1];
  e.figures["f_max_3"] = fmax[2];
  if (fmax.isZero()) {
    e.notes.push_back("no scenario of the study has a disturbance: nothing to bound");
    e.verdict = Verdict::Inconclusive;
    return e;
  }
  if (!std::isfinite(beta1)) {
    e.notes.push_back("not judged: beta1 of O9.bound is not available");
    return e;
  }
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  control::ControllerConfig c = s.controller;
  c.nominal_variant = plant.variant();  // the exact model: the erratum is about the missing term, not mismatch
  c.nominal = s.plant.params;
  proofs::Region R = s.region;
  R.fext_max = fmax;
  const proofs::ProofSystem sys{plant, c, R, s.proof};
  // A margin far beyond the searched beta1: the violation must not hinge on its value.
  const double beta1_used = 1000.0 * std::max(beta1, 1.0);
  e.figures["beta1_searched"] = beta1;
  e.figures["beta1_used"] = beta1_used;
  e.region =
      "one constructed point per |s|: q = (q_lo + q_hi)/2 of the study's region, q_dot = 0, e = 0, "
      "qdd_des = 0, e_dot = s = rho (1, 1, 1)/sqrt(3), f_ext = f_max sign(s), f_max = " +
      fmt_vec(std_vector(fmax)) + " (the scenarios' bound); exact model; beta1 = 1000 x max(O9 beta1, 1)";
  double worst = -kInf;
  for (double rho : {1e-2, 1e-3, 1e-4, 1e-5}) {
    proofs::RegionPoint<double> p;
    p.q = 0.5 * (R.q_lo + R.q_hi);
    p.qd.setZero();
    p.e.setZero();
    p.ed = Vec3<double>::Constant(rho / std::sqrt(3.0));
    p.qdd_des.setZero();
    p.fext = fmax;  // s = e_dot > 0 on every joint; f_ext enters e_dd = qdd_des - qdd with a plus sign
    p.dev.fill(0.0);
    const proofs::ClosedLoopPoint<double> cl = proofs::closed_loop(sys, p);
    ++e.samples;
    if (!cl.ok) continue;
    const proofs::Constants k{beta1_used, 0.0, 0.0, 0.0};
    const double excess = cl.Vdot - proofs::rhs_eq9(sys, k, cl);
    e.figures["dVdt_minus_rhs9_rho_" + fmt_num(rho)] = excess;
    if (excess > worst) {
      worst = excess;
      std::vector<double> xs(proofs::kRegionVariables, 0.0);
      for (int i = 0; i < 3; ++i) {
        xs[static_cast<std::size_t>(i)] = p.q[i];
        xs[static_cast<std::size_t>(9 + i)] = p.ed[i];
        xs[static_cast<std::size_t>(15 + i)] = p.fext[i];
      }
      e.counterexample = proofs::describe_point(xs);
    }
  }
  e.worst_label = "max dV/dt - RHS(9) at the constructed points (RHS with beta1 = 1000 x the searched one)";
  e.worst = std::isfinite(worst) ? worst : kNaN;
  e.tolerance = 0.0;
  e.verdict = judge(e.worst, 0.0, e.samples);
  e.notes.push_back(
      "at e = 0: dV/dt - RHS(9) = s^T f_ext - 1/2 beta1 |s|^2, positive for f_ext = f_max sign(s) once "
      "1/2 beta1 |s|^2 < sum f_max,i |s_i|, whatever the finite beta1; the bound needs + sum f_max,i |s_i| "
      "and (10) needs K_i > f_max,i");
  return e;
}

}  // namespace

double eq10_crossing_radius(double sum_K, double beta1) {
  return beta1 > 0 ? 2.0 * sum_K / (std::sqrt(3.0) * beta1) : kInf;
}

proofs::Region paper_scope_region() {
  proofs::Region r;  // proofs::Region's defaults: the workspace with |q_dot| <= 2, |e| <= 0.5, |e_dot| <= 1
  r.fext_max.setZero();
  r.parameter_deviation = 0.0;
  r.outside_boundary_layer = true;
  return r;
}

std::vector<Evidence> errata_experiments(const study::Study& s) {
  std::vector<Evidence> out;
  out.push_back(printed_simulation(s));
  law_experiments(s, out);
  out.push_back(eq10_global(s));
  out.push_back(k_scaling(s));
  return out;
}

std::vector<Evidence> errata_experiments_with_constants(const study::Study& s,
                                                        const std::vector<Evidence>* obligations) {
  return {eq9_disturbance(s, obligations)};
}

}  // namespace afsmc::campaign
