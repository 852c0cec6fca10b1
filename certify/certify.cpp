#include "certify/certify.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "certify/budget.hpp"
#include "certify/certificate_registry.hpp"
#include "certify/certificate_runs.hpp"
#include "certify/composition.hpp"
#include "certify/evidence_names.hpp"
#include "certify/problems.hpp"
#include "certify/region_enclosure.hpp"
#include "certify/run_record.hpp"
#include "certify/shared_run.hpp"
#include "certify/sliding_rate.hpp"
#include "common/errors.hpp"
#include "common/rng.hpp"
#include "common/special_values.hpp"

namespace afsmc::certify {

namespace {

// Boxes of the direct problem a composed certificate evaluates to attain values and cross-check its bound.
constexpr std::size_t kCrossCheckBoxes = 512;

// The larger of two attained values (either is a lower bound of the supremum).
double lower_end(double searched, double attained) {
  if (std::isfinite(searched) && std::isfinite(attained)) return std::max(searched, attained);
  return std::isfinite(attained) ? attained : searched;
}

std::string domain_text(const proofs::ProofSystem& sys) {
  const SlidingDomain d = sliding_domain(sys);
  std::ostringstream o;
  o.precision(6);
  const bool layer = sys.controller.switching.kind != control::Switching::Sign && sys.region.outside_boundary_layer;
  o << (layer ? "outside the boundary layer: some |s_i| >= phi_i, phi = [" : "some |s_i| >= delta = [") << d.t[0]
    << ", " << d.t[1] << ", " << d.t[2] << "]";
  return o.str();
}

Evidence make(const proofs::ProofSystem& sys, std::string id, std::string equation, PaperItems paper_items,
              std::string claim, bool on_domain) {
  Evidence e = make_evidence(std::move(id), std::move(equation), std::move(paper_items), std::move(claim));
  e.strength = Strength::Searched;
  e.region = proofs::describe_region(sys.region) + "; plant " + model::to_string(sys.plant.variant());
  if (on_domain) e.region += "; " + domain_text(sys);
  return e;
}

void set_point(Evidence& e, const std::vector<double>& x, const std::string& prefix = "") {
  if (x.empty()) return;
  for (const auto& [name, v] : proofs::describe_point(x)) e.counterexample[prefix + name] = v;
}

// A sup bracket: [best attained (search or branch-and-bound), proven upper].
struct Bracket {
  double searched = kNaN, attained = kNaN, upper = kNaN;
  double best() const { return lower_end(searched, attained); }
};

void fill_bracket(Evidence& e, const Bracket& b, double tolerance, bool closed, const std::vector<double>& point) {
  const double best = b.best();
  const double width = relative_width(best, b.upper);
  e.figures["searched"] = b.searched;
  e.figures["attained"] = b.attained;
  e.figures["proven_upper"] = b.upper;
  e.figures["relative_width"] = width;
  e.worst_label = "proven upper bound of the supremum";
  e.worst = b.upper;
  e.tolerance = tolerance;
  set_point(e, point);
  std::ostringstream n;
  n.precision(8);
  n << "bracket [" << best << ", " << b.upper << "] (attained: search " << b.searched << ", branch-and-bound "
    << b.attained << "), relative width " << width;
  e.notes.push_back(n.str());
  const bool inverted = std::isfinite(best) && std::isfinite(b.upper) && best > b.upper;
  if (inverted) {
    e.verdict = Verdict::Inconclusive;
    e.notes.push_back("bracket inverted: an attained value exceeds the proven upper bound, so one of them is wrong");
  } else if (closed && std::isfinite(b.upper) && width <= tolerance) {
    e.verdict = Verdict::Pass;
    e.strength = Strength::Certified;
  } else {
    e.verdict = Verdict::Inconclusive;
    if (std::isfinite(b.upper))
      e.notes.push_back("the bound is proven but the bracket is wider than the tolerance " + std::to_string(tolerance));
  }
}

// A sup over several problems (β2 over the joints) as one bracket.
struct SupRun {
  Bracket bracket;
  bool closed = true;
  std::vector<double> point;
};
// The largest value of any part at a few seeded points of its box in its domain: a lower end of the max over
// the parts before any run, so that a part whose sup lies below another's is not refined to its own bracket
// (without a search, the first part would be).
double sampled_floor(const std::vector<Problem>& problems) {
  constexpr int kPoints = 32;
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < problems.size(); ++k) {
    Rng rng(derive_seed(0x5F100D, k));
    const Box& box = problems[k].box;
    std::vector<double> x(box.size());
    for (int n = 0; n < kPoints; ++n) {
      for (std::size_t j = 0; j < x.size(); ++j) x[j] = rng.uniform(box.lo[j], box.hi[j]);
      const PointValue v = problems[k].point(x);
      if (v.ok && v.in_domain && std::isfinite(v.value)) best = std::max(best, v.value);
    }
  }
  return best;
}

SupRun sup_of(Evidence& e, const std::vector<Problem>& problems, double tolerance, const Budget& b, double searched) {
  SupRun s;
  s.bracket.searched = searched;
  s.bracket.upper = -std::numeric_limits<double>::infinity();
  const double sampled = problems.size() > 1 && !std::isfinite(searched) ? sampled_floor(problems) : kNaN;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    // Each part prunes against the best value attained so far (search, sampled points or earlier parts): the
    // max over the parts needs no part refined below it.
    const double floor = lower_end(lower_end(searched, sampled), s.bracket.attained);
    const Result r = bracket_sup(problems[k], tolerance, with_role(b, problems[k].name),
                                 std::isfinite(floor) ? floor : -std::numeric_limits<double>::infinity());
    const std::string prefix = problems.size() > 1 ? problems[k].name + "." : "";
    record_run(e, r, prefix);
    if (problems.size() > 1) {
      e.figures[prefix + "attained"] = r.attained;
      e.figures[prefix + "proven_upper"] = r.upper;
    }
    s.closed = s.closed && r.outcome == Outcome::Certified;
    s.bracket.upper = std::max(s.bracket.upper, r.upper);
    if (std::isfinite(r.attained) && !(r.attained <= s.bracket.attained)) {
      s.bracket.attained = r.attained;
      s.point = r.best_point;
    }
  }
  return s;
}

Evidence lambda_min_certificate(const Certificate& self, const proofs::ProofSystem& sys, const CertifyConfig& c,
                                double searched, const Budget& b) {
  Evidence e =
      make(sys, self.id, self.equation, {PaperItem::Eq5},
           "M(q) positive definite over the region: proven lower bound of min lambda_min((M + M^T)/2) > 0", false);
  const Problem p = mass_lambda_min_problem(sys);
  const Result r = bracket_sup(p, c.constant_tolerance, with_role(b, "bracket"));  // sup of −λ_min
  record_run(e, r, "");
  const double lower = -r.upper, attained = -r.attained;
  e.figures["proven_lower"] = lower;
  e.figures["attained"] = attained;
  e.figures["searched"] = searched;
  const double best = std::isfinite(searched) ? std::min(searched, attained) : attained;
  e.figures["relative_width"] = relative_width(-best, -lower);
  e.worst_label = "proven lower bound of min lambda_min((M + M^T)/2)";
  e.worst = lower;
  e.tolerance = 0.0;
  std::ostringstream n;
  n.precision(8);
  n << "bracket of m_min: [" << lower << ", " << best << "] (attained: search " << searched << ", branch-and-bound "
    << attained << ")";
  e.notes.push_back(n.str());
  if (std::isfinite(lower) && lower > 0) {
    e.verdict = Verdict::Pass;
    e.strength = Strength::Certified;
    return e;
  }
  if (r.pending) return e;  // the next run depends on this one
  if (std::isfinite(best) && best <= 0) {
    // Not positive definite somewhere: look for a box where that is proven.
    const Result v = prove_below(p, 0.0, with_role(b, "violation"));
    record_run(e, v, "violation.");
    e.verdict = Verdict::Fail;
    e.worst_label = "lambda_min((M + M^T)/2) at the counterexample";
    e.worst = -v.attained;
    set_point(e, v.counterexample.empty() ? r.best_point : v.counterexample);
    if (v.violation_box) {
      e.strength = Strength::Certified;
      e.counterexample["violation_box_lo"] = v.violation_box->lo;
      e.counterexample["violation_box_hi"] = v.violation_box->hi;
      e.notes.push_back("certified violation: lambda_min <= 0 on the whole box violation_box_lo..hi");
    }
    return e;
  }
  e.verdict = Verdict::Inconclusive;
  return e;
}

Evidence constant_certificate(const proofs::ProofSystem& sys, std::string id, std::string equation,
                              PaperItems paper_items, std::string claim, const std::vector<Problem>& problems,
                              double tolerance, const Budget& b, double searched, bool on_domain, double& proven,
                              double& attained) {
  Evidence e = make(sys, std::move(id), std::move(equation), std::move(paper_items), std::move(claim), on_domain);
  const SupRun s = sup_of(e, problems, tolerance, b, searched);
  fill_bracket(e, s.bracket, tolerance, s.closed, s.point);
  proven = s.bracket.upper;
  attained = s.bracket.attained;
  return e;
}

Evidence condition_certificate(const proofs::ProofSystem& sys, std::string id, std::string equation,
                               PaperItems paper_items, std::string claim, const Problem& p, const Budget& b) {
  Evidence e = make(sys, std::move(id), std::move(equation), std::move(paper_items), std::move(claim), true);
  const Result r = prove_below(p, 0.0, with_role(b, "condition"));
  record_run(e, r, "");
  e.figures["proven_upper"] = r.upper;
  e.figures["attained"] = r.attained;
  e.figures["proven_fraction"] = r.proven_fraction;
  e.tolerance = 0.0;
  e.worst_label = "proven upper bound of sup " + p.name;
  e.worst = r.upper;
  std::ostringstream n;
  n.precision(8);
  switch (r.outcome) {
    case Outcome::Certified:
      e.verdict = Verdict::Pass;
      e.strength = Strength::Certified;
      n << "certified: sup " << p.name << " <= " << r.upper << " < 0 over the region (every box closed; largest value "
        << "attained " << r.attained << ")";
      set_point(e, r.best_point);
      break;
    case Outcome::ViolationBox:
    case Outcome::Counterexample:
      e.verdict = Verdict::Fail;
      e.worst_label = p.name + " at the counterexample (double)";
      e.worst = r.attained;
      set_point(e, r.counterexample);
      if (r.violation_box) {
        e.strength = Strength::Certified;
        e.counterexample["violation_box_lo"] = r.violation_box->lo;
        e.counterexample["violation_box_hi"] = r.violation_box->hi;
        n << "certified violation: " << p.name << " >= 0 on the whole box violation_box_lo..hi";
      } else {
        n << "counterexample: " << p.name << " = " << r.attained << " >= 0 at a point (double)";
      }
      break;
    case Outcome::Inconclusive:
      e.verdict = Verdict::Inconclusive;
      n << "not closed: " << 100.0 * r.proven_fraction << " % of the box volume proven; proven sup " << p.name
        << " <= " << r.upper << ", largest value attained " << r.attained;
      set_point(e, r.best_point);
      break;
  }
  e.notes.push_back(n.str());
  return e;
}

}  // namespace

SearchedConstants searched_constants(const std::vector<Evidence>& searched) {
  SearchedConstants s;
  auto figure = [](const Evidence& e, const std::string& name) {
    const auto it = e.figures.find(name);
    return it == e.figures.end() ? kNaN : it->second;
  };
  for (const Evidence& e : searched) {
    if (e.id == "O5.positive_definite") {
      s.m_min = figure(e, "m_min");
      s.mu = figure(e, "sup_norm_M");
    } else if (e.id == "O9.bound") {
      s.beta1 = figure(e, "beta1");
      s.beta2 = figure(e, "beta2");
      if (!std::isfinite(s.mu)) s.mu = figure(e, "mu");
    } else if (e.id == "O10.decrease" && e.verdict == Verdict::Fail) {
      if (std::optional<std::vector<double>> x = proofs::point_of_description(e.counterexample)) s.decrease_point = *x;
    }
  }
  return s;
}

bool region_has_force(const proofs::ProofSystem& sys) {
  return !(sys.region.fext_max.cwiseAbs().maxCoeff() == 0.0 && plant_is_nominal(sys));
}

namespace {

const char* kBoundClaim =
    "dV/dt <= -sum K_i s_i sw(s_i) + beta2 mu ||s|| ||e|| + 1/2 beta1 ||s||^2 over the domain, "
    "with the proven constants";
const char* kAdequacyClaim =
    "sum K_i s_i sw(s_i) > beta2 mu ||s|| ||e|| + 1/2 beta1 ||s||^2 over the domain, with the "
    "proven constants";

const char* kRobustBoundClaim =
    "dV/dt <= -sum K_i s_i sw(s_i) + beta2 mu ||s|| ||e|| + 1/2 beta1 ||s||^2 + sum F_i |s_i| over the domain (9'), "
    "with the proven constants and F_i >= sup |f_ext,i + w_i|";
const char* kRobustAdequacyClaim =
    "sum K_i s_i sw(s_i) > beta2 mu ||s|| ||e|| + 1/2 beta1 ||s||^2 + sum F_i |s_i| over the domain (10'), with the "
    "proven constants and F";

// A condition certified on constants that are not: no stronger than its premises (INCONCLUSIVE, searched).
Evidence resting_on(Evidence e, const std::vector<std::string>& weak) {
  if (weak.empty() || !(e.verdict == Verdict::Pass && e.strength == Strength::Certified)) return e;
  std::string ids;
  for (const std::string& id : weak) ids.append(ids.empty() ? "" : ", ").append(id);
  e.verdict = Verdict::Inconclusive;
  e.strength = Strength::Searched;
  e.notes.push_back("not certified: it rests on the proven constants of " + ids +
                    ", which are not certified themselves (an inverted or open bracket)");
  return e;
}
Evidence resting_on(Evidence e, const ProvenConstants& k) { return resting_on(std::move(e), k.uncertified()); }

Evidence with_constants(Evidence e, const proofs::Constants& k, double slack) {
  e.figures["beta1"] = k.beta1;
  e.figures["beta2"] = k.beta2;
  e.figures["mu"] = k.mu;
  e.figures["constant_slack"] = slack;
  e.notes.push_back("constants: the proven upper bounds of C.O5.mu, C.O9.beta1, C.O9.beta2, x (1 + " +
                    std::to_string(slack) + ")");
  return e;
}

Evidence without_constants(
    const proofs::ProofSystem& sys, std::string id, std::string eq, PaperItems paper_items, std::string claim,
    const char* why = "no proven constants (a bracket has no finite upper bound): not attempted") {
  Evidence e = make(sys, std::move(id), std::move(eq), std::move(paper_items), std::move(claim), true);
  e.verdict = Verdict::Inconclusive;
  e.worst = kNaN;
  e.notes.push_back(why);
  return e;
}

ProvenForce prove_force(const proofs::ProofSystem& sys, const CertifyConfig& c, const Budget& b) {
  ProvenForce f;
  Evidence e = make(sys, "C.O9.force", "eq. (9')", {PaperItem::Eq9},
                    "F_i = sup |f_ext,i + w_i| over the region (the disturbance and the plant's mismatch force "
                    "w = dM (qdd_des + a) + dh + dG), bracketed per joint",
                    false);
  Bracket all;
  all.upper = -std::numeric_limits<double>::infinity();
  bool closed = true, within = true;
  double widest = 0.0;
  std::vector<double> point;
  for (int i = 0; i < 3; ++i) {
    const SupRun r =
        sup_of(e, {force_problem(sys, i, 1.0), force_problem(sys, i, -1.0)}, c.constant_tolerance, b, kNaN);
    f.proven[i] = r.bracket.upper;
    f.attained[i] = r.bracket.best();
    const double width = relative_width(f.attained[i], f.proven[i]);
    e.figures[joint_key("proven_upper", i)] = f.proven[i];
    e.figures[joint_key("attained", i)] = f.attained[i];
    e.figures[joint_key("relative_width", i)] = width;
    closed = closed && r.closed;
    within = within && width <= c.constant_tolerance;
    widest = std::isnan(width) ? width : std::max(widest, width);
    all.upper = std::max(all.upper, r.bracket.upper);
    if (std::isfinite(r.bracket.attained) && !(r.bracket.attained <= all.attained)) {
      all.attained = r.bracket.attained;
      point = r.point;
    }
  }
  fill_bracket(e, all, c.constant_tolerance, closed && within, point);
  e.figures["relative_width"] = widest;  // the joints' widest (the one the tolerance judged)
  const double scale = 1.0 + c.constant_slack;
  for (int i = 0; i < 3; ++i) f.used[i] = std::isfinite(f.proven[i]) ? scale * std::max(0.0, f.proven[i]) : kNaN;
  e.notes.push_back("F (proven, per joint) = " + vec_text(f.proven) + ", attained " + vec_text(f.attained) +
                    "; (9') and (10') use F x (1 + " + std::to_string(c.constant_slack) + ") = " + vec_text(f.used));
  f.evidence = std::move(e);
  return f;
}

Evidence with_force(Evidence e, const Vec3<double>& F) {
  for (int i = 0; i < 3; ++i) e.figures[joint_key("force", i)] = F[i];
  e.notes.push_back("force bound F = " + vec_text(F) + ": the proven ends of C.O9.force x (1 + constant_slack)");
  return e;
}

// A certificate by composition (certify/composition.hpp): the proven sup `upper` comes from other
// certificates; a short branch-and-bound of the direct problem only attains values and cross-checks it (a
// point of D at or above `upper` contradicts the composition: then nothing is certified).
Evidence composed_certificate(const proofs::ProofSystem& sys, std::string id, std::string eq, PaperItems paper_items,
                              std::string claim, const Problem& direct, double upper, const Budget& b,
                              std::vector<std::string> notes) {
  Evidence e = make(sys, std::move(id), std::move(eq), std::move(paper_items), std::move(claim), true);
  Budget check = with_role(b, "cross_check");  // attains values only: not part of the proof
  check.max_boxes = std::min(b.max_boxes, kCrossCheckBoxes);
  const Result r = prove_below(direct, upper, check);
  e.samples += r.boxes;
  e.figures["composition"] = 1.0;
  e.figures["proven_upper"] = upper;
  e.figures["attained"] = r.attained;
  e.figures["cross_check.boxes"] = static_cast<double>(r.boxes);
  e.tolerance = 0.0;
  e.worst_label = "proven upper bound of sup " + direct.name + " (by composition)";
  e.worst = upper;
  e.notes = std::move(notes);
  std::ostringstream n;
  n.precision(8);
  const bool contradicted = r.outcome == Outcome::Counterexample || r.outcome == Outcome::ViolationBox;
  e.solver_status.push_back(
      "cross-check branch-and-bound of the direct problem: " + std::to_string(r.boxes) + " boxes, " +
      (contradicted ? "a point at or above the composed bound" : "no point at or above the composed bound"));
  if (contradicted) {
    e.verdict = Verdict::Inconclusive;
    e.worst_label = direct.name + " at the contradicting point (double)";
    e.worst = r.attained;
    set_point(e, r.counterexample);
    n << "composition contradicted: " << direct.name << " = " << r.attained << " >= the composed bound " << upper
      << " at a point of the domain, so a premise does not hold as the code evaluates it; not certified";
  } else {
    e.verdict = Verdict::Pass;
    e.strength = Strength::Certified;
    e.figures["proven_fraction"] = 1.0;
    set_point(e, r.best_point);
    n << "certified by composition: sup " << direct.name << " <= " << upper << " over the region's domain (largest "
      << "value attained by the cross-check " << r.attained << ")";
  }
  e.notes.push_back(n.str());
  return e;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s.append(s.empty() ? "" : "; ").append(x);
  return s;
}

// The paper's (9) and (10), or (9′) and (10′) with the force bound F (proofs/paper_terms.hpp).
struct ArgumentForm {
  bool robust = false;
  Vec3<double> force = Vec3<double>::Zero(), force_attained = Vec3<double>::Zero();  // robust only
  std::string bound_id() const { return robust ? "C.O9.bound.robust" : "C.O9.bound"; }
  std::string adequacy_id() const { return robust ? "C.O10.adequacy.robust" : "C.O10.adequacy"; }
  const char* bound_claim() const { return robust ? kRobustBoundClaim : kBoundClaim; }
  const char* adequacy_claim() const { return robust ? kRobustAdequacyClaim : kAdequacyClaim; }
  std::string eq9() const { return robust ? "eq. (9')" : "eq. (9)"; }
  std::string eq10() const { return robust ? "eq. (10')" : "eq. (10)"; }
  std::string eq_name10() const { return robust ? "(10')" : "(10)"; }
  Problem bound_problem(const proofs::ProofSystem& sys, const proofs::Constants& k) const {
    return robust ? robust_bound_problem(sys, k, force) : certify::bound_problem(sys, k);
  }
  Problem adequacy_problem(const proofs::ProofSystem& sys, const proofs::Constants& k, const Vec3<double>& F) const {
    return robust ? robust_adequacy_problem(sys, k, F) : certify::adequacy_problem(sys, k);
  }
  Problem reduced_problem(const proofs::ProofSystem& sys, const proofs::Constants& k, const SurfaceHull& h) const {
    return robust ? robust_adequacy_reduced_problem(sys, k, force, h) : adequacy_reduced_problem(sys, k, h);
  }
  Evidence annotated(Evidence e, const proofs::Constants& k, double slack) const {
    e = with_constants(std::move(e), k, slack);
    return robust ? with_force(std::move(e), force) : e;
  }
};

// (9) or (9′): by composition of the constants where its premises hold, else by branch-and-bound of
// V̇ − RHS(9) (or of V̇ − RHS(9′)).
Evidence bound_certificate(const proofs::ProofSystem& sys, const CertifyConfig& c, const ProvenConstants& k,
                           const ArgumentForm& form, const Budget& b) {
  if (!k.ok()) return without_constants(sys, form.bound_id(), form.eq9(), {PaperItem::Eq9}, form.bound_claim());
  const Problem direct = form.bound_problem(sys, k.upper);
  const std::vector<std::string> unmet = bound_premises_unmet(sys, k.upper, k.proven, form.robust);
  if (unmet.empty()) {
    const double upper = composed_bound_upper(sys, k.upper, k.proven);
    const std::string note =
        form.robust
            ? "composition: V-dot - RHS(9') = s^T M (lambdadot o e) + s^T f - sum F_i |s_i| + 1/2 s^T Mdot s - "
              "RHS(10) (the structured closed loop: plant = nominal up to m1, m2, m3, Iz, M symmetric, the derived "
              "law; f = f_ext + w, |f_i| <= F_i by C.O9.force), bounded by Cauchy-Schwarz with the proven ends of "
              "C.O5.mu, C.O9.beta1, C.O9.beta2: <= 1/2 (beta1_proven - beta1) t_min^2 on D"
            : "composition: V-dot - RHS(9) = s^T M (lambdadot o e) + 1/2 s^T Mdot s - RHS(10) (the "
              "structured closed loop: plant = nominal, M symmetric, the derived law, no f_ext), bounded "
              "by Cauchy-Schwarz with the proven ends of C.O5.mu, C.O9.beta1, C.O9.beta2: <= 1/2 "
              "(beta1_proven - beta1) t_min^2 on D";
    return form.annotated(composed_certificate(sys, form.bound_id(), form.eq9(), {PaperItem::Eq9}, form.bound_claim(),
                                               direct, upper, b, {note}),
                          k.upper, c.constant_slack);
  }
  Evidence e = form.annotated(
      condition_certificate(sys, form.bound_id(), form.eq9(), {PaperItem::Eq9}, form.bound_claim(), direct, b), k.upper,
      c.constant_slack);
  e.figures["composition"] = 0.0;
  e.notes.insert(e.notes.begin(), "composition from the constants not applicable: " + joined(unmet));
  return e;
}

// (10) decrease: from (9) and adequacy when both are certified with the same constants, or from (9′) and
// (10′), else by branch-and-bound of V̇.
Evidence decrease_certificate(const proofs::ProofSystem& sys, const ConditionPair& paper,
                              const std::optional<ConditionPair>& robust, const Budget& b,
                              const std::vector<double>& searched_point) {
  const char* claim = "dV/dt < 0 over the domain";
  const Problem direct = decrease_problem(sys);
  std::string why = paper.why("C.O9.bound and C.O10.adequacy were not run (no proven constants)");
  if (why.empty()) {
    const double upper = composed_decrease_upper(paper.bound->worst, paper.adequacy->worst);
    if (upper < 0)
      return composed_certificate(sys, "C.O10.decrease", "eq. (10)", {PaperItem::Eq10}, claim, direct, upper, b,
                                  {"composition: dV/dt = (dV/dt - RHS(9)) + (RHS(10) - LHS(10)) on D, so sup dV/dt <= "
                                   "sup of C.O9.bound + sup of C.O10.adequacy (both certified, same constants)"});
    why = "the sum of the proven sups of C.O9.bound and C.O10.adequacy is not < 0";
  }
  if (robust) {
    std::string robust_why = robust->why("C.O9.bound.robust and C.O10.adequacy.robust were not run");
    if (robust_why.empty()) {
      const double upper = composed_decrease_upper(robust->bound->worst, robust->adequacy->worst);
      if (upper < 0) {
        Evidence e = composed_certificate(
            sys, "C.O10.decrease", "eq. (10)", {PaperItem::Eq10}, claim, direct, upper, b,
            {"composition from (9) and (10) not applicable: " + why,
             "composition: dV/dt = (dV/dt - RHS(9')) + (RHS(10') - LHS(10')) on D (RHS(9') = -(LHS(10') - RHS(10')), "
             "the same F), so sup dV/dt <= sup of C.O9.bound.robust + sup of C.O10.adequacy.robust (both certified, "
             "same constants and F)"});
        e.figures["composition.robust"] = 1.0;
        return e;
      }
      robust_why = "the sum of the proven sups of C.O9.bound.robust and C.O10.adequacy.robust is not < 0";
    }
    why += "; from (9') and (10'): " + robust_why;
  }
  Evidence e = condition_certificate(sys, "C.O10.decrease", "eq. (10)", {PaperItem::Eq10}, claim, direct, b);
  e.figures["composition"] = 0.0;
  e.notes.insert(e.notes.begin(), "composition from (9) and (10) not applicable: " + why);
  if (e.verdict == Verdict::Inconclusive && !searched_point.empty() && direct.point) {
    // The branch-and-bound did not close, the search found dV/dt >= 0: the same problem at that point decides.
    const PointValue v = direct.point(searched_point);
    if (v.ok && v.in_domain && v.value >= 0.0) {
      e.verdict = Verdict::Fail;
      e.strength = Strength::Searched;
      e.worst_label = direct.name + " at the searched counterexample of O10.decrease (double)";
      e.worst = v.value;
      set_point(e, searched_point);
      std::ostringstream n;
      n.precision(8);
      n << "counterexample: " << direct.name << " = " << v.value
        << " >= 0 at O10.decrease's searched point, re-evaluated on this problem (double)";
      e.notes.push_back(n.str());
    }
  }
  return e;
}

// (10) or (10′) by its relaxation in s (certify/problems_reduced.cpp): certified when the 3-variable problem
// closes. Its values are at points of the hull of s, not necessarily reached by the region, so only a
// certificate counts; anything else leaves the decision to the 22-variable problem.
std::optional<Evidence> reduced_adequacy(const proofs::ProofSystem& sys, const CertifyConfig& c,
                                         const ProvenConstants& k, const ArgumentForm& form, const Budget& b,
                                         std::vector<std::string>& notes) {
  const std::size_t mark = pending_runs(b);
  const SurfaceHull hull = surface_hull(sys, b);
  if (pending_runs(b) > mark) return std::nullopt;  // the next run is over the hull
  if (!hull.ok) {
    notes.push_back("relaxation in s: no finite hull of s, not attempted");
    return std::nullopt;
  }
  const Result r = prove_below(form.reduced_problem(sys, k.upper, hull), 0.0, with_role(b, "relaxation"));
  std::ostringstream n;
  n.precision(8);
  n << "relaxation in s (" << hull.boxes << " boxes for the hull of s, " << r.boxes << " for " << form.eq_name10()
    << " at max ||e||): " << to_string(r.outcome) << ", proven sup <= " << r.upper;
  notes.push_back(n.str());
  if (r.outcome != Outcome::Certified) return std::nullopt;
  Evidence e = make(sys, form.adequacy_id(), form.eq10(), {PaperItem::Eq10}, form.adequacy_claim(), true);
  record_run(e, r, "");
  e.samples += hull.boxes;
  e.figures["proven_upper"] = r.upper;
  e.figures["proven_fraction"] = 1.0;
  e.figures["relaxation"] = 1.0;
  e.figures["relaxation.attained"] = r.attained;  // at a point of the hull, maybe not of the region
  for (int i = 0; i < 3; ++i) {
    e.figures["s_hull_lo_" + std::to_string(i + 1)] = hull.s[i].lower();
    e.figures["s_hull_hi_" + std::to_string(i + 1)] = hull.s[i].upper();
  }
  e.tolerance = 0.0;
  e.worst_label = "proven upper bound of sup RHS" + std::string(form.robust ? "(10') - LHS(10')" : "(10) - LHS(10)") +
                  " (relaxation in s, ||e|| at its maximum)";
  e.worst = r.upper;
  e.verdict = Verdict::Pass;
  e.strength = Strength::Certified;
  e.notes = notes;
  e.notes.push_back(std::string("certified by the relaxation: RHS") +
                    (form.robust ? "(10') - LHS(10')" : "(10) - LHS(10)") +
                    " depends on the region only through s and ||e||, is non-decreasing in ||e||, and is < 0 for "
                    "every s in the proven hull of s with some |s_i| >= t_i at the largest ||e|| of the region");
  return form.annotated(e, k.upper, c.constant_slack);
}

Evidence adequacy_certificate(const proofs::ProofSystem& sys, const CertifyConfig& c, const ProvenConstants& k,
                              const ArgumentForm& form, const Budget& b) {
  const std::string id = form.adequacy_id(), eq = form.eq10();
  if (!k.ok()) return without_constants(sys, id, eq, {PaperItem::Eq10}, form.adequacy_claim());
  std::vector<std::string> relaxation_notes;
  const std::size_t mark = pending_runs(b);
  if (std::optional<Evidence> r = reduced_adequacy(sys, c, k, form, b, relaxation_notes)) return *r;
  if (pending_runs(b) > mark) return without_constants(sys, id, eq, {PaperItem::Eq10}, form.adequacy_claim());
  Evidence e = form.annotated(condition_certificate(sys, id, eq, {PaperItem::Eq10}, form.adequacy_claim(),
                                                    form.adequacy_problem(sys, k.upper, form.force), b),
                              k.upper, c.constant_slack);
  e.notes.insert(e.notes.begin(), relaxation_notes.begin(), relaxation_notes.end());
  e.figures["relaxation"] = 0.0;
  if (e.verdict != Verdict::Fail) return e;
  // A violation with the upper ends of the brackets is one of (10) with the true suprema only if it persists
  // with the lower ends (attained values), which make RHS(10) smaller (and F's, RHS(10′)).
  const proofs::Constants& lo = k.attained;
  e.figures["attained_constants.beta1"] = lo.beta1;
  e.figures["attained_constants.beta2"] = lo.beta2;
  e.figures["attained_constants.mu"] = lo.mu;
  const bool finite =
      std::isfinite(lo.beta1) && std::isfinite(lo.beta2) && std::isfinite(lo.mu) && form.force_attained.allFinite();
  const Evidence at_lo = finite ? condition_certificate(sys, id, eq, {PaperItem::Eq10}, form.adequacy_claim(),
                                                        form.adequacy_problem(sys, lo, form.force_attained), b)
                                : Evidence{};
  if (finite && at_lo.verdict == Verdict::Fail) {
    e.notes.push_back("the violation persists with the attained constants (lower ends of the brackets), so " +
                      form.eq_name10() + " fails with the true suprema too: " + at_lo.notes.back());
    e.strength = weakest(e.strength, at_lo.strength);
  } else {
    e.verdict = Verdict::Inconclusive;
    e.strength = Strength::Searched;
    e.notes.push_back(form.eq_name10() +
                      " fails with the proven upper constants but not (as far as shown) with the attained ones: "
                      "the brackets are too wide to decide");
  }
  return e;
}

}  // namespace

// The runs of certificate_registry()'s stability certificates (certify/certificate_runs.hpp).

std::vector<Evidence> run_lambda_min(const Certificate& self, CertifyContext& c) {
  c.step("lambda_min(M)");
  return {lambda_min_certificate(self, c.sys, c.config, c.searched.m_min, recording(c.budget, self.id))};
}

namespace {

// A constant's bracket into the context: proven, used (× (1 + constant_slack)) and attained.
Evidence constant_into(CertifyContext& c, double proofs::Constants::*member, Evidence e, double proven, double attained,
                       double searched) {
  c.constants.proven.*member = proven;
  c.constants.upper.*member = (1.0 + c.config.constant_slack) * proven;
  c.constants.attained.*member = lower_end(searched, attained);
  c.constants.evidence.push_back(e);
  return e;
}

}  // namespace

std::vector<Evidence> run_mu(const Certificate& self, CertifyContext& c) {
  c.step("mu = sup ||M||");
  double proven = kNaN, attained = kNaN;
  Evidence e = constant_certificate(c.sys, self.id, self.equation, {PaperItem::Eq5, PaperItem::Eq9},
                                    "mu = sup ||M||_2 over the region, bracketed", {mass_norm_problem(c.sys)},
                                    c.config.constant_tolerance, recording(c.budget, self.id), c.searched.mu, false,
                                    proven, attained);
  return {constant_into(c, &proofs::Constants::mu, std::move(e), proven, attained, c.searched.mu)};
}

std::vector<Evidence> run_beta1(const Certificate& self, CertifyContext& c) {
  c.step("beta1 = sup ||Mdot||");
  double proven = kNaN, attained = kNaN;
  Evidence e = constant_certificate(c.sys, self.id, self.equation, {PaperItem::Eq9},
                                    "beta1 = sup ||Mdot||_2 over the region, bracketed",
                                    {mass_rate_norm_problem(c.sys)}, c.config.constant_tolerance,
                                    recording(c.budget, self.id), c.searched.beta1, false, proven, attained);
  return {constant_into(c, &proofs::Constants::beta1, std::move(e), proven, attained, c.searched.beta1)};
}

std::vector<Evidence> run_beta2(const Certificate& self, CertifyContext& c) {
  c.step("beta2 = sup ||lambdadot||");
  std::vector<Problem> rates;
  for (int i = 0; i < 3; ++i) rates.push_back(lambda_rate_problem(c.sys, i));
  double proven = kNaN, attained = kNaN;
  Evidence e = constant_certificate(c.sys, self.id, self.equation, {PaperItem::Eq9},
                                    "beta2 = sup ||lambdadot||_2 = max_i sup |lambdadot_i| over the domain, bracketed",
                                    rates, c.config.beta2_tolerance, recording(c.budget, self.id), c.searched.beta2,
                                    true, proven, attained);
  return {constant_into(c, &proofs::Constants::beta2, std::move(e), proven, attained, c.searched.beta2)};
}

std::vector<Evidence> run_bound(const Certificate& self, CertifyContext& c) {
  c.step("O9.bound");
  c.paper.bound = resting_on(
      bound_certificate(c.sys, c.config, c.constants, ArgumentForm{}, recording(c.budget, self.id)), c.constants);
  return {*c.paper.bound};
}

std::vector<Evidence> run_adequacy(const Certificate& self, CertifyContext& c) {
  c.step("O10.adequacy");
  c.paper.adequacy = resting_on(
      adequacy_certificate(c.sys, c.config, c.constants, ArgumentForm{}, recording(c.budget, self.id)), c.constants);
  return {*c.paper.adequacy};
}

std::vector<Evidence> run_force(const Certificate& self, CertifyContext& c) {
  c.step("F = sup |f_ext + w|");
  c.force = prove_force(c.sys, c.config, recording(c.budget, self.id));
  return {c.force->evidence};
}

namespace {

// (9′) and (10′) with the proven force bound, or why not attempted.
ArgumentForm robust_form(const CertifyContext& c) {
  ArgumentForm form;
  form.robust = true;
  if (c.force && c.force->ok()) {
    form.force = c.force->used;
    form.force_attained = c.force->attained;
  }
  return form;
}

std::vector<std::string> robust_premises_uncertified(const CertifyContext& c) {
  std::vector<std::string> weak = c.constants.uncertified();
  for (const std::string& id : c.force->uncertified()) weak.push_back(id);
  return weak;
}

const char* kNoForce = "no proven force bound F (C.O9.force has no finite upper end): not attempted";

}  // namespace

std::vector<Evidence> run_bound_robust(const Certificate& self, CertifyContext& c) {
  const ArgumentForm form = robust_form(c);
  if (!(c.force && c.force->ok()))
    return {without_constants(c.sys, self.id, self.equation, {PaperItem::Eq9}, form.bound_claim(), kNoForce)};
  c.step("O9.bound (9')");
  c.corrected.bound = resting_on(bound_certificate(c.sys, c.config, c.constants, form, recording(c.budget, self.id)),
                                 robust_premises_uncertified(c));
  return {*c.corrected.bound};
}

std::vector<Evidence> run_adequacy_robust(const Certificate& self, CertifyContext& c) {
  const ArgumentForm form = robust_form(c);
  if (!(c.force && c.force->ok()))
    return {without_constants(c.sys, self.id, self.equation, {PaperItem::Eq10}, form.adequacy_claim(), kNoForce)};
  c.step("O10.adequacy (10')");
  c.corrected.adequacy =
      resting_on(adequacy_certificate(c.sys, c.config, c.constants, form, recording(c.budget, self.id)),
                 robust_premises_uncertified(c));
  return {*c.corrected.adequacy};
}

std::vector<Evidence> run_decrease(const Certificate& self, CertifyContext& c) {
  c.step("O10.decrease");
  std::optional<ConditionPair> corrected;
  if (c.force && c.force->ok()) corrected = c.corrected;
  return {decrease_certificate(c.sys, c.paper, corrected, recording(c.budget, self.id), c.searched.decrease_point)};
}

std::vector<Evidence> run_own_decrease(const Certificate& self, CertifyContext& c) {
  // A registered law's own argument (proofs/own_argument.cpp): V̇ < 0 by branch-and-bound of the loop's V̇.
  c.step("OA.decrease");
  return {condition_certificate(c.sys, self.id, self.equation, {}, "dV/dt < 0 over the domain",
                                own_decrease_problem(c.sys), recording(c.budget, self.id))};
}

std::vector<Evidence> certify_obligations(const proofs::ProofSystem& sys, const CertifyConfig& config,
                                          const SearchedConstants& searched, const Progress& progress,
                                          const std::vector<std::string>& only, const ProgressFn& boxes,
                                          proofs::SearchLedger* ledger, ProofRecorder* recorder) {
  const TrajectoryOptions no_trajectory;
  CertifyContext c(sys, config, searched, no_trajectory, progress, boxes, ledger, recorder);
  return run_certificates(c, CertificateFamily::Stability, only);
}
}  // namespace afsmc::certify
