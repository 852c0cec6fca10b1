// O10: the gain condition of eq. (10), Σ K_i |s_i| > β2 μ ‖s‖‖e‖ + ½ β1 ‖s‖² (with sat/tanh: Σ K_i s_i sw(s_i)):
//   soundness — wherever (10) holds, is V̇ < 0?  adequacy — where does the configured K fail (10)?
//   decrease — is V̇ < 0 over the region (the paper's conclusion)?  gain scale — which uniform scale c of K
//   satisfies (10) over the region, or a certificate that none does; and the largest error box where the
//   configured K suffices.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "proofs/objectives.hpp"
#include "proofs/obligations.hpp"

namespace afsmc::proofs {

namespace {

Evidence o10_evidence(const ProofSystem& sys, const SearchSettings& search, std::string id, std::string claim,
                      const Constants& k) {
  Evidence e;
  e.strength = Strength::Searched;
  e.id = std::move(id);
  e.equation = "eq. (10)";
  e.paper_items = {PaperItem::Eq10};
  e.claim = std::move(claim);
  e.region = describe_region(sys.region) + "; " + describe_domain(sys);
  e.seed = search.seed;
  e.figures["beta1"] = k.beta1;
  e.figures["beta2"] = k.beta2;
  e.figures["mu"] = k.mu;
  for (int i = 0; i < 3; ++i) e.figures["K_" + std::to_string(i + 1)] = sys.controller.switching.K[i];
  if (sys.controller.switching.kind != control::Switching::Sign) {
    e.notes.push_back(std::string("switching ") + control::to_string(sys.controller.switching.kind) +
                      ": the paper's sum K_i|s_i| is sum K_i s_i sw(s_i) here" +
                      (sys.region.outside_boundary_layer ? ", checked outside the boundary layer only" : ""));
  }
  return e;
}

ProofSystem with_gain_scale(const ProofSystem& sys, double c) {
  ProofSystem s = sys;
  s.controller.switching.K *= c;
  return s;
}

double max_abs(const Vec3<double>& v) { return v.cwiseAbs().maxCoeff(); }

// The inputs every step of O10 shares.
struct O10Context {
  const ProofSystem& sys;
  const SearchSettings& search;
  const Constants& k;
  bool constants_reliable;

  // A step that used the constants is INCONCLUSIVE when they are not reliable.
  void mark_unreliable(Evidence& e) const {
    if (!constants_reliable) {
      e.verdict = combine(e.verdict, Verdict::Inconclusive);
      e.notes.push_back("the constants of O9 are not reliable (a search did not converge)");
    }
  }
};

// Where (10) fails: the least error-box scale rho = max_i(|e_i|/e_max_i, |ė_i|/ed_max_i) at which it does; (10)
// then holds wherever rho < rho* (as far as the search sees), with the constants of the whole region.
void record_coverage(const O10Context& x, Evidence& adequacy) {
  const ProofSystem& sys = x.sys;
  const auto& R = sys.region;
  const SearchOutcome coverage =
      worst_case_search(sys, depending_on(coverage_objective(sys, x.k), {adequacy.worst}), x.search);
  record_search(adequacy, coverage, "min error-box scale rho where (10) fails", "coverage.");
  const double rho = coverage.found() ? coverage.best() : 1.0;
  adequacy.figures["covered_error_scale"] = rho;
  double layer_reach = 0.0;  // the largest |s_i|/φ_i inside the covered box (outside BL is empty if < 1)
  const double lmax = sys.controller.kind == control::ControllerKind::Afsmc
                          ? *std::max_element(sys.controller.fuzzy.output.begin(), sys.controller.fuzzy.output.end())
                          : sys.controller.lambda.maxCoeff();
  for (int i = 0; i < 3; ++i)
    layer_reach = std::max(layer_reach, rho * (R.ed_max[i] + lmax * R.e_max[i]) / sys.controller.switching.phi[i]);
  adequacy.figures["covered_box_max_s_over_phi"] = layer_reach;
  std::ostringstream n;
  n.precision(6);
  if (coverage.found()) {
    n << "(10) fails at error-box scale rho = " << rho << ": the configured K suffices (as far as the search "
      << "sees) only where |e_i| < " << rho << " e_max_i and |ed_i| < " << rho << " ed_max_i, i.e. |e| < ["
      << rho * R.e_max[0] << ", " << rho * R.e_max[1] << ", " << rho * R.e_max[2] << "], |ed| < [" << rho * R.ed_max[0]
      << ", " << rho * R.ed_max[1] << ", " << rho * R.ed_max[2] << "] (rest of the region unchanged)";
    if (sys.controller.switching.kind != control::Switching::Sign && sys.region.outside_boundary_layer &&
        layer_reach < 1.0)
      n << "; that box lies inside the boundary layer (|s_i| < phi_i), so outside it the statement is vacuous";
  } else {
    n << "no violation of (10) found: the configured K suffices over the whole region (error-box scale 1)";
  }
  adequacy.notes.push_back(n.str());
}

// Adequacy: max RHS(10) − LHS(10), and where it fails, the largest error box free of violations.
Evidence adequacy_step(const O10Context& x) {
  Evidence adequacy =
      o10_evidence(x.sys, x.search, "O10.adequacy", "the configured K satisfies (10) everywhere in the region", x.k);
  const SearchOutcome gap = worst_case_search(x.sys, eq10_gap_objective(x.sys, x.k), x.search);
  fill_from_search(adequacy, gap, 0.0, "max RHS(10) - LHS(10)");
  x.mark_unreliable(adequacy);
  if (adequacy.verdict == Verdict::Pass) {
    adequacy.figures["covered_error_scale"] = 1.0;
    adequacy.notes.push_back(
        "no violation of (10) found: the configured K suffices over the whole region (error-box scale 1)");
  } else {
    record_coverage(x, adequacy);
  }
  return adequacy;
}

// Decrease: max V̇ over the region (the paper's conclusion "dV/dt < 0 for all s != 0").
Evidence decrease_step(const O10Context& x) {
  Evidence decrease = o10_evidence(x.sys, x.search, "O10.decrease", "dV/dt < 0 everywhere in the region (s != 0)", x.k);
  fill_from_search(decrease, worst_case_search(x.sys, vdot_objective(x.sys), x.search), 0.0,
                   "max dV/dt (along the closed loop, dual numbers)");
  return decrease;
}

// Soundness: max V̇ subject to (10) holding (margin ≥ 1e-6). Implied when V̇ < 0 over the whole region.
Evidence soundness_step(const O10Context& x, const Evidence& decrease) {
  Evidence soundness =
      o10_evidence(x.sys, x.search, "O10.soundness", "wherever (10) holds in the region, dV/dt < 0", x.k);
  if (decrease.verdict == Verdict::Pass) {
    soundness.verdict = Verdict::Pass;
    soundness.worst_label = "max dV/dt over the whole region (O10.decrease), which bounds it where (10) holds";
    soundness.worst = decrease.worst;
    soundness.counterexample = decrease.counterexample;
    soundness.solver_status = decrease.solver_status;
    soundness.notes.push_back("implied by O10.decrease: dV/dt < 0 everywhere in the region, so also where (10) holds");
    return soundness;
  }
  const SearchOutcome constrained =
      worst_case_search(x.sys, depending_on(soundness_objective(x.sys, x.k), {decrease.worst}), x.search);
  fill_from_search(soundness, constrained, 0.0, "max dV/dt subject to (10)");
  if (!constrained.found())
    soundness.notes.push_back("(10) holds at no point found in the region: soundness is untested here");
  x.mark_unreliable(soundness);
  return soundness;
}

// The certificate that no uniform scale works: with x' the maximiser of b (growth_rate) and x0 the point
// where b μ‖s‖‖e‖ > LHS(10) (growth), for every c ≥ 0
//   RHS(10)(c) − c·LHS(10) ≥ ‖λ̇(c, x')‖ μ‖s0‖‖e0‖ + ½β1‖s0‖² − c L0 =: φ(c) > 0,
// since β2(c) ≥ ‖λ̇(c, x')‖ and μ, β1 are attained values. φ is convex piecewise linear in c: its minimum
// over c ≥ 0 is at 0 or a kink. True (and e filled as a FAIL) when the certificate holds.
bool no_scale_certificate(const O10Context& x, const ProofSystem& zero_gain, const SearchOutcome& growth_rate,
                          const SearchOutcome& growth, double b, Evidence& e) {
  const ProofSystem& sys = x.sys;
  const RegionPoint<double> xp = unpack_point(growth_rate.best_point());
  const ClosedLoopPoint<double> c1 = closed_loop(sys, xp), c0 = closed_loop(zero_gain, xp);
  const ClosedLoopPoint<double> at = closed_loop(sys, unpack_point(growth.best_point()));
  const Vec3<double> l0 = c0.lambda_rate, dl = c1.lambda_rate - c0.lambda_rate;
  const double P = x.k.mu * at.u.s.norm() * at.u.e.norm(), Q = 0.5 * x.k.beta1 * at.u.s.squaredNorm();
  const double L = switching_power(sys, at);
  auto phi = [&](double c) { return max_abs(l0 + c * dl) * P + Q - c * L; };
  std::vector<double> kinks{0.0};
  for (int i = 0; i < 3; ++i)
    if (dl[i] != 0 && -l0[i] / dl[i] > 0) kinks.push_back(-l0[i] / dl[i]);
  double phi_min = std::numeric_limits<double>::infinity();
  for (double c : kinks) phi_min = std::min(phi_min, phi(c));
  const double slope = max_abs(dl) * P - L;
  const bool certificate = c1.ok && c0.ok && at.ok && slope > 0 && phi_min > 0;
  e.figures["certificate_min_over_c"] = phi_min;
  e.figures["certificate_asymptotic_slope"] = slope;
  if (!certificate) return false;
  e.verdict = Verdict::Fail;
  e.worst_label = "min over c >= 0 of RHS(10) - c LHS(10) at the certificate (> 0: no scale works)";
  e.worst = phi_min;
  e.counterexample = describe_point(growth.best_point());
  for (const auto& [name, v] : describe_point(growth_rate.best_point()))
    e.counterexample["lambdadot_point." + name] = v;
  std::ostringstream n;
  n << "no uniform scale of K satisfies (10) on this region: beta2 grows like " << b
    << " c (lambdadot = dlambda/ded * edd and edd contains M^-1 c K sw(s)), and at the counterexample "
    << "b mu ||s|| ||e|| exceeds sum K_i s_i sw(s_i) by " << growth.best() << "; RHS(10) - c LHS(10) >= " << phi_min
    << " > 0 for every c >= 0 (replay: lambdadot_point.* gives beta2(c))";
  e.notes.push_back(n.str());
  return true;
}

// A sufficient scale: β2(c) ≤ β2(0) + c b, so c > sup (β2(0) P + Q)/(L − b P) suffices where L > b P; the
// scale found is verified by a search of (10) with K scaled by it.
// `decided_by`: the growth search's best, which decided that this runs.
void sufficient_scale(const O10Context& x, const ProofSystem& zero_gain, double b, double decided_by, bool reliable,
                      Evidence& e) {
  const ProofSystem& sys = x.sys;
  const SearchOutcome beta2_zero_gain =
      diagonal_norm_search(zero_gain, "beta2 at K = 0", LambdaRate{}, x.search, {b, decided_by});
  record_search(e, beta2_zero_gain, "beta2 at K = 0", "beta2_zero_gain.");
  const double beta2_0 = beta2_zero_gain.best();
  const SearchOutcome ratio =
      worst_case_search(sys, depending_on(sufficient_scale_objective(sys, x.k, b, beta2_0), {decided_by}), x.search);
  record_search(e, ratio, "sufficient scale sup (beta2(0) P + Q)/(LHS - b P)", "ratio.");
  const double c_suff = 1.05 * ratio.best();
  e.figures["sufficient_gain_scale"] = c_suff;
  bool verified = false;
  if (std::isfinite(c_suff) && c_suff > 0) {
    const ProofSystem scaled = with_gain_scale(sys, c_suff);
    const SearchOutcome beta2_at_scale =
        diagonal_norm_search(scaled, "beta2 at c K", LambdaRate{}, x.search, {c_suff, decided_by});
    record_search(e, beta2_at_scale, "beta2 at the sufficient scale", "verify_beta2.");
    const Constants k_scaled{x.k.beta1, beta2_at_scale.best(), x.k.mu, x.k.e_smoothing};
    const SearchOutcome verification =
        worst_case_search(scaled, depending_on(eq10_gap_objective(scaled, k_scaled), {c_suff, decided_by}), x.search);
    record_search(e, verification, "max RHS(10) - LHS(10) at the sufficient scale", "verify.");
    verified = verification.found() && verification.best() <= 0;
    reliable = reliable && search_reliable(beta2_zero_gain) && search_reliable(ratio) &&
               search_reliable(beta2_at_scale) && search_reliable(verification);
    e.worst_label = "max RHS(10) - LHS(10) with K scaled by the sufficient scale";
    e.worst = verification.best();
    if (verification.found()) e.counterexample = describe_point(verification.best_point());
    e.figures["verified_beta2_at_scale"] = beta2_at_scale.best();
  }
  std::ostringstream n;
  n << "K scaled by " << c_suff
    << (verified ? " satisfies (10) over the region (verified by search)" : " was NOT verified to satisfy (10)");
  e.notes.push_back(n.str());
  e.verdict = verified ? (reliable ? Verdict::Pass : Verdict::Inconclusive) : Verdict::Inconclusive;
}

// Gain scale: which uniform scale c of K satisfies (10) over the region (β2 recomputed for c K), or a
// certificate that none does.
Evidence gain_scale_step(const O10Context& x, const Evidence& adequacy) {
  const ProofSystem& sys = x.sys;
  Evidence e = o10_evidence(sys, x.search, "O10.gain_scale",
                            "some uniform scale c of K satisfies (10) over the region (beta2 recomputed for c K)", x.k);
  if (adequacy.verdict == Verdict::Pass) {
    e.verdict = Verdict::Pass;
    e.worst_label = "max RHS(10) - LHS(10) at scale 1 (O10.adequacy)";
    e.worst = adequacy.worst;
    e.figures["sufficient_gain_scale"] = 1.0;
    e.notes.push_back("the configured K (scale 1) satisfies (10) over the region (O10.adequacy)");
    return e;
  }
  const ProofSystem zero_gain = with_gain_scale(sys, 0.0);
  const SearchOutcome growth_rate = diagonal_norm_search(sys, "b = sup ||lambdadot(K) - lambdadot(0)||",
                                                         LambdaRateFromGain{&zero_gain}, x.search, {adequacy.worst});
  record_search(e, growth_rate, "b = sup ||lambdadot(K) - lambdadot(0)|| (beta2 grows like c b)", "growth.");
  const double b = growth_rate.best();
  e.figures["beta2_growth_per_unit_scale"] = b;
  bool reliable = search_reliable(growth_rate) && x.constants_reliable;
  // Is there x0 where b μ‖s‖‖e‖ > LHS(10)? Then c L(x0) < β2(c) μ‖s‖‖e‖ for every large c.
  const SearchOutcome growth =
      std::isfinite(b) ? worst_case_search(sys, growth_objective(sys, x.k, b), x.search) : SearchOutcome{};
  record_search(e, growth, "max b mu ||s|| ||e|| - LHS(10)", "asymptote.");
  reliable = reliable && search_reliable(growth);
  const bool certificate = growth.found() && growth.best() > 0 && growth_rate.found() &&
                           no_scale_certificate(x, zero_gain, growth_rate, growth, b, e);
  if (!certificate) sufficient_scale(x, zero_gain, b, growth.best(), reliable, e);
  return e;
}

}  // namespace

std::vector<Evidence> prove_o10(const ProofSystem& sys, const SearchSettings& search, const Constants& k,
                                bool constants_reliable) {
  const O10Context x{sys, search, k, constants_reliable};
  const Evidence adequacy = adequacy_step(x);
  const Evidence decrease = decrease_step(x);
  const Evidence soundness = soundness_step(x, decrease);
  const Evidence gain_scale = gain_scale_step(x, adequacy);
  return {soundness, adequacy, decrease, gain_scale};
}

std::vector<Evidence> prove_o10_decrease(const ProofSystem& sys, const SearchSettings& search, const Constants& k,
                                         bool constants_reliable) {
  const O10Context x{sys, search, k, constants_reliable};
  const Evidence decrease = decrease_step(x);
  return {soundness_step(x, decrease), decrease};
}

Evidence prove_o10_adequacy(const ProofSystem& sys, const SearchSettings& search, const Constants& k,
                            bool constants_reliable) {
  return adequacy_step(O10Context{sys, search, k, constants_reliable});
}

}  // namespace afsmc::proofs
