// The trajectory certificates R.reaching, R.invariant, R.settling (certify/reaching.hpp).
#include "certify/reaching.hpp"

#include "common/bits_hex.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "certify/budget.hpp"
#include "certify/certificate_registry.hpp"
#include "certify/certificate_runs.hpp"
#include "certify/evidence_names.hpp"
#include "certify/problems_reaching.hpp"
#include "certify/region_enclosure.hpp"
#include "certify/run_record.hpp"
#include "certify/sampled_data.hpp"
#include "certify/shared_run.hpp"
#include "certify/sliding_rate.hpp"
#include "common/special_values.hpp"

namespace afsmc::certify {

namespace {

Evidence make(const proofs::ProofSystem& sys, std::string id, std::string equation, PaperItems paper_items,
              std::string claim) {
  Evidence e = make_evidence(std::move(id), std::move(equation), std::move(paper_items), std::move(claim));
  e.strength = Strength::Searched;
  e.region = proofs::describe_region(sys.region) + "; plant " + model::to_string(sys.plant.variant());
  e.notes.push_back(!structured_rate_applies(sys) ? "s-dot by the generic closed loop (dual numbers through the "
                                                    "plant's forward dynamics)"
                    : plant_is_nominal(sys)
                        ? "s-dot by the structured closed loop (plant = nominal, derived law: "
                          "sdot = -M^-1 (K sw(s) - f_ext) + lambdadot e; certify/sliding_rate.hpp)"
                        : "s-dot by the structured closed loop of a deviated plant (derived law: sdot = -M_p^-1 "
                          "(K sw(s) - f_ext - w) + lambdadot e, w = dM (qdd_des + lambda ed) + dh + dG of the "
                          "parameter differences; certify/sliding_rate.hpp)");
  return e;
}

// An attempt at a scale with a run pending: the scale search cannot go on in this walk.
struct PendingStep {};

void set_failing_point(Evidence& e, const std::vector<double>& x) {
  if (x.empty()) return;
  for (const auto& [name, v] : proofs::describe_point(x)) e.counterexample[name] = v;
}

// η_i over box ∩ {|s_i| ≥ φ_i}, per joint: [proven = −sup bound, attained = −best point value].
struct Rates {
  Vec3<double> proven = Vec3<double>::Constant(kNaN), attained = Vec3<double>::Constant(kNaN);
  bool certified = true;  // every η_i proven > 0
  int failing = -1;       // a joint with a point where s_i ṡ_i ≥ 0 outside the layer
  std::vector<double> failing_point;
};

Rates sliding_rates(Evidence& e, const proofs::ProofSystem& sys, const CertifyConfig& c, const Box& box,
                    const std::string& prefix, const Budget& b) {
  Rates out;
  for (int i = 0; i < 3; ++i) {
    const Problem p = sliding_rate_problem(sys, i, box, sys.controller.switching.phi[i], false);
    // The bracket's tolerance is β2's (certify.beta2_tolerance): ṡ carries λ̇ through the closed loop too.
    const Result r = bracket_sup(p, c.beta2_tolerance, with_role(b, joint_key(prefix, i)));
    record_run(e, r, joint_key(prefix, i) + ".");
    e.figures["boxes"] += static_cast<double>(r.boxes);
    out.proven[i] = -r.upper;  // sup sign(s)ṡ ≤ upper over every leaf, open or closed
    out.attained[i] = -r.attained;
    e.figures[joint_key(prefix + "_proven", i)] = out.proven[i];
    e.figures[joint_key(prefix + "_attained", i)] = out.attained[i];
    e.figures[joint_key(prefix + "_relative_width", i)] = relative_width(-out.attained[i], -out.proven[i]);
    if (!(std::isfinite(r.upper) && r.upper < 0)) out.certified = false;
    if (std::isfinite(r.attained) && r.attained >= 0 && out.failing < 0) {
      out.failing = i;
      out.failing_point = r.best_point;
    }
  }
  return out;
}

void judge_rates(Evidence& e, const Rates& r, const char* where) {
  std::ostringstream n;
  n.precision(6);
  n << e.figures["boxes"] << " boxes; eta " << where << ": proven lower " << vec_text(r.proven) << ", attained "
    << vec_text(r.attained) << " (eta_i in [proven, attained])";
  e.notes.push_back(n.str());
  e.worst_label = "least proven lower bound of eta_i";
  e.worst = r.proven.minCoeff();
  e.tolerance = 0.0;
  if (r.certified && r.proven.allFinite()) {
    // Every leaf, closed or left open at the budget, has its enclosure ≤ −proven_i < 0: the lower bound of
    // η_i is closed on every box even where the bracket stayed wider than certify.constant_tolerance.
    e.verdict = Verdict::Pass;
    e.strength = Strength::Certified;
    e.notes.push_back(
        "every box's enclosure is below -eta_proven_i: the lower bounds are proven over the whole box; "
        "a budget stop only leaves the bracket wider than certify.beta2_tolerance (figures "
        "eta*_relative_width.jointN)");
  } else if (r.failing >= 0) {
    e.verdict = Verdict::Fail;
    e.worst_label = "s_i sdot_i / |s_i| at the counterexample, joint " + std::to_string(r.failing + 1);
    e.worst = -r.attained[r.failing];
    set_failing_point(e, r.failing_point);
    e.notes.push_back("counterexample (double): the sliding condition fails outside the layer for joint " +
                      std::to_string(r.failing + 1));
  } else {
    e.verdict = Verdict::Inconclusive;
  }
}

}  // namespace

std::string invariance_section(double scale) { return "R.invariant@" + bits_hex(scale); }

namespace {

// R.invariant's evidence before its runs: the claim, B's figures, the covering box and the reference class.
Evidence invariance_evidence(const proofs::ProofSystem& sys, const TrajectorySet& set) {
  std::ostringstream claim;
  claim.precision(6);
  claim << "B = {|e_i| <= eps_i, |s_i| <= sigma_i}, eps = " << vec_text(set.epsilon)
        << ", sigma = " << vec_text(set.sigma) << " (scale " << set.scale
        << "), is forward invariant: s_i sdot_i < 0 on |s_i| = sigma_i, e_i edot_i < 0 on "
        << "|e_i| = eps_i";
  Evidence e =
      make(sys, "R.invariant", "eqs. (3), (7); s = edot + lambda e", {PaperItem::Eq3, PaperItem::Eq7}, claim.str());
  const Vec3<double> ed = error_rate_bound(sys.controller, set);
  e.figures["scale"] = set.scale;
  for (int i = 0; i < 3; ++i) {
    e.figures[joint_key("epsilon", i)] = set.epsilon[i];
    e.figures[joint_key("sigma", i)] = set.sigma[i];
    e.figures[joint_key("edot_max", i)] = ed[i];
    // The reference class B assumes: q = q_d − e and q̇ = q̇_d − ė stay in the region's box.
    e.figures[joint_key("qd_des_max", i)] = sys.region.qd_max[i] - ed[i];
    e.figures[joint_key("q_des_lo", i)] = sys.region.q_lo[i] + set.epsilon[i];
    e.figures[joint_key("q_des_hi", i)] = sys.region.q_hi[i] - set.epsilon[i];
  }
  e.notes.push_back(
      "covering box: e_i in +-eps_i, edot_i in +-(sigma_i + lambda_hi eps_i) = +-" + vec_text(ed) +
      ", q, qdot, qdd_des of the region; s-faces enclosed over {|s_i| >= sigma_i} (a superset of the "
      "face), counterexamples moved onto |s_i| = sigma_i along edot_i; e-faces with e_i fixed at +-eps_i");
  e.notes.push_back(
      "valid for references with q_des in [q_lo + eps, q_hi - eps], |qd_des_i| <= qd_max_i - edot_max_i "
      "(figures qd_des_max.jointN), |qdd_des| <= the region's bound");
  return e;
}

}  // namespace

Evidence invariance_certificate(const proofs::ProofSystem& sys, const CertifyConfig& c, const TrajectorySet& set,
                                const ProgressFn& box_progress, proofs::SearchLedger* ledger, ProofRecorder* recorder,
                                const std::string& section) {
  Evidence e = invariance_evidence(sys, set);
  const Box box = set_box(sys.controller, sys.region, set);
  Budget b = budget_of(c, box_progress, ledger);
  b.recorder = recorder;
  b.certificate = section;
  bool all = true;
  std::size_t boxes = 0;
  for (int i = 0; i < 3 && e.verdict != Verdict::Fail; ++i) {
    std::vector<std::pair<std::string, Problem>> faces;
    faces.emplace_back("face_s" + std::to_string(i + 1), sliding_rate_problem(sys, i, box, set.sigma[i], true));
    faces.emplace_back("face_e" + std::to_string(i + 1) + "+",
                       error_face_problem(sys, i, box, set.epsilon[i], set.sigma[i]));
    faces.emplace_back("face_e" + std::to_string(i + 1) + "-",
                       error_face_problem(sys, i, box, -set.epsilon[i], set.sigma[i]));
    for (const auto& [name, p] : faces) {
      const Result r = prove_below(p, 0.0, with_role(b, name));
      record_run(e, r, name + ".");
      boxes += r.boxes;
      e.figures[name + ".proven_upper"] = r.upper;
      e.figures[name + ".attained"] = r.attained;
      if (r.outcome == Outcome::Certified) continue;
      all = false;
      if (r.outcome == Outcome::Counterexample || r.outcome == Outcome::ViolationBox) {
        const bool s_face = name.rfind("face_s", 0) == 0;
        const std::vector<double> x =
            s_face ? face_point(sys, i, box, set.sigma[i], r.counterexample) : r.counterexample;
        e.verdict = Verdict::Fail;
        // A violation box of an e-face lies on the face (e_i fixed); one of an s-face covers {|s_i| ≥ σ_i},
        // not only the face, so only its double face point is reported.
        e.strength = !s_face && r.violation_box ? Strength::Certified : Strength::Searched;
        e.worst_label = name + ": " + p.name + " at the counterexample (double, on the face)";
        e.worst = p.point(x).value;
        set_failing_point(e, x);
        e.counterexample["face"] = {static_cast<double>(i + 1), s_face ? 1.0 : 0.0};
        e.notes.push_back("counterexample on " + name + ": the field points outward (" + p.name + " >= 0)");
        break;
      }
    }
  }
  e.figures["boxes"] = static_cast<double>(boxes);
  e.tolerance = 0.0;
  if (e.verdict == Verdict::Fail) return e;
  e.worst_label = "largest proven upper bound over the faces (< 0: inward)";
  double worst = -kInf;
  for (const auto& [k, v] : e.figures)
    if (k.size() > 13 && k.compare(k.size() - 13, 13, ".proven_upper") == 0) worst = std::max(worst, v);
  e.worst = worst;
  if (all) {
    e.verdict = Verdict::Pass;
    e.strength = Strength::Certified;
  } else {
    e.verdict = Verdict::Inconclusive;
  }
  return e;
}

namespace {
Evidence settling_evidence(const proofs::ProofSystem& sys) {
  Evidence st = make(sys, "R.settling", "eqs. (3), (7); edot = s - lambda e", {PaperItem::Eq3, PaperItem::Eq7},
                     "every trajectory starting in B reaches the layer within max_i (sigma_i - phi_i)/eta_i and "
                     "settles to |e_i| <= 2 phi_i/lambda_lo within the stated bound");
  st.worst = kNaN;
  return st;
}

// φ and λ_lo of the controller, η not (yet) proven.
SettlingInputs unproven_settling(const control::ControllerConfig& c) {
  SettlingInputs in;
  in.phi = c.switching.phi;
  in.lambda_lo = lambda_range(c).lo;
  in.eta = Vec3<double>::Constant(kNaN);
  return in;
}
}  // namespace

Evidence settling_certificate(const proofs::ProofSystem& sys, const CertifyConfig& c, const TrajectorySet& set,
                              const std::string& context, SettlingBound& sb, const ProgressFn& runs,
                              proofs::SearchLedger* ledger, ProofRecorder* recorder) {
  const Vec3<double> phi = sys.controller.switching.phi;
  const LambdaRange lr = lambda_range(sys.controller);
  sb.inputs = unproven_settling(sys.controller);
  sb.bound = kNaN;
  Evidence st = settling_evidence(sys);
  Budget b = budget_of(c, runs, ledger);
  b.recorder = recorder;
  b.certificate = "R.settling";
  const Rates set_rates = sliding_rates(st, sys, c, set_box(sys.controller, sys.region, set), "eta_set", b);
  judge_rates(st, set_rates, "over B outside the layer");
  if (st.verdict != Verdict::Pass) return st;
  sb.inputs.eta = set_rates.proven;
  sb.band = 2.0 * phi.cwiseQuotient(lr.lo);
  const Vec3<double> tr = reaching_time_bound(sb.inputs, set.sigma);
  sb.bound = settling_time_bound(sb.inputs, set.epsilon, set.sigma, sb.band);
  st.figures["reaching_time_bound"] = tr.maxCoeff();
  st.figures["settling_time_bound"] = sb.bound;
  st.figures["paper_settling_claim"] = 0.5;
  for (int i = 0; i < 3; ++i) {
    st.figures[joint_key("reaching_time_bound", i)] = tr[i];
    st.figures[joint_key("band", i)] = sb.band[i];
    st.figures[joint_key("lambda_lo", i)] = lr.lo[i];
  }
  st.worst_label = "settling-time bound over B [s]";
  st.worst = sb.bound;
  std::ostringstream n;
  n.precision(4);
  n << "from anywhere in B: boundary layer within " << tr.maxCoeff() << " s, |e_i| <= " << vec_text(sb.band)
    << " within " << sb.bound << " s (continuous time; " << context << ")";
  st.notes.push_back(n.str());
  if (!std::isfinite(sb.bound)) {
    st.verdict = Verdict::Inconclusive;
    st.strength = Strength::Searched;
  }
  return st;
}

// The runs of certificate_registry()'s trajectory certificates (certify/certificate_runs.hpp).

namespace {

// The certificates are about a sliding mode controller with a boundary layer (sat, tanh): for CTC there is
// no sliding condition, for sign switching no layer to reach. Fail closed: INCONCLUSIVE, not run.
std::optional<Evidence> not_applicable(const Certificate& self, const proofs::ProofSystem& sys) {
  if (control::is_eq3_law(sys.controller.kind) && sys.controller.switching.kind != control::Switching::Sign)
    return std::nullopt;
  Evidence e = make(sys, self.id, self.equation, {PaperItem::Eq3, PaperItem::Eq7},
                    "needs a sliding mode controller with a boundary layer");
  e.worst = kNaN;
  e.notes.push_back("not applicable: needs kind afsmc or smc with sat or tanh switching; not attempted");
  return e;
}

// R.invariant where the region's |q̇| bound leaves no room for B at scale 1. Not a verdict on the controller:
// the region is too small to hold the set. Say what would hold it.
Evidence no_room_for_set(const Certificate& self, const proofs::ProofSystem& sys, double k_hi) {
  Evidence inv = make(sys, self.id, self.equation, {PaperItem::Eq3, PaperItem::Eq7},
                      "a forward-invariant box B containing the boundary layer");
  const Vec3<double> needed = error_rate_bound(sys.controller, scaled_set(sys.controller, 1.0));
  inv.worst_label = "largest scale of B that the region's |qdot| bound admits (B contains the layer from scale 1)";
  inv.worst = k_hi;
  inv.tolerance = 1.0;
  inv.notes.push_back("the region's |qdot| bound leaves no room for B at scale 1 (largest scale " +
                      std::to_string(k_hi) + "): widen region.qd_max to at least [" + std::to_string(needed[0]) + ", " +
                      std::to_string(needed[1]) + ", " + std::to_string(needed[2]) +
                      "] (the |e_dot| bound of B at scale 1) or narrow phi");
  return inv;
}

}  // namespace

std::vector<Evidence> run_reaching(const Certificate& self, CertifyContext& c) {
  if (std::optional<Evidence> e = not_applicable(self, c.sys)) return {*e};
  c.step("R.reaching");
  Evidence reach = make(c.sys, self.id, self.equation, {PaperItem::Eq3, PaperItem::Eq7},
                        "per joint, s_i sdot_i <= -eta_i |s_i| where |s_i| >= phi_i over the region, eta_i > 0 proven");
  Budget b = c.budget;
  b.certificate = self.id;
  const Rates region_rates = sliding_rates(reach, c.sys, c.config, region_box(c.sys.region), "eta", b);
  judge_rates(reach, region_rates, "over the region outside the layer");
  return {reach};
}

// Bisection on the scale of B between 1 (B ⊇ the layer) and the q̇ bound's limit. In a shared campaign each
// attempt decides the next: the walk stops at one with a run pending (certify/shared_run.hpp).
std::vector<Evidence> run_invariant(const Certificate& self, CertifyContext& c) {
  if (std::optional<Evidence> e = not_applicable(self, c.sys)) return {*e};
  c.step("R.invariant (scale search)");
  const double k_hi = largest_scale(c.sys.controller, c.sys.region);
  std::vector<std::string> tried;
  auto attempt = [&](double k) {
    const std::size_t mark = pending_runs(c.budget);
    const Evidence e = invariance_certificate(c.sys, c.config, scaled_set(c.sys.controller, k), c.runs, c.budget.ledger,
                                              c.budget.recorder, invariance_section(k));
    if (pending_runs(c.budget) > mark) throw PendingStep{};
    std::ostringstream n;
    n.precision(6);
    n << "scale " << k << ": " << to_string(e.verdict) << " (" << e.figures.at("boxes") << " boxes)";
    tried.push_back(n.str());
    c.step(n.str());
    return e;
  };
  if (!(k_hi >= 1.0)) return {no_room_for_set(self, c.sys, k_hi)};
  Evidence inv;
  try {
    inv = attempt(k_hi);
    if (!certified_pass(inv)) {
      Evidence lo = attempt(1.0);
      if (certified_pass(lo)) {
        double a = 1.0, z = k_hi;
        for (int s = 0; s < c.trajectory.bisection_steps; ++s) {
          const double m = 0.5 * (a + z);
          Evidence em = attempt(m);
          if (certified_pass(em)) {
            a = m;
            lo = std::move(em);
          } else {
            z = m;
          }
        }
        lo.notes.push_back("scale search: largest certified scale " + std::to_string(a) + "; not certified at " +
                           std::to_string(z));
      }
      inv = std::move(lo);
    }
  } catch (const PendingStep&) {
    return {};
  }
  inv.figures["largest_scale"] = k_hi;
  for (const std::string& t : tried) inv.notes.push_back("scale search: " + t);
  c.sets.set_certified = certified_pass(inv);
  if (c.sets.set_certified) c.sets.set = scaled_set(c.sys.controller, inv.figures.at("scale"));
  return {inv};
}

std::vector<Evidence> run_settling(const Certificate& self, CertifyContext& c) {
  if (std::optional<Evidence> e = not_applicable(self, c.sys)) return {*e};
  c.step("R.settling");
  if (!c.sets.set_certified) {
    Evidence st = settling_evidence(c.sys);
    st.notes.push_back("no certified set B (R.invariant): not attempted");
    return {st};
  }
  SettlingBound sb;
  const std::size_t mark = pending_runs(c.budget);
  Evidence st = settling_certificate(c.sys, c.config, c.sets.set,
                                     "the paper: settling under 0.5 s, from the Section 4 initial state far outside B",
                                     sb, c.runs, c.budget.ledger, c.budget.recorder);
  if (pending_runs(c.budget) > mark) return {st};  // R.sampled needs eta over B
  c.sets.settling = sb.inputs;
  c.sets.band = sb.band;
  c.sets.settling_bound = sb.bound;
  return {st};
}

// The same sliding condition under the controller's zero-order hold (certify/sampled_data.hpp).
std::vector<Evidence> run_sampled(const Certificate& self, CertifyContext& c) {
  if (std::optional<Evidence> e = not_applicable(self, c.sys)) return {*e};
  c.step("R.sampled");
  return {sampled_data_certificate(c.sys, c.config, c.sets, c.trajectory.sample_time, c.trajectory.continuous, c.runs,
                                   c.budget.ledger, c.budget.recorder)};
}

TrajectorySets certify_trajectory_sets(const proofs::ProofSystem& sys, const CertifyConfig& config,
                                       const Progress& progress, const TrajectoryOptions& options,
                                       const ProgressFn& boxes, proofs::SearchLedger* ledger, ProofRecorder* recorder) {
  const SearchedConstants none;
  CertifyContext c(sys, config, none, options, progress, boxes, ledger, recorder);
  c.sets.settling = unproven_settling(sys.controller);
  c.sets.settling_bound = kNaN;
  c.sets.evidence = run_certificates(c, CertificateFamily::Trajectory);
  return c.sets;
}

}  // namespace afsmc::certify
