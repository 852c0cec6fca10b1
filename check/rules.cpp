#include "check/rules.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include "check/centred.hpp"
#include "check/definitions.hpp"
#include "check/loop.hpp"
#include "common/dual.hpp"
#include "common/errors.hpp"
#include "common/fnv1a.hpp"
#include "common/special_values.hpp"
#include "proofs/region_point.hpp"
#include "study/load.hpp"

namespace afsmc::check {

namespace {

using certify::Box;
using certify::RunLog;
using nlohmann::json;

std::string num(double x) {
  std::ostringstream o;
  o.precision(17);
  o << x;
  return o.str();
}

double figure(const json& evidence, const std::string& key) {
  const auto f = evidence.find("figures");
  if (f == evidence.end() || !f->is_object()) return kNaN;
  const auto it = f->find(key);
  if (it == f->end()) return kNaN;
  if (it->is_number()) return it->get<double>();
  if (it->is_string()) {
    const std::string s = it->get<std::string>();
    if (s == "inf") return kInf;
    if (s == "-inf") return -kInf;
  }
  return kNaN;
}

std::string text_of(const json& evidence, const char* key) {
  const auto it = evidence.find(key);
  return it != evidence.end() && it->is_string() ? it->get<std::string>() : "";
}

std::string joint_key(const std::string& stem, int i) { return stem + ".joint" + std::to_string(i + 1); }

Box region_box(const proofs::Region& r) {
  Box b;
  proofs::region_bounds(r, b.lo, b.hi);
  return b;
}

// What every rule needs: the study of the file, its system, where to put findings.
struct Context {
  const certify::CertificateFile& file;
  study::Study study;
  proofs::ProofSystem sys;
  const std::map<std::string, Established>& inputs;
  const CheckOptions& options;
  CertificateCheck& out;

  void problem(const std::string& p) {
    if (std::find(out.problems.begin(), out.problems.end(), p) == out.problems.end()) out.problems.push_back(p);
  }
  void note(const std::string& n) { out.notes.push_back(n); }
  bool claims_certified_pass() const {
    return text_of(file.evidence, "verdict") == "PASS" && text_of(file.evidence, "strength") == "certified";
  }
  double claimed(const std::string& key) const { return figure(file.evidence, key); }

  // The input certificate `id`'s re-derived figure, or NaN with a problem when it did not hold.
  double input(const std::string& id, const std::string& key) {
    const auto it = inputs.find(id);
    if (it == inputs.end() || !it->second.holds) {
      problem("rests on " + id + ", which was not re-checked to hold (its proof log is missing or fails)");
      return kNaN;
    }
    if (it->second.study_hash != file.config_hash) {
      problem("rests on " + id + ", whose proof log is of another study (config hash " + it->second.study_hash +
              ", this file's " + file.config_hash + ")");
      return kNaN;
    }
    const auto f = it->second.figures.find(key);
    return f == it->second.figures.end() ? kNaN : f->second;
  }

  // The run of `kind` whose parameters start with `params` (exactly); null with a problem when there is none.
  const RunLog* run_of(const std::string& kind, const std::vector<double>& params, const std::string& what) {
    for (const RunLog& r : file.runs) {
      if (r.definition.kind != kind || r.role == "cross_check" || r.role == "violation") continue;
      if (r.definition.params.size() < params.size()) continue;
      if (std::equal(params.begin(), params.end(), r.definition.params.begin())) return &r;
    }
    problem("no run for " + what + " (kind " + kind + ")");
    return nullptr;
  }

  RunCheck verify(const RunLog& r, const Box& root, const std::string& what) {
    const Function fn = function_of(sys, r.definition, what);
    RunCheck rc = verify_run(r, fn, root, options);
    ++out.runs;
    out.leaves += rc.leaves;
    out.evaluations += rc.evaluations;
    out.subdivided += rc.subdivided;
    if (!rc.well_formed) problem(what + ": " + rc.problem);
    for (std::size_t k = 0; k < rc.failures.size() && k < 5; ++k) {
      const LeafFailure& lf = rc.failures[k];
      problem(what + ": leaf " + std::to_string(lf.node) + " " + box_text(lf.box) + ": " + lf.claim +
              " is not re-proven: " + lf.found);
    }
    if (rc.failures.size() > 5) problem(what + ": and " + std::to_string(rc.failures.size() - 5) + " more leaves");
    return rc;
  }

  // A sup run: its proven upper end (the largest leaf bound), NaN when not all re-proven.
  double sup_of(const RunLog* r, const Box& root, const std::string& what) {
    if (!r) return kNaN;
    if (r->below) {
      problem(what + ": expected a sup run");
      return kNaN;
    }
    const RunCheck rc = verify(*r, root, what);  // also: the run's upper end against its leaves'
    return rc.all_proven() ? rc.upper : kNaN;
  }

  // A run below `threshold` over `root`: every leaf closed below it or outside D.
  bool below(const RunLog* r, double threshold, const Box& root, const std::string& what, double* upper = nullptr) {
    if (!r) return false;
    if (!r->below || !(r->threshold == threshold)) {
      problem(what + ": expected a run below " + num(threshold) + ", got " +
              (r->below ? "one below " + num(r->threshold) : std::string("a sup")));
      return false;
    }
    const RunCheck rc = verify(*r, root, what);
    if (upper) *upper = rc.upper;
    if (rc.all_proven() && !rc.certified_below)
      problem(what + ": " + std::to_string(rc.open) + " leaves were left open: nothing is certified below " +
              num(threshold));
    return rc.certified_below;
  }

  // A claimed upper bound must not lie below the re-derived one; a claimed lower bound not above it.
  void claimed_at_least(const std::string& key, double derived) {
    const double c = claimed(key);
    if (!(c >= derived)) problem(key + " = " + num(c) + " is claimed, but only " + num(derived) + " is re-derived");
  }
  void claimed_at_most(const std::string& key, double derived) {
    const double c = claimed(key);
    if (!(c <= derived)) problem(key + " = " + num(c) + " is claimed, but only " + num(derived) + " is re-derived");
  }
};

// The constants a condition used must be ≥ the proven upper ends of their certificates.
proofs::Constants used_constants(Context& x) {
  const proofs::Constants used{x.claimed("beta1"), x.claimed("beta2"), x.claimed("mu"), 0.0};
  const struct {
    const char* id;
    double used;
    const char* name;
  } rows[] = {{"C.O9.beta1", used.beta1, "beta1"}, {"C.O9.beta2", used.beta2, "beta2"}, {"C.O5.mu", used.mu, "mu"}};
  for (const auto& r : rows) {
    const double proven = x.input(r.id, "upper");
    if (!(r.used >= proven))
      x.problem(std::string("the constant ") + r.name + " = " + num(r.used) + " is below the proven upper end " +
                num(proven) + " of " + r.id);
  }
  return used;
}

// ---- the rules ----

void rule_lambda_min(Context& x) {
  const double u = x.sup_of(x.run_of("matrix.neg_lambda_min.M", {}, "sup -lambda_min"), region_box(x.sys.region),
                            "sup -lambda_min((M + M^T)/2)");
  x.out.established.figures["lower"] = -u;
  x.claimed_at_most("proven_lower", -u);
  if (x.claims_certified_pass() && !(-u > 0))
    x.problem("lambda_min > 0 is claimed, but only " + num(-u) + " is re-derived");
  x.note("min lambda_min((M + M^T)/2) >= " + num(-u) + " over the region");
}

void rule_norm(Context& x, const char* kind, const char* what) {
  const double u = x.sup_of(x.run_of(kind, {}, what), region_box(x.sys.region), what);
  x.claimed_at_least("proven_upper", u);
  x.out.established.figures["upper"] = x.claimed("proven_upper");
  x.note(std::string(what) + " <= " + num(u) + " over the region (claimed " + num(x.claimed("proven_upper")) + ")");
}

void rule_beta2(Context& x) {
  double u = -kInf;
  for (int i = 0; i < 3; ++i)
    u = std::max(u, x.sup_of(x.run_of("loop.abs_lambda_rate", {static_cast<double>(i)},
                                      "|lambdadot_" + std::to_string(i + 1) + "|"),
                             region_box(x.sys.region), "sup |lambdadot_" + std::to_string(i + 1) + "|"));
  x.claimed_at_least("proven_upper", u);
  x.out.established.figures["upper"] = x.claimed("proven_upper");
  x.note("sup ||lambdadot||_2 = max_i sup |lambdadot_i| <= " + num(u) + " over the region (the closed loop)");
}

// The premises of the composition for (9) (certify/composition.hpp), decided on the study alone; for (9′)
// (`robust`) f_ext and a plant that is the nominal model up to m1, m2, m3, Iz are admitted (the force lemma).
void bound_premises(Context& x, bool robust = false) {
  const proofs::ProofSystem& s = x.sys;
  if (robust ? !(plant_is_nominal(s) || mismatch_lemma_applies(s)) : !plant_is_nominal(s))
    x.problem(robust ? "composition premise: the plant differs from the nominal model beyond m1, m2, m3, Iz"
                     : "composition premise: the plant is not the controller's nominal model over the region");
  if (s.controller.law != control::Law::Derived) x.problem("composition premise: the law is not the derived one");
  if (!robust && !(s.region.fext_max.cwiseAbs().maxCoeff() == 0.0))
    x.problem("composition premise: f_ext is not 0 over the region");
  if (s.controller.kind == control::ControllerKind::Afsmc && !s.config.lambda_rate_with_control)
    x.problem("composition premise: beta2 bounds lambda-dot without the control's e_dd");
  // M symmetric over the region box (the checker's enclosure of M_ij − M_ji is exactly 0).
  const Box box = region_box(s.region);
  Frame<kVars> frame;
  std::vector<Region22> v(kVars);
  const std::vector<double> c = box.centre();
  for (int j = 0; j < kVars; ++j) {
    frame.offset[j] = Ball::between(box.lo[j], box.hi[j]) - Ball(c[j]);
    if (box.hi[j] > box.lo[j]) frame.wide |= Dependence{1} << j;
  }
  for (int j = 0; j < kVars; ++j) v[j] = Region22::variable(Ball::between(box.lo[j], box.hi[j]), c[j], j, &frame);
  const proofs::RegionPoint<Region22> p = proofs::unpack_point(v);
  const Mat3<Region22> m = proofs::deviated_plant(s.plant, p.dev).M(p.q);
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (!(m(i, j) - m(j, i)).over.exactly_zero())
        x.problem("composition premise: M is not proven symmetric over the region (entry " + std::to_string(i + 1) +
                  std::to_string(j + 1) + ")");
}

// The composed bound of (9) and (9′): V̇ − RHS ≤ ½ (β1_p − β1) t_min² on D (certify/composition.hpp:
// Cauchy–Schwarz with the proven ends).
double composed_bound(Context& x, const proofs::Constants& used) {
  const Vec3<double> t = domain_thresholds(x.sys);
  const double tmin = std::min({t[0], t[1], t[2]});
  const Ball gap = Ball(x.input("C.O9.beta1", "upper")) - Ball(used.beta1);
  return (Ball(0.5) * gap * Ball(tmin) * Ball(tmin)).upper();
}

// F_i ≥ sup |f_i|, f = f_ext + w the force of the lemma (check/loop.hpp: lemma_force), per joint.
void rule_force(Context& x) {
  const Box region = region_box(x.sys.region);
  if (!(plant_is_nominal(x.sys) || mismatch_lemma_applies(x.sys)))
    x.problem("the force lemma does not apply: the plant differs from the nominal model beyond m1, m2, m3, Iz");
  Vec3<double> F;
  for (int i = 0; i < 3; ++i) {
    const std::string n = "f_" + std::to_string(i + 1);
    const double hi = x.sup_of(x.run_of("loop.force", {static_cast<double>(i), 1.0}, "sup " + n), region, "sup " + n);
    const double lo =
        x.sup_of(x.run_of("loop.force", {static_cast<double>(i), -1.0}, "sup -" + n), region, "sup -" + n);
    F[i] = std::max(hi, lo);
    x.claimed_at_least(joint_key("proven_upper", i), F[i]);
    x.out.established.figures[joint_key("upper", i)] = x.claimed(joint_key("proven_upper", i));
  }
  x.note("sup |f_ext,i + w_i| <= [" + num(F[0]) + ", " + num(F[1]) + ", " + num(F[2]) +
         "] over the region (the force lemma's f on the checker's loop)");
}

// The force bound F a (9′) or (10′) certificate states (figures force.jointN), established for its users.
Vec3<double> claimed_force(Context& x) {
  Vec3<double> F;
  for (int i = 0; i < 3; ++i) {
    F[i] = x.claimed(joint_key("force", i));
    x.out.established.figures[joint_key("force", i)] = F[i];
  }
  if (!F.allFinite()) x.problem("the force bound F is not stated (figures force.joint1..3)");
  return F;
}

// A run's F (params 4..6 of its definition, or 7..9 for the relaxation) against the certificate's F: a run with
// a smaller F proves (9′) for the larger one, one with a larger F proves (10′) for the smaller one.
void run_force(Context& x, const RunLog* r, std::size_t first, const Vec3<double>& F, bool at_most) {
  if (!r) return;
  const auto& p = r->definition.params;
  for (int i = 0; i < 3; ++i) {
    const std::size_t k = first + static_cast<std::size_t>(i);
    const bool ok = p.size() > k && (at_most ? p[k] <= F[i] : p[k] >= F[i]);
    if (!ok) x.problem("the run's F_" + std::to_string(i + 1) + " does not match the certificate's " + num(F[i]));
  }
}

// The composition lemma's bound of (9) or, `robust`, (9') (trusted, its premises re-derived).
double composed_upper(Context& x, const proofs::Constants& used, bool robust) {
  bound_premises(x, robust);
  const double upper = composed_bound(x, used);
  const std::string lemma =
      robust ? "with the force lemma, V-dot - RHS(9') = s^T M (lambdadot o e) + s^T f - sum F_i |s_i| + 1/2 s^T Mdot s "
               "- RHS(10) <= 1/2 (beta1_p - beta1) t_min^2"
             : "V-dot - RHS(9) = s^T M (lambdadot o e) + 1/2 s^T Mdot s - RHS(10) on the structured loop, <= 1/2 "
               "(beta1_p - beta1) t_min^2";
  x.note("composition lemma (trusted): " + lemma + " = " + num(upper) + " on D" + (robust ? " (|f_i| <= F_i)" : "") +
         "; its premises re-derived");
  return upper;
}

// The claimed bound of eq. `law` must be at least the re-derived `upper`, and non-positive for a pass.
void settle_upper(Context& x, double upper, const std::string& law) {
  x.claimed_at_least("proven_upper", upper);
  x.out.established.figures["upper"] = x.claimed("proven_upper");
  if (x.claims_certified_pass() && !(x.claimed("proven_upper") <= 0)) x.problem(law + " claimed with a positive bound");
}

void rule_bound_robust(Context& x) {
  const proofs::Constants used = used_constants(x);
  const Vec3<double> F = claimed_force(x);
  for (int i = 0; i < 3; ++i) {
    const double proven = x.input("C.O9.force", joint_key("upper", i));
    if (!(F[i] >= proven))
      x.problem("F_" + std::to_string(i + 1) + " = " + num(F[i]) + " is below the proven sup |f_" +
                std::to_string(i + 1) + "| = " + num(proven) + " of C.O9.force");
  }
  double upper = kNaN;
  if (x.claimed("composition") == 1.0) {
    upper = composed_upper(x, used, true);
  } else {
    const RunLog* r = x.run_of("loop.vdot_minus_rhs9_robust", {used.beta1, used.beta2, used.mu}, "V-dot - RHS(9')");
    run_force(x, r, 4, F, true);
    x.below(r, 0.0, region_box(x.sys.region), "V-dot - RHS(9') < 0", &upper);
  }
  settle_upper(x, upper, "(9')");
}

void rule_bound(Context& x) {
  const proofs::Constants used = used_constants(x);
  double upper = kNaN;
  if (x.claimed("composition") == 1.0) {
    upper = composed_upper(x, used, false);
  } else {
    const RunLog* r = x.run_of("loop.vdot_minus_rhs9", {used.beta1, used.beta2, used.mu}, "V-dot - RHS(9)");
    x.below(r, 0.0, region_box(x.sys.region), "V-dot - RHS(9) < 0", &upper);
    x.note("V-dot - RHS(9) < 0 over the region's D, leaf by leaf (the definitional closed loop)");
  }
  settle_upper(x, upper, "(9)");
}

void rule_adequacy(Context& x, bool robust = false) {
  const proofs::Constants used = used_constants(x);
  const Vec3<double> F = robust ? claimed_force(x) : Vec3<double>::Zero();
  const Box region = region_box(x.sys.region);
  double upper = kNaN;
  if (x.claimed("relaxation") == 1.0) {
    // The hull of s over the region: per joint, sup s_i and sup −s_i.
    Vec3<double> lo, hi;
    for (int i = 0; i < 3; ++i) {
      const std::string n = "s_" + std::to_string(i + 1);
      hi[i] = x.sup_of(x.run_of("surface", {static_cast<double>(i), 1.0}, "sup " + n), region, "sup " + n);
      lo[i] = -x.sup_of(x.run_of("surface", {static_cast<double>(i), -1.0}, "sup -" + n), region, "sup -" + n);
    }
    // ‖e‖ ≤ ‖e*‖ on the region, e*_i the largest |e_i|.
    Vec3<double> e_star;
    for (int i = 0; i < 3; ++i)
      e_star[i] = std::max(std::abs(region.lo[proofs::block::e[i]]), std::abs(region.hi[proofs::block::e[i]]));
    const RunLog* r =
        robust ? x.run_of("reduced.eq10_robust_gap", {used.beta1, used.beta2, used.mu}, "RHS(10') - LHS(10') over s")
               : x.run_of("reduced.eq10_gap", {used.beta1, used.beta2, used.mu}, "RHS(10) - LHS(10) over s");
    if (robust) run_force(x, r, 7, F, false);
    if (r) {
      const auto& p = r->definition.params;
      for (int i = 0; i < 3; ++i) {
        if (!(p.size() == (robust ? 10u : 7u) && p[4 + i] >= e_star[i]))
          x.problem("the relaxation's e* does not bound |e_" + std::to_string(i + 1) + "| on the region");
        if (!(r->root.lo[i] <= lo[i] && r->root.hi[i] >= hi[i]))
          x.problem("the relaxation's box of s_" + std::to_string(i + 1) + " [" + num(r->root.lo[i]) + ", " +
                    num(r->root.hi[i]) + "] does not contain its proven hull [" + num(lo[i]) + ", " + num(hi[i]) + "]");
      }
      x.below(r, 0.0, r->root,
              robust ? "RHS(10') - LHS(10') < 0 over the hull of s" : "RHS(10) - LHS(10) < 0 over the hull of s",
              &upper);
    }
    x.note(
        "relaxation lemma (trusted): RHS(10) - LHS(10) depends on the point only through s and ||e||, "
        "non-decreasing in ||e||; the hull of s and e* re-derived");
  } else if (robust) {
    const RunLog* r = x.run_of("loop.eq10_robust_gap", {used.beta1, used.beta2, used.mu}, "RHS(10') - LHS(10')");
    run_force(x, r, 4, F, false);
    x.below(r, 0.0, region, "RHS(10') - LHS(10') < 0", &upper);
  } else {
    const RunLog* r = x.run_of("loop.eq10_gap", {used.beta1, used.beta2, used.mu}, "RHS(10) - LHS(10)");
    x.below(r, 0.0, region, "RHS(10) - LHS(10) < 0", &upper);
  }
  x.claimed_at_least("proven_upper", upper);
  x.out.established.figures["upper"] = x.claimed("proven_upper");
}

void rule_decrease(Context& x) {
  double upper = kNaN;
  if (x.claimed("composition") == 1.0 && x.claimed("composition.robust") == 1.0) {
    // (9′) with F_b and (10′) with F_a compose when F_b ≤ F_a: V̇ ≤ u_b + RHS(9) + Σ F_b|s| ≤ u_b + u_a.
    for (int i = 0; i < 3; ++i) {
      const double fb = x.input("C.O9.bound.robust", joint_key("force", i));
      const double fa = x.input("C.O10.adequacy.robust", joint_key("force", i));
      if (!(fb <= fa)) x.problem("(9')'s F_" + std::to_string(i + 1) + " = " + num(fb) + " exceeds (10')'s " + num(fa));
    }
    upper = (Ball(x.input("C.O9.bound.robust", "upper")) + Ball(x.input("C.O10.adequacy.robust", "upper"))).upper();
    x.note("composition lemma (trusted): V-dot = (V-dot - RHS(9')) + (RHS(10') - LHS(10')), so sup V-dot <= " +
           num(upper));
  } else if (x.claimed("composition") == 1.0) {
    upper = (Ball(x.input("C.O9.bound", "upper")) + Ball(x.input("C.O10.adequacy", "upper"))).upper();
    x.note("composition lemma (trusted): V-dot = (V-dot - RHS(9)) + (RHS(10) - LHS(10)), so sup V-dot <= " +
           num(upper));
  } else {
    x.below(x.run_of("loop.vdot", {}, "V-dot"), 0.0, region_box(x.sys.region), "V-dot < 0", &upper);
  }
  x.claimed_at_least("proven_upper", upper);
  x.out.established.figures["upper"] = x.claimed("proven_upper");
  if (x.claims_certified_pass() && !(upper < 0))
    x.problem("V-dot < 0 claimed, but the re-derived bound is " + num(upper));
}

// A registered law's V̇ < 0 over D (certify/certify.cpp: C.OA.decrease), by its branch-and-bound runs.
void rule_own_decrease(Context& x) {
  double upper = kNaN;
  x.below(x.run_of("loop.vdot_floored", {}, "V-dot"), 0.0, region_box(x.sys.region), "V-dot < 0", &upper);
  x.claimed_at_least("proven_upper", upper);
  x.out.established.figures["upper"] = x.claimed("proven_upper");
  if (x.claims_certified_pass() && !(upper < 0))
    x.problem("V-dot < 0 claimed, but the re-derived bound is " + num(upper));
}

// λ's range over every input: the least and the largest singleton (a convex combination of them).
std::pair<double, double> lambda_range(const control::ControllerConfig& c) {
  if (c.kind == control::ControllerKind::Afsmc) {
    const auto [mn, mx] = std::minmax_element(c.fuzzy.output.begin(), c.fuzzy.output.end());
    return {*mn, *mx};
  }
  return {c.lambda.minCoeff(), c.lambda.maxCoeff()};  // a constant λ (per joint; the extremes suffice here)
}

void rule_reaching(Context& x) {
  for (int i = 0; i < 3; ++i) {
    const double phi = x.sys.controller.switching.phi[i];
    const std::string what =
        "sup sign(s_" + std::to_string(i + 1) + ") sdot_" + std::to_string(i + 1) + " where |s| >= phi";
    const double u =
        x.sup_of(x.run_of("sliding_rate", {static_cast<double>(i), phi, 0.0}, what), region_box(x.sys.region), what);
    x.claimed_at_most(joint_key("eta_proven", i), -u);
    x.out.established.figures[joint_key("eta", i)] = -u;
    if (x.claims_certified_pass() && !(-u > 0)) x.problem(what + ": eta > 0 claimed, re-derived " + num(-u));
  }
}

// B's covering box: e_i in ±ε_i, ė_i in ±ė_max,i with ė_max ≥ σ + λ_hi ε (ė = s − λe on B), the rest the region's.
Box covering_box(Context& x, const Vec3<double>& eps, const Vec3<double>& sigma) {
  Box b = region_box(x.sys.region);
  const double lambda_hi = lambda_range(x.sys.controller).second;
  for (int i = 0; i < 3; ++i) {
    const double ed = sigma[i] + lambda_hi * eps[i];  // as the engine rounds it; checked against the reals below
    if (!((Ball(sigma[i]) + Ball(lambda_hi) * Ball(eps[i])).upper() <= ed))
      x.problem("the covering box's |e_dot_" + std::to_string(i + 1) + "| <= " + num(ed) +
                " misses part of B: sigma + lambda_hi eps exceeds it in the reals");
    b.lo[proofs::block::e[i]] = -eps[i];
    b.hi[proofs::block::e[i]] = eps[i];
    b.lo[proofs::block::ed[i]] = -ed;
    b.hi[proofs::block::ed[i]] = ed;
  }
  return b;
}

// The set B the certificate names (figures epsilon.jointN, sigma.jointN) and what it must contain.
bool set_of(Context& x, Vec3<double>& eps, Vec3<double>& sigma, double& scale) {
  scale = x.claimed("scale");
  const auto [lambda_lo, lambda_hi] = lambda_range(x.sys.controller);
  for (int i = 0; i < 3; ++i) {
    eps[i] = x.claimed(joint_key("epsilon", i));
    sigma[i] = x.claimed(joint_key("sigma", i));
    const double phi = x.sys.controller.switching.phi[i];
    if (!(sigma[i] >= phi))
      x.problem("B does not contain the boundary layer: sigma_" + std::to_string(i + 1) + " < phi");
    if (!(eps[i] > 0 && std::isfinite(eps[i]))) x.problem("B has no finite positive epsilon_" + std::to_string(i + 1));
    // The reference class: q̇_d = q̇ + ė must be allowed by the region (qd_max ≥ ė_max), as the scale search asks.
    if (!((Ball(sigma[i]) + Ball(lambda_hi) * Ball(eps[i])).upper() <= x.sys.region.qd_max[i] * (1 + 1e-15)))
      x.problem("B's |e_dot| bound exceeds the region's |q_dot| bound on joint " + std::to_string(i + 1));
  }
  (void)lambda_lo;
  return x.out.problems.empty();
}

void rule_invariant(Context& x) {
  Vec3<double> eps, sigma;
  double scale = kNaN;
  set_of(x, eps, sigma, scale);
  const Box box = covering_box(x, eps, sigma);
  double worst = -kInf;
  bool all = true;
  for (int i = 0; i < 3; ++i) {
    const std::string j = std::to_string(i + 1);
    double u = kNaN;
    all = x.below(x.run_of("sliding_rate", {static_cast<double>(i), sigma[i], 1.0}, "face s_" + j), 0.0, box,
                  "face |s_" + j + "| = sigma_" + j + ": sign(s) sdot < 0", &u) &&
          all;
    worst = std::max(worst, u);
    for (double side : {1.0, -1.0}) {
      const RunLog* r = x.run_of("error_face", {static_cast<double>(i), side * eps[i], sigma[i]},
                                 "face e_" + j + (side > 0 ? " = +eps" : " = -eps"));
      if (!r) {
        all = false;
        continue;
      }
      // The engine fixed the variables e_i ė_i and s_i do not depend on at the box's centre; the checker lets
      // them span the covering box (so that independence is re-proven too), keeping the cuts along ė_i.
      Box centred = box, face = box;
      const std::vector<double> c = box.centre();
      for (std::size_t k = 0; k < box.size(); ++k) centred.lo[k] = centred.hi[k] = c[k];
      const std::size_t ke = static_cast<std::size_t>(proofs::block::e[i]),
                        ked = static_cast<std::size_t>(proofs::block::ed[i]);
      centred.lo[ke] = centred.hi[ke] = face.lo[ke] = face.hi[ke] = side * eps[i];
      centred.lo[ked] = box.lo[ked];
      centred.hi[ked] = box.hi[ked];
      bool same = r->root.lo == centred.lo && r->root.hi == centred.hi;
      if (!same) x.problem("face e_" + j + ": the run's box is not B's face with the rest at the centre");
      RunLog widened = *r;
      widened.covers = face;  // the variables fixed at the centre span the face again (verify_run)
      double ue = kNaN;
      all =
          x.below(&widened, 0.0, face, "face e_" + j + (side > 0 ? " = +eps" : " = -eps") + ": e edot < 0", &ue) && all;
      worst = std::max(worst, ue);
    }
  }
  x.out.established.figures["scale"] = scale;
  for (int i = 0; i < 3; ++i) {
    x.out.established.figures[joint_key("epsilon", i)] = eps[i];
    x.out.established.figures[joint_key("sigma", i)] = sigma[i];
  }
  if (x.claims_certified_pass() && !all) x.problem("B is claimed forward invariant, but not every face is re-proven");
  x.note("B = {|e_i| <= eps_i, |s_i| <= sigma_i}, eps = [" + num(eps[0]) + ", " + num(eps[1]) + ", " + num(eps[2]) +
         "], sigma = [" + num(sigma[0]) + ", " + num(sigma[1]) + ", " + num(sigma[2]) +
         "]: every face inward, largest "
         "face bound " +
         num(worst));
}

// The settling-time bound of certify/settling.hpp, as an upper bound in ball arithmetic.
double settling_upper(const Vec3<double>& eta, const Vec3<double>& phi, double lambda_lo, const Vec3<double>& eps,
                      const Vec3<double>& sigma, const Vec3<double>& band, Vec3<double>& reach) {
  double worst = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Ball l(lambda_lo), p(phi[i]), s(std::max(sigma[i], phi[i])), e0(eps[i]), bd(band[i]), n(eta[i]);
    const Ball tr = enclosure_max(Ball(0.0), (Ball(sigma[i]) - p) / n);
    reach[i] = tr.upper();
    const Ball a1 = s / l, a2 = p / l;
    if (!(bd.lower() > a2.upper()) || !(eta[i] > 0)) return kInf;
    const Ball u_tr = a1 + (e0 - a1) * exp(-(l * tr));
    Ball t(0.0);
    if (u_tr.upper() > band[i]) {
      t = tr + log((u_tr - a2) / (bd - a2)) / l;  // the layer's decay brings it down to the band
      if (u_tr.lower() <= band[i]) t = hull(t, Ball(0.0));
    } else if (eps[i] > band[i]) {
      t = log((e0 - a1) / (bd - a1)) / l;
    }
    if (!t.finite()) return kInf;
    worst = std::max(worst, t.upper());
  }
  return worst;
}

void rule_settling(Context& x) {
  Vec3<double> eps, sigma;
  for (int i = 0; i < 3; ++i) {
    eps[i] = x.input("R.invariant", joint_key("epsilon", i));
    sigma[i] = x.input("R.invariant", joint_key("sigma", i));
  }
  if (!x.out.problems.empty()) return;
  Box box;
  {
    CertificateCheck scratch;  // the covering box's own findings belong to R.invariant
    Context y{x.file, x.study, x.sys, x.inputs, x.options, scratch};
    box = covering_box(y, eps, sigma);
  }
  Vec3<double> eta;
  for (int i = 0; i < 3; ++i) {
    const double phi = x.sys.controller.switching.phi[i];
    const std::string what = "sup sign(s_" + std::to_string(i + 1) + ") sdot_" + std::to_string(i + 1) + " over B";
    eta[i] = -x.sup_of(x.run_of("sliding_rate", {static_cast<double>(i), phi, 0.0}, what), box, what);
    x.claimed_at_most(joint_key("eta_set_proven", i), eta[i]);
  }
  const auto [lambda_lo, lambda_hi] = lambda_range(x.sys.controller);
  (void)lambda_hi;
  Vec3<double> band, reach;
  for (int i = 0; i < 3; ++i) band[i] = x.claimed(joint_key("band", i));
  for (int i = 0; i < 3; ++i) x.out.established.figures[joint_key("eta", i)] = eta[i];
  const double t = settling_upper(eta, x.sys.controller.switching.phi, lambda_lo, eps, sigma, band, reach);
  x.claimed_at_least("settling_time_bound", t);
  x.claimed_at_least("reaching_time_bound", reach.maxCoeff());
  x.note("eta over B >= [" + num(eta[0]) + ", " + num(eta[1]) + ", " + num(eta[2]) + "]; settling to the band within " +
         num(t) + " s (re-derived in ball arithmetic from the proven eta)");
}

// |M|, |M⁻¹| and |d/dt M⁻¹| entrywise over the box: the checker's own enclosures (inverse_of: diagonal where M
// is proven diagonal).
struct MassMagnitudes {
  bool ok = false;
  Mat3<double> m, minv, minv_rate;
};
MassMagnitudes mass_magnitudes(const proofs::ProofSystem& sys, const Box& box) {
  using D = Dual<Region22>;
  MassMagnitudes out;
  BoxVariables<kVars> v(box);
  const proofs::RegionPoint<Region22> p = proofs::unpack_point(v.x);
  const model::Model<Region22> plant = proofs::deviated_plant(sys.plant, p.dev);
  const Mat3<Region22> M = plant.M(p.q), Minv = inverse_of(M);
  const Mat3<Region22> rate = dual_part(inverse_of(Mat3<D>(plant.template cast<D>().M(make_dual(p.q, p.qd)))));
  out.ok = true;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      out.m(i, j) = enclosure_abs(M(i, j).over).upper();
      out.minv(i, j) = enclosure_abs(Minv(i, j).over).upper();
      out.minv_rate(i, j) = enclosure_abs(rate(i, j).over).upper();
      out.ok =
          out.ok && std::isfinite(out.m(i, j)) && std::isfinite(out.minv(i, j)) && std::isfinite(out.minv_rate(i, j));
    }
  return out;
}

// Every sampled.rate run's verified bound of (quantity, joint, hold) over B's box, the larger of its two signs.
struct HoldRuns {
  using Key = std::tuple<int, int, double, double, double>;
  std::map<Key, double> magnitude;

  double of(int q, int joint, const Vec3<double>& h) const {
    const auto it = magnitude.find(Key{q, joint, h[0], h[1], h[2]});
    return it == magnitude.end() ? kNaN : it->second;
  }
  // The hold the runs at sample time t assumed: |Δτ_j| ≤ h_j with h_j ≈ t · guess_j (which run was made for
  // it); false when there is none.
  bool hold_at(double t, const Vec3<double>& guess, Vec3<double>& h) const {
    bool found = false;
    for (const auto& [key, value] : magnitude) {
      const Vec3<double> cand(std::get<2>(key), std::get<3>(key), std::get<4>(key));
      bool match = std::get<0>(key) == 0;
      for (int j = 0; j < 3 && match; ++j) match = std::abs(cand[j] - t * guess[j]) <= 1e-12 * std::abs(t * guess[j]);
      if (match) {
        h = cand;
        found = true;
      }
    }
    return found;
  }
};

HoldRuns hold_runs(Context& x, const Box& box) {
  HoldRuns runs;
  for (std::size_t k = 0; k < x.file.runs.size(); ++k) {
    const RunLog& r = x.file.runs[k];
    if (r.definition.kind != "sampled.rate") continue;
    const auto& p = r.definition.params;
    if (p.size() != 6) continue;  // function_of names it
    const std::string what = "run " + std::to_string(k) + " (" + r.problem + ", hold [" + num(p[3]) + ", " + num(p[4]) +
                             ", " + num(p[5]) + "])";
    const double u = x.sup_of(&r, box, what);
    const HoldRuns::Key key{static_cast<int>(p[0]), static_cast<int>(p[1]), p[3], p[4], p[5]};
    const auto it = runs.magnitude.find(key);
    runs.magnitude[key] =
        it == runs.magnitude.end() ? u : (std::isnan(u) || std::isnan(it->second) ? kNaN : std::max(u, it->second));
  }
  return runs;
}

// R.sampled (certify/sampled_data.hpp): the hold's bound at a sample time, re-derived from the verified
// magnitudes of its runs, the checker's mass bounds and η over B (R.settling).
struct Hold {
  bool found = false, consistent = false;
  Vec3<double> R, T, rho, margin;
};

// What the bound at sample time t rests on besides t: B (ε), η over B, the switching term and the slope of λ.
struct HoldPremises {
  Vec3<double> eps, eta, slope, guess;
  const control::SwitchingConfig& sw;
  const MassMagnitudes& mass;
  const HoldRuns& runs;
};

// sign(s_i) ṡ_i ≤ −η_i^B + t ρ_i, ρ_i = (1 + ε_i L_i)(R_i + t Σ_j |d/dt M⁻¹|_ij T_j), T = |M| R ≥ sup |τ̇|
// (certify/sampled_data.hpp); consistent when t T_j fits in the hold h_j the runs assumed.
Hold hold_bound_at(double t, const HoldPremises& b) {
  Hold hb;
  Vec3<double> h;
  hb.found = b.runs.hold_at(t, b.guess, h);
  if (!hb.found) return hb;
  for (int i = 0; i < 3; ++i) {
    Ball r(b.runs.of(0, i, h));
    for (int j = 0; j < 3; ++j)
      r += Ball(b.mass.minv(i, j)) * Ball(b.sw.K[j]) / Ball(b.sw.phi[j]) * Ball(b.runs.of(1, j, h));
    hb.R[i] = r.upper();
  }
  hb.consistent = true;
  for (int j = 0; j < 3; ++j) {
    Ball tj(0.0);
    for (int k = 0; k < 3; ++k) tj += Ball(b.mass.m(j, k)) * Ball(hb.R[k]);
    hb.T[j] = tj.upper();
    // The runs assumed |Δτ_j| ≤ h_j; along a sample |Δτ_j| ≤ t sup|τ̇_j| ≤ t T_j: consistent when that fits.
    hb.consistent = hb.consistent && (Ball(t) * Ball(hb.T[j])).upper() <= h[j];
  }
  for (int i = 0; i < 3; ++i) {
    Ball drift(0.0);
    for (int j = 0; j < 3; ++j) drift += Ball(b.mass.minv_rate(i, j)) * Ball(hb.T[j]);
    const Ball rho = (Ball(1.0) + Ball(b.eps[i]) * Ball(b.slope[i])) * (Ball(hb.R[i]) + Ball(t) * drift);
    hb.rho[i] = rho.upper();
    hb.margin[i] = (Ball(b.eta[i]) - Ball(t) * Ball(hb.rho[i])).lower();
  }
  return hb;
}

// At the study's Ts the margins η − Ts ρ must be > 0 and no claimed margin larger than the re-derived one.
void check_hold_at_ts(Context& x, double ts, const Hold& at_ts) {
  if (!at_ts.consistent)
    x.problem("the hold the runs assumed is smaller than Ts sup|taudot| re-derived (" + num(at_ts.T[0]) + ", " +
              num(at_ts.T[1]) + ", " + num(at_ts.T[2]) + "): the bound is not self-consistent");
  for (int i = 0; i < 3; ++i) {
    if (!(at_ts.margin[i] > 0))
      x.problem("joint " + std::to_string(i + 1) + ": margin eta - Ts rho = " + num(at_ts.margin[i]) + " is not > 0");
    x.claimed_at_most(joint_key("margin", i), at_ts.margin[i]);
  }
  x.note("Ts = " + num(ts) + " s: margins eta^B - Ts rho re-derived [" + num(at_ts.margin[0]) + ", " +
         num(at_ts.margin[1]) + ", " + num(at_ts.margin[2]) + "] (rho [" + num(at_ts.rho[0]) + ", " +
         num(at_ts.rho[1]) + ", " + num(at_ts.rho[2]) + "])");
}

// The largest Ts the certificate claims must be re-derived likewise (consistent, every margin > 0).
void check_largest_ts(Context& x, double largest, const Hold& at_max) {
  if (!at_max.found) x.problem("no runs for the hold at the largest Ts claimed, " + num(largest) + " s");
  else if (!at_max.consistent || !(at_max.margin.minCoeff() > 0))
    x.problem("the largest Ts claimed, " + num(largest) + " s, is not re-derived (margins [" + num(at_max.margin[0]) +
              ", " + num(at_max.margin[1]) + ", " + num(at_max.margin[2]) + "])");
  else x.note("the largest Ts claimed, " + num(largest) + " s, re-derived likewise");
}

void rule_sampled(Context& x) {
  Vec3<double> eps, sigma, eta;
  for (int i = 0; i < 3; ++i) {
    eps[i] = x.input("R.invariant", joint_key("epsilon", i));
    sigma[i] = x.input("R.invariant", joint_key("sigma", i));
    eta[i] = x.input("R.settling", joint_key("eta", i));
  }
  if (!x.out.problems.empty()) return;
  const double ts = x.study.integrator.sample_time;
  if (x.study.integrator.mode == sim::Mode::Continuous) {
    if (!(eta.minCoeff() > 0)) x.problem("no hold, but eta over B is not > 0");
    x.note("continuous-time controller: no hold, the margin is eta over B itself");
    return;
  }
  if (!mismatch_lemma_applies(x.sys))
    x.problem("R.sampled's rates need the plant to be the nominal model up to m1, m2, m3, Iz");
  Box box;
  {
    CertificateCheck scratch;  // the covering box's own findings belong to R.invariant
    Context y{x.file, x.study, x.sys, x.inputs, x.options, scratch};
    box = covering_box(y, eps, sigma);
  }
  const MassMagnitudes mass = mass_magnitudes(x.sys, box);
  if (!mass.ok) x.problem("M, M^-1 or its rate has no finite enclosure over B's box");
  const HoldRuns runs = hold_runs(x, box);
  HoldPremises premises{eps, eta, Vec3<double>::Zero(), {}, x.sys.controller.switching, mass, runs};
  if (x.sys.controller.kind == control::ControllerKind::Afsmc)
    for (int i = 0; i < 3; ++i) premises.slope[i] = runs.of(2, i, Vec3<double>::Zero());
  for (int i = 0; i < 3; ++i) premises.guess[i] = x.claimed(joint_key("hold_guess_taudot", i));
  const Hold at_ts = hold_bound_at(ts, premises);
  if (!at_ts.found) {
    x.problem("no runs for the hold at the study's Ts = " + num(ts) + " s");
    return;
  }
  check_hold_at_ts(x, ts, at_ts);
  const double largest = x.claimed("ts_max_checked");
  if (std::isfinite(largest) && largest > ts) check_largest_ts(x, largest, hold_bound_at(largest, premises));
}

}  // namespace

std::vector<std::string> rule_inputs(const certify::CertificateFile& f) {
  if (f.certificate == "C.O9.bound" || f.certificate == "C.O10.adequacy")
    return {"C.O5.mu", "C.O9.beta1", "C.O9.beta2"};
  if (f.certificate == "C.O9.bound.robust") return {"C.O5.mu", "C.O9.beta1", "C.O9.beta2", "C.O9.force"};
  if (f.certificate == "C.O10.adequacy.robust") return {"C.O5.mu", "C.O9.beta1", "C.O9.beta2"};
  if (f.certificate == "C.O10.decrease" && figure(f.evidence, "composition") == 1.0)
    return figure(f.evidence, "composition.robust") == 1.0
               ? std::vector<std::string>{"C.O9.bound.robust", "C.O10.adequacy.robust"}
               : std::vector<std::string>{"C.O9.bound", "C.O10.adequacy"};
  if (f.certificate == "R.settling") return {"R.invariant"};
  if (f.certificate == "R.sampled") return {"R.invariant", "R.settling"};
  return {};
}

CertificateCheck check_certificate(const certify::CertificateFile& f, const std::map<std::string, Established>& inputs,
                                   const CheckOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  CertificateCheck out;
  out.id = f.certificate;
  out.claim = text_of(f.evidence, "claim") + " [" + text_of(f.evidence, "verdict") + ", " +
              text_of(f.evidence, "strength") + "]";
  if (fnv1a64_hex(f.study) != f.config_hash)
    throw InputError("config_hash", "does not match the study in the file (the file was altered)");
  const study::Study s = study::parse_study(f.study, f.certificate + ".study");
  Context x{f,
            s,
            proofs::ProofSystem{model::Model<double>(s.plant.variant, s.plant.params), s.controller, s.region, s.proof},
            inputs,
            options,
            out};
  const std::string& id = f.certificate;
  const bool supported = id == "C.O5.lambda_min" || id == "C.O5.mu" || id == "C.O9.beta1" || id == "C.O9.beta2" ||
                         id == "C.O9.bound" || id == "C.O10.adequacy" || id == "C.O10.decrease" || id == "R.reaching" ||
                         id == "C.O9.force" || id == "C.O9.bound.robust" || id == "C.O10.adequacy.robust" ||
                         id == "C.OA.decrease" || id == "R.invariant" || id == "R.settling" || id == "R.sampled";
  if (!supported) {
    out.finding = Finding::Unchecked;
    out.problems.push_back("this checker has no rule for " + id + " (its claim is not re-derived)");
    return out;
  }
  if (!x.claims_certified_pass()) {
    // Nothing certified to re-check: the checker re-proves claims, and this certificate makes none.
    out.finding = Finding::Unchecked;
    out.problems.push_back("the certificate is " + text_of(f.evidence, "verdict") + " (" +
                           text_of(f.evidence, "strength") +
                           "): it certifies nothing this checker re-proves (violations are replayed by afsmc eval)");
    return out;
  }
  if (id == "C.O5.lambda_min") rule_lambda_min(x);
  else if (id == "C.O5.mu") rule_norm(x, "matrix.norm.M", "sup ||M||_2");
  else if (id == "C.O9.beta1") rule_norm(x, "matrix.norm.Mdot", "sup ||Mdot||_2");
  else if (id == "C.O9.beta2") rule_beta2(x);
  else if (id == "C.O9.bound") rule_bound(x);
  else if (id == "C.O10.adequacy") rule_adequacy(x);
  else if (id == "C.O9.force") rule_force(x);
  else if (id == "C.O9.bound.robust") rule_bound_robust(x);
  else if (id == "C.O10.adequacy.robust") rule_adequacy(x, true);
  else if (id == "C.O10.decrease") rule_decrease(x);
  else if (id == "C.OA.decrease") rule_own_decrease(x);
  else if (id == "R.reaching") rule_reaching(x);
  else if (id == "R.invariant") rule_invariant(x);
  else if (id == "R.settling") rule_settling(x);
  else if (id == "R.sampled") rule_sampled(x);
  out.finding = out.problems.empty() ? Finding::Holds : Finding::Fails;
  out.established.holds = out.finding == Finding::Holds;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace afsmc::check
