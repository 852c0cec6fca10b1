#include "properties/law_properties.hpp"

#include <algorithm>
#include <cmath>

#include "common/matrix_norms.hpp"
#include "properties/case_classes.hpp"
#include "properties/generators.hpp"

namespace afsmc::properties {

namespace {

// The point with the parts a setting excludes set to zero.
LawCase restricted(LawCase x, bool keep_fext, bool keep_deviation) {
  if (!keep_fext) x.x.fext.setZero();
  if (!keep_deviation) x.x.dev.fill(0.0);
  return x;
}

// The magnitudes V̇ is made of, to judge its residuals relatively.
double vdot_scale(const proofs::ProofSystem& sys, const proofs::ClosedLoopPoint<double>& cl) {
  const Vec3<double>& s = cl.u.s;
  return std::max({1.0, std::abs(proofs::switching_power(sys, cl)), std::abs(proofs::lambda_rate_term(cl)),
                   std::abs(0.5 * s.dot(cl.Mdot * s)), std::abs(cl.Vdot), std::abs(s.dot(cl.x.fext))});
}

Observation plant_refused(const proofs::ClosedLoopPoint<double>& cl) {
  return not_evaluable("the plant's forward dynamics refused M(q) at q = " + show_vec(cl.x.q) +
                       " (singular or indefinite): V-dot is undefined there");
}

// V̇ < 0 where `lhs` > rhs(10) with margin; the margin keeps rounding from deciding the precondition.
Observation decrease_where(double lhs, double rhs, const proofs::ClosedLoopPoint<double>& cl, double scale,
                           const std::string& what) {
  if (!(lhs - rhs > 1e-9 * scale)) return not_applicable(what + " does not hold here");
  return below(cl.Vdot, 0.0, "V-dot where " + what + " holds (margin " + std::to_string(lhs - rhs) + ")");
}

}  // namespace

bool outside_layer(const control::SwitchingConfig& sw, const Vec3<double>& s) {
  for (int i = 0; i < 3; ++i) {
    if (sw.kind == control::Switching::Sign ? s[i] != 0.0 : std::abs(s[i]) >= sw.phi[i]) return true;
  }
  return false;
}

proofs::ProofSystem proof_system(const SuiteConfig& c, bool exact_nominal) {
  proofs::ProofSystem sys{c.plant, c.controller, c.region, proofs::ProofConfig{}};
  if (exact_nominal) {
    sys.controller.nominal_variant = c.plant.variant();
    sys.controller.nominal = c.plant.parameters();
  }
  return sys;
}

proofs::Constants local_constants(const proofs::ClosedLoopPoint<double>& cl) {
  proofs::Constants k;
  k.beta1 = spectral_norm(cl.Mdot);
  k.beta2 = cl.lambda_rate.cwiseAbs().maxCoeff();
  k.mu = spectral_norm(cl.M);
  return k;
}

Observation eval_law_identity8(const SuiteConfig& c, const LawCase& x0) {
  const LawCase x = restricted(x0, false, false);
  const proofs::ProofSystem sys = proof_system(c, true);
  const auto cl = proofs::closed_loop(sys, x.x);
  if (!cl.ok) return plant_refused(cl);
  const double r = std::abs(cl.Vdot - proofs::vdot_eq8(sys, cl));
  return at_most(r / vdot_scale(sys, cl), 1e-9, "|V-dot_true - eq. (8)| / scale");
}

// A registered law's own argument (control/law.hpp): V̇ as it states it, exact model, no disturbance.
Observation eval_law_own_vdot(const SuiteConfig& c, const LawCase& x0) {
  const LawCase x = restricted(x0, false, false);
  const proofs::ProofSystem sys = proof_system(c, true);
  const auto cl = proofs::closed_loop(sys, x.x);
  if (!cl.ok) return plant_refused(cl);
  const double argued = control::argued_vdot(sys.controller, cl.u.s, cl.sw);
  const double scale = std::max({1.0, std::abs(cl.Vdot), std::abs(argued)});
  return at_most(std::abs(cl.Vdot - argued) / scale, 1e-9, "|V-dot_true - argued V-dot| / scale");
}

Observation eval_law_decomposition(const SuiteConfig& c, const LawCase& x) {
  const proofs::ProofSystem sys = proof_system(c, false);
  const auto cl = proofs::closed_loop(sys, x.x);
  if (!cl.ok) return plant_refused(cl);
  const Vec3<double> w = proofs::law_residual(sys, cl);
  const double predicted = proofs::vdot_eq8(sys, cl) + cl.u.s.dot(w) + cl.u.s.dot(x.x.fext);
  const double scale = std::max(vdot_scale(sys, cl), std::abs(cl.u.s.dot(w)));
  return at_most(std::abs(cl.Vdot - predicted) / scale, 1e-9, "|V-dot_true - (eq. (8) + s^T w + s^T f_ext)| / scale");
}

Observation eval_law_decrease_where_eq10(const SuiteConfig& c, const LawCase& x0) {
  const LawCase x = restricted(x0, false, false);
  const proofs::ProofSystem sys = proof_system(c, true);
  const auto cl = proofs::closed_loop(sys, x.x);
  if (!cl.ok) return plant_refused(cl);
  const double lhs = proofs::switching_power(sys, cl);
  const double rhs = proofs::rhs_eq10(local_constants(cl), cl);
  return decrease_where(lhs, rhs, cl, vdot_scale(sys, cl), "condition (10)");
}

Observation eval_law_k_adequate(const SuiteConfig& c, const LawCase& x0) {
  const LawCase x = restricted(x0, false, false);
  const proofs::ProofSystem sys = proof_system(c, true);
  const auto cl = proofs::closed_loop(sys, x.x);
  if (!cl.ok) return plant_refused(cl);
  if (!outside_layer(c.controller.switching, cl.u.s)) return not_applicable("s is inside the boundary layer");
  return below(cl.Vdot, 0.0, "V-dot outside the boundary layer");
}

Observation eval_law_disturbance(const SuiteConfig& c, const LawCase& x0) {
  // The condition assumes the configured bound c.fext_max, whatever the cases were drawn with.
  const LawCase x = restricted(x0, true, false);
  const proofs::ProofSystem sys = proof_system(c, true);
  const auto cl = proofs::closed_loop(sys, x.x);
  if (!cl.ok) return plant_refused(cl);
  const double lhs = proofs::switching_power(sys, cl) - c.fext_max.dot(cl.u.s.cwiseAbs());
  const double rhs = proofs::rhs_eq10(local_constants(cl), cl);
  return decrease_where(lhs, rhs, cl, vdot_scale(sys, cl), "condition (10) with the disturbance bound");
}

std::vector<Property> law_properties(const SuiteConfig& c, double fext_scale) {
  const auto exact = law_case(c.region, Vec3<double>::Zero());
  const auto perturbed = law_case(c.region, c.fext_max, fext_scale);
  const auto classes = [c](const LawCase& x) { classify_law_case(c, x); };
  std::vector<Property> out;
  auto add = [&](Property p, const auto& gen, Observation (*eval)(const SuiteConfig&, const LawCase&)) {
    out.push_back(make_property(
        std::move(p), gen, [c, eval](const LawCase& x) { return eval(c, x); }, classes));
  };
  Property pk =
      meta("P.law.K_adequate", "eqs. (8)-(10): V-dot < 0 for s != 0", {PaperItem::Eq8, PaperItem::Eq9, PaperItem::Eq10},
           "with the configured K, the true V-dot is negative at every point of the region outside the boundary layer",
           "V-dot", true, 100);
  if (control::is_registered(c.controller.kind)) {
    // Its own argument in place of eqs. (8)-(10) (proofs/own_argument.cpp): its V̇, and V̇ < 0.
    add(meta("P.law.own_vdot", "own argument", {},
             std::string("with the exact nominal model and no disturbance, the true V-dot equals what the ") +
                 control::to_string(c.controller.kind) + " argument states (" +
                 control::law_traits(c.controller.kind)->argument + ")",
             "|V-dot_true - argued V-dot| / scale"),
        exact, eval_law_own_vdot);
    pk.equation = "own argument: V-dot < 0 for s != 0";
    pk.paper_items = {};
    add(pk, exact, eval_law_k_adequate);
    return out;
  }
  add(meta("P.law.identity8", "eq. (8)", {PaperItem::Eq8},
           "with the exact nominal model and no disturbance, the true V-dot equals eq. (8) "
           "for the law under test",
           "|V-dot_true - eq. (8)| / scale"),
      exact, eval_law_identity8);
  add(meta("P.law.decomposition", "eq. (8) + mismatch and disturbance terms", {PaperItem::Eq8},
           "the true V-dot equals eq. (8) + s^T w + s^T f_ext with the configured nominal "
           "model, deviations and disturbances",
           "|V-dot_true - decomposition| / scale"),
      perturbed, eval_law_decomposition);
  Property p10 =
      meta("P.law.decrease_where_eq10", "eq. (10) => V-dot < 0 (O10 soundness)", {PaperItem::Eq10},
           "wherever condition (10) holds (constants at the point), the true V-dot is negative", "V-dot", true, 100);
  add(p10, exact, eval_law_decrease_where_eq10);
  add(pk, exact, eval_law_k_adequate);
  Property pd =
      meta("P.law.disturbance", "eq. (10) with |f_ext| <= d", {PaperItem::Eq10},
           "with a disturbance within its bound, V-dot < 0 wherever the switching power exceeds sum d_i|s_i| + RHS(10)",
           "V-dot", true, 100);
  add(pd, perturbed, eval_law_disturbance);
  return out;
}

}  // namespace afsmc::properties
