// O10: the gain condition of eq. (10), Σ K_i |s_i| > β2 μ ‖s‖‖e‖ + ½ β1 ‖s‖² (with sat/tanh: Σ K_i s_i sw(s_i)):
//   soundness — wherever (10) holds, is V̇ < 0?  adequacy — where does the configured K fail (10)?
//   decrease — is V̇ < 0 over the region (the paper's conclusion)?  gain scale — which uniform scale c of K
//   satisfies (10) over the region, or a certificate that none does; and the largest error box where the
//   configured K suffices.
#include <cmath>
#include <sstream>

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

}  // namespace

std::vector<Evidence> prove_o10(const ProofSystem& sys, const SearchSettings& search, const Constants& k,
                                bool constants_reliable) {
  std::vector<Evidence> out;
  auto unreliable = [&](Evidence& e) {
    if (!constants_reliable) {
      e.verdict = combine(e.verdict, Verdict::Inconclusive);
      e.notes.push_back("the constants of O9 are not reliable (a search did not converge)");
    }
  };

  // Adequacy: max RHS(10) − LHS(10), and the largest error box free of violations.
  Evidence adequacy = o10_evidence(sys, search, "O10.adequacy", "the configured K satisfies (10) everywhere in the region", k);
  SearchOutcome gap;
  {
    const Objective o = eq10_gap_objective(sys, k);
    gap = worst_case_search(sys, o, search);
    fill_from_search(adequacy, gap, 0.0, "max RHS(10) - LHS(10)");
    unreliable(adequacy);

    if (adequacy.verdict == Verdict::Pass) {
      adequacy.figures["covered_error_scale"] = 1.0;
      adequacy.notes.push_back("no violation of (10) found: the configured K suffices over the whole region (error-box scale 1)");
    } else {
    // Coverage: the least ρ = max_i(|e_i|/e_max_i, |ė_i|/ed_max_i) at which (10) fails; (10) then holds
    // wherever ρ < ρ* (as far as the search sees), with the constants of the whole region (conservative).
    const Objective c = coverage_objective(sys, k);
    const auto& R = sys.region;
    const SearchOutcome cov = worst_case_search(sys, c, search);
    record_search(adequacy, cov, "min error-box scale rho where (10) fails", "coverage.");
    const double rho = cov.found() ? cov.best() : 1.0;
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
    if (cov.found()) {
      n << "(10) fails at error-box scale rho = " << rho << ": the configured K suffices (as far as the search "
        << "sees) only where |e_i| < " << rho << " e_max_i and |ed_i| < " << rho << " ed_max_i, i.e. |e| < ["
        << rho * R.e_max[0] << ", " << rho * R.e_max[1] << ", " << rho * R.e_max[2] << "], |ed| < ["
        << rho * R.ed_max[0] << ", " << rho * R.ed_max[1] << ", " << rho * R.ed_max[2] << "] (rest of the region unchanged)";
      if (sys.controller.switching.kind != control::Switching::Sign && sys.region.outside_boundary_layer && layer_reach < 1.0)
        n << "; that box lies inside the boundary layer (|s_i| < phi_i), so outside it the statement is vacuous";
    } else {
      n << "no violation of (10) found: the configured K suffices over the whole region (error-box scale 1)";
    }
    adequacy.notes.push_back(n.str());
    }
  }

  // Decrease: max V̇ over the region (the paper's conclusion "dV/dt < 0 for all s != 0").
  Evidence decrease = o10_evidence(sys, search, "O10.decrease", "dV/dt < 0 everywhere in the region (s != 0)", k);
  {
    const Objective o = vdot_objective(sys);
    fill_from_search(decrease, worst_case_search(sys, o, search), 0.0, "max dV/dt (along the closed loop, dual numbers)");
  }

  // Soundness: max V̇ subject to (10) holding (margin ≥ 1e-6). Implied when V̇ < 0 over the whole region.
  Evidence soundness = o10_evidence(sys, search, "O10.soundness", "wherever (10) holds in the region, dV/dt < 0", k);
  if (decrease.verdict == Verdict::Pass) {
    soundness.verdict = Verdict::Pass;
    soundness.worst_label = "max dV/dt over the whole region (O10.decrease), which bounds it where (10) holds";
    soundness.worst = decrease.worst;
    soundness.counterexample = decrease.counterexample;
    soundness.solver_status = decrease.solver_status;
    soundness.notes.push_back("implied by O10.decrease: dV/dt < 0 everywhere in the region, so also where (10) holds");
  } else {
    const Objective o = soundness_objective(sys, k);
    const SearchOutcome r = worst_case_search(sys, o, search);
    fill_from_search(soundness, r, 0.0, "max dV/dt subject to (10)");
    if (!r.found()) soundness.notes.push_back("(10) holds at no point found in the region: soundness is untested here");
    unreliable(soundness);
  }

  // Gain scale.
  {
    Evidence e = o10_evidence(sys, search, "O10.gain_scale",
                              "some uniform scale c of K satisfies (10) over the region (beta2 recomputed for c K)", k);
    if (adequacy.verdict == Verdict::Pass) {
      e.verdict = Verdict::Pass;
      e.worst_label = "max RHS(10) - LHS(10) at scale 1 (O10.adequacy)";
      e.worst = adequacy.worst;
      e.figures["sufficient_gain_scale"] = 1.0;
      e.notes.push_back("the configured K (scale 1) satisfies (10) over the region (O10.adequacy)");
    } else {
    const ProofSystem zero = with_gain_scale(sys, 0.0);
    const SearchOutcome growth_rate = diagonal_norm_search(sys, "b = sup ||lambdadot(K) - lambdadot(0)||", LambdaRateFromGain{&zero}, search);
    record_search(e, growth_rate, "b = sup ||lambdadot(K) - lambdadot(0)|| (beta2 grows like c b)", "growth.");
    const double b = growth_rate.best();
    e.figures["beta2_growth_per_unit_scale"] = b;
    bool reliable = search_reliable(growth_rate) && constants_reliable;
    // Is there x0 where b μ‖s‖‖e‖ > LHS(10)? Then c L(x0) < β2(c) μ‖s‖‖e‖ for every large c.
    const Objective og = growth_objective(sys, k, b);
    const SearchOutcome growth = std::isfinite(b) ? worst_case_search(sys, og, search) : SearchOutcome{};
    record_search(e, growth, "max b mu ||s|| ||e|| - LHS(10)", "asymptote.");
    reliable = reliable && search_reliable(growth);
    bool certificate = false;
    if (growth.found() && growth.best() > 0 && growth_rate.found()) {
      // Certificate: with x' the maximiser of b and x0 this point, for every c ≥ 0
      //   RHS(10)(c) − c·LHS(10) ≥ ‖λ̇(c, x')‖ μ‖s0‖‖e0‖ + ½β1‖s0‖² − c L0 =: φ(c) > 0,
      // since β2(c) ≥ ‖λ̇(c, x')‖ and μ, β1 are attained values. φ is convex piecewise linear in c:
      // its minimum over c ≥ 0 is at 0 or a kink.
      const RegionPoint<double> xp = unpack_point(growth_rate.best_point());
      const ClosedLoop<double> c1 = closed_loop(sys, xp), c0 = closed_loop(zero, xp);
      const ClosedLoop<double> at = closed_loop(sys, unpack_point(growth.best_point()));
      const Vec3<double> l0 = c0.lambda_rate, dl = c1.lambda_rate - c0.lambda_rate;
      const double P = k.mu * at.u.s.norm() * at.u.e.norm(), Q = 0.5 * k.beta1 * at.u.s.squaredNorm();
      const double L = switching_power(sys, at);
      auto phi = [&](double c) { return max_abs(l0 + c * dl) * P + Q - c * L; };
      std::vector<double> kinks{0.0};
      for (int i = 0; i < 3; ++i)
        if (dl[i] != 0 && -l0[i] / dl[i] > 0) kinks.push_back(-l0[i] / dl[i]);
      double phi_min = std::numeric_limits<double>::infinity();
      for (double c : kinks) phi_min = std::min(phi_min, phi(c));
      const double slope = max_abs(dl) * P - L;
      certificate = c1.ok && c0.ok && at.ok && slope > 0 && phi_min > 0;
      e.figures["certificate_min_over_c"] = phi_min;
      e.figures["certificate_asymptotic_slope"] = slope;
      if (certificate) {
        e.verdict = Verdict::Fail;
        e.worst_label = "min over c >= 0 of RHS(10) - c LHS(10) at the certificate (> 0: no scale works)";
        e.worst = phi_min;
        e.counterexample = describe_point(growth.best_point());
        for (const auto& [name, v] : describe_point(growth_rate.best_point())) e.counterexample["lambdadot_point." + name] = v;
        std::ostringstream n;
        n << "no uniform scale of K satisfies (10) on this region: beta2 grows like " << b
          << " c (lambdadot = dlambda/ded * edd and edd contains M^-1 c K sw(s)), and at the counterexample "
          << "b mu ||s|| ||e|| exceeds sum K_i s_i sw(s_i) by " << growth.best()
          << "; RHS(10) - c LHS(10) >= " << phi_min << " > 0 for every c >= 0 (replay: lambdadot_point.* gives beta2(c))";
        e.notes.push_back(n.str());
      }
    }
    if (!certificate) {
      // A sufficient scale: β2(c) ≤ β2(0) + c b, so c > sup (β2(0) P + Q)/(L − b P) suffices where L > b P.
      const SearchOutcome b20 =
          diagonal_norm_search(zero, "beta2 at K = 0", LambdaRate{}, search);
      record_search(e, b20, "beta2 at K = 0", "beta2_zero_gain.");
      const double beta2_0 = b20.best();
      const Objective orat = sufficient_scale_objective(sys, k, b, beta2_0);
      const SearchOutcome rat = worst_case_search(sys, orat, search);
      record_search(e, rat, "sufficient scale sup (beta2(0) P + Q)/(LHS - b P)", "ratio.");
      const double c_suff = 1.05 * rat.best();
      e.figures["sufficient_gain_scale"] = c_suff;
      bool verified = false;
      if (std::isfinite(c_suff) && c_suff > 0) {
        const ProofSystem sc = with_gain_scale(sys, c_suff);
        const SearchOutcome b2c =
            diagonal_norm_search(sc, "beta2 at c K", LambdaRate{}, search);
        record_search(e, b2c, "beta2 at the sufficient scale", "verify_beta2.");
        const Constants kc{k.beta1, b2c.best(), k.mu, k.e_smoothing};
        const Objective ov = eq10_gap_objective(sc, kc);
        const SearchOutcome vr = worst_case_search(sc, ov, search);
        record_search(e, vr, "max RHS(10) - LHS(10) at the sufficient scale", "verify.");
        verified = vr.found() && vr.best() <= 0;
        reliable = reliable && search_reliable(b20) && search_reliable(rat) && search_reliable(b2c) && search_reliable(vr);
        e.worst_label = "max RHS(10) - LHS(10) with K scaled by the sufficient scale";
        e.worst = vr.best();
        if (vr.found()) e.counterexample = describe_point(vr.best_point());
        e.figures["verified_beta2_at_scale"] = b2c.best();
      }
      std::ostringstream n;
      n << "K scaled by " << c_suff << (verified ? " satisfies (10) over the region (verified by search)"
                                                 : " was NOT verified to satisfy (10)");
      e.notes.push_back(n.str());
      e.verdict = verified ? (reliable ? Verdict::Pass : Verdict::Inconclusive) : Verdict::Inconclusive;
    }
    }
    out.push_back(soundness);
    out.push_back(adequacy);
    out.push_back(decrease);
    out.push_back(e);
  }
  return out;
}

}  // namespace afsmc::proofs
