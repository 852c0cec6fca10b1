// O6, O7, O8: the identities of eqs. (6), (7), (8) against the derivative of V along the closed loop,
// computed by dual numbers independently of the paper's algebra. Identities hold everywhere or fail at
// generic points, so these are sampled (uniformly over the region box, every |s_i| ≥ δ).
#include <cmath>
#include <sstream>

#include "common/worst_tracker.hpp"
#include "proofs/obligations.hpp"
#include "proofs/sampled_identity.hpp"

namespace afsmc::proofs {

namespace {

std::map<std::string, std::vector<double>> with_prefix(const std::string& prefix,
                                                       const std::map<std::string, std::vector<double>>& m) {
  std::map<std::string, std::vector<double>> r;
  for (const auto& [k, v] : m) r[prefix + k] = v;
  return r;
}

// The correct form is judged; the printed one is only reported beside it.
void fill_both_forms(Evidence& e, const WorstTracker& correct, const WorstTracker& printed, std::string worst_label) {
  correct.fill(e);
  e.worst_label = std::move(worst_label);
  e.figures["max_relative_residual_correct_form"] = correct.worst();
  e.figures["max_relative_residual_printed_form"] = printed.worst();
  e.figures["points_printed_form_wrong"] = static_cast<double>(printed.violations());
}

}  // namespace

std::vector<Evidence> prove_o6_o7(const ProofSystem& sys) {
  const double tol = sys.config.identity_tolerance;
  WorstTracker o6_correct(tol), o6_printed(tol), o7_correct(tol), o7_printed(tol);
  double o6_printed_abs = 0.0;
  for_each_sample(
      sys, 6,
      [&](const std::vector<double>& x, const ClosedLoopPoint<double>& c) {
        auto state = [&] { return describe_point(x); };
        const double sMsd = quad3(c.u.s, c.M, c.sdot), half_sMds = 0.5 * quad3(c.u.s, c.Mdot, c.u.s);
        // eq. (6) corrected vs the true V̇.
        const double r6c = std::abs(c.Vdot - vdot_eq6_correct(c)) /
                           (std::abs(c.Vdot) + std::abs(sMsd) + std::abs(half_sMds) + kIdentityTiny);
        o6_correct.offer(r6c, state);
        const double p6 = vdot_eq6_printed(c);
        o6_printed.offer(std::abs(c.Vdot - p6) / (std::abs(c.Vdot) + std::abs(p6) + kIdentityTiny), state);
        o6_printed_abs = std::max(o6_printed_abs, std::abs(c.Vdot - p6));
        // eq. (7): Mṡ (true) vs M(ë + λ̇e + λė); as printed Ṁs vs the same.
        const Vec3<double> Msd_true = mat_vec(c.M, c.sdot_true), Msd = mat_vec(c.M, c.sdot);
        o7_correct.offer(eq7_correct_residual(c).norm() / (Msd_true.norm() + Msd.norm() + kIdentityTiny), state);
        const Vec3<double> Mds = mat_vec(c.Mdot, c.u.s);
        o7_printed.offer(eq7_printed_residual(c).norm() / (Mds.norm() + Msd.norm() + kIdentityTiny), state);
      },
      [&] {
        o6_correct.skip();
        o6_printed.skip();
        o7_correct.skip();
        o7_printed.skip();
      });

  Evidence o6 = identity_evidence(sys, "O6", "eq. (6)", {PaperItem::Eq6},
                                  "dV/dt along the closed loop = s^T M sdot + 1/2 s^T Mdot s (eq. 6 as it must read); "
                                  "the printed s^T Mdot s + 1/2 s^T Mdot s is reported, not judged",
                                  6);
  fill_both_forms(o6, o6_correct, o6_printed,
                  "max relative |dV/dt - (s^T M sdot + 1/2 s^T Mdot s)| (dV/dt by dual numbers of V along the motion)");
  o6.figures["max_absolute_residual_printed_form"] = o6_printed_abs;
  {
    std::ostringstream n;
    n << "eq. (6) as printed (s^T Mdot s + 1/2 s^T Mdot s) misses dV/dt by up to " << o6_printed.worst()
      << " relative (" << o6_printed_abs << " absolute) at " << o6_printed.violations() << " of "
      << o6_printed.evaluated() << " points: its first term must be s^T M sdot";
    o6.notes.push_back(n.str());
  }
  if (o6_printed.violations() > 0) {
    Evidence tmp;
    o6_printed.fill(tmp);
    for (auto& [k, v] : with_prefix("printed_form_worst.", tmp.counterexample)) o6.counterexample[k] = v;
  }

  Evidence o7 = identity_evidence(sys, "O7", "eq. (7)", {PaperItem::Eq7},
                                  "M sdot = M (edd + lambdadot e + lambda ed) with sdot the true derivative of s along "
                                  "the closed loop and lambdadot computed with the edd the control produces; the "
                                  "printed 'Mdot s = M(...)' is reported, not judged",
                                  6);
  fill_both_forms(o7, o7_correct, o7_printed, "max relative ||M (sdot_true - (edd + lambdadot e + lambda ed))||");
  {
    std::ostringstream n;
    n << "eq. (7) as printed (Mdot s = M(edd + lambdadot e + lambda ed)) is off by up to " << o7_printed.worst()
      << " relative at " << o7_printed.violations() << " of " << o7_printed.evaluated()
      << " points: its left side must be M sdot";
    o7.notes.push_back(n.str());
  }
  if (!sys.config.lambda_rate_with_control)
    o7.notes.push_back("lambdadot computed with edd = 0 (ignoring that it depends on the control): not honest");
  return {o6, o7};
}

namespace {

// eq. (8) where its derivation holds: the plant is the controller's nominal model, no disturbance.
Evidence o8_nominal(const ProofSystem& sys) {
  ProofSystem nominal = sys;
  nominal.plant = control::nominal_model(sys.controller);
  nominal.region.fext_max = Vec3<double>::Zero();
  nominal.region.parameter_deviation = 0.0;
  Evidence e = identity_evidence(nominal, "O8.nominal", "eq. (8)", {PaperItem::Eq8},
                                 "with the exact nominal model and no disturbance, dV/dt = -sum K_i s_i sw(s_i) + "
                                 "s^T lambdadot M e + 1/2 s^T Mdot s (sw = sign: the printed -sum K_i|s_i|)",
                                 8);
  WorstTracker t(sys.config.identity_tolerance);
  double max_abs = 0.0;
  for_each_sample(
      nominal, 8,
      [&](const std::vector<double>& x, const ClosedLoopPoint<double>& c) {
        const double rhs = vdot_eq8(nominal, c);
        const double scale = std::abs(c.Vdot) + std::abs(switching_power(nominal, c)) + std::abs(lambda_rate_term(c)) +
                             std::abs(0.5 * quad3(c.u.s, c.Mdot, c.u.s));
        max_abs = std::max(max_abs, std::abs(c.Vdot - rhs));
        t.offer(std::abs(c.Vdot - rhs) / (scale + kIdentityTiny), [&] { return describe_point(x); });
      },
      [&] { t.skip(); });
  t.fill(e);
  e.worst_label = "max relative |dV/dt - RHS(8)|";
  e.figures["max_absolute_residual"] = max_abs;
  if (sys.controller.law == control::Law::Printed)
    e.notes.push_back(
        "law printed: tau lacks 2 M lambda ed relative to the law eq. (8) needs (q̈_d - λė instead of + λė)");
  if (!sys.config.lambda_rate_with_control)
    e.notes.push_back("lambdadot computed with edd = 0 (ignoring that it depends on the control): not honest");
  return e;
}

// eq. (8) with the terms it omits: on the configured plant, disturbance and parameter deviations of the
// region, dV/dt = RHS(8) + s^T w + s^T f_ext.
Evidence o8_perturbed(const ProofSystem& sys) {
  Evidence e = identity_evidence(sys, "O8.perturbed", "eq. (8)", {PaperItem::Eq8},
                                 "with disturbance and model mismatch, dV/dt = RHS(8) + s^T w + s^T f_ext, where "
                                 "w = M(qdd_d + lambda ed) + h + F + G + K sw(s) - tau on the plant (the mismatch "
                                 "term); RHS(8) alone is no longer dV/dt",
                                 9);
  WorstTracker t(sys.config.identity_tolerance);
  double max_sf = 0.0, max_sw = 0.0, max_ratio = 0.0;
  for_each_sample(
      sys, 9,
      [&](const std::vector<double>& x, const ClosedLoopPoint<double>& c) {
        const double rhs8 = vdot_eq8(sys, c);
        const double sw_term = dot3(c.u.s, law_residual(sys, c)), sf = dot3(c.u.s, c.x.fext);
        const double kp = std::abs(switching_power(sys, c));
        const double scale = std::abs(c.Vdot) + kp + std::abs(lambda_rate_term(c)) +
                             std::abs(0.5 * quad3(c.u.s, c.Mdot, c.u.s)) + std::abs(sw_term) + std::abs(sf);
        max_sf = std::max(max_sf, std::abs(sf));
        max_sw = std::max(max_sw, std::abs(sw_term));
        max_ratio = std::max(max_ratio, (std::abs(sw_term) + std::abs(sf)) / (kp + kIdentityTiny));
        t.offer(std::abs(c.Vdot - (rhs8 + sw_term + sf)) / (scale + kIdentityTiny), [&] { return describe_point(x); });
      },
      [&] { t.skip(); });
  t.fill(e);
  e.worst_label = "max relative |dV/dt - (RHS(8) + s^T w + s^T f_ext)|";
  e.figures["max_abs_s_dot_f_ext"] = max_sf;
  e.figures["max_abs_s_dot_mismatch_w"] = max_sw;
  e.figures["max_extra_terms_over_switching_power"] = max_ratio;
  std::ostringstream n;
  n << "terms absent from eq. (8): |s^T f_ext| up to " << max_sf << ", |s^T w| up to " << max_sw << "; together up to "
    << max_ratio << " x the switching power sum K_i s_i sw(s_i)";
  e.notes.push_back(n.str());
  // With no disturbance and an exact model the extra terms are zero by construction: say so, since the
  // check then repeats O8.nominal and tests nothing of what its claim is about.
  const bool exact_model = sys.region.parameter_deviation == 0.0 &&
                           sys.controller.nominal_variant == sys.plant.variant() &&
                           sys.controller.nominal == sys.plant.parameters();
  const bool vacuous = sys.region.fext_max.isZero() && exact_model;
  e.figures["vacuous"] = vacuous ? 1.0 : 0.0;
  if (vacuous)
    e.notes.insert(e.notes.begin(),
                   "vacuous on this region: no disturbance (f_ext = 0) and the exact model, so "
                   "s^T w = s^T f_ext = 0 and this repeats O8.nominal; it tests the perturbed "
                   "identity only where region.fext_max or a model mismatch is configured");
  return e;
}

}  // namespace

// eq. (8): dV/dt along the closed loop against the paper's right-hand side, on the nominal model and on
// the perturbed plant.
std::vector<Evidence> prove_o8(const ProofSystem& sys) { return {o8_nominal(sys), o8_perturbed(sys)}; }

}  // namespace afsmc::proofs
