// R.gain_search (certify/gain_search.hpp).
#include "certify/gain_search.hpp"

#include <array>
#include <cmath>
#include <sstream>

#include "certify/budget.hpp"
#include "certify/evidence_names.hpp"
#include "certify/problems_reaching.hpp"
#include "certify/sampled_data.hpp"
#include "certify/sliding_rate.hpp"
#include "common/field_checks.hpp"
#include "common/special_values.hpp"
#include "control/compute_control.hpp"

namespace afsmc::certify {

namespace {

proofs::Region set_region(const proofs::Region& study, const control::ControllerConfig& c, const TrajectorySet& b,
                          const Vec3<double>& target, const Vec3<double>& fext_max) {
  proofs::Region r = study;
  r.q_lo = target - b.epsilon;
  r.q_hi = target + b.epsilon;
  r.qd_max = error_rate_bound(c, b);  // q̇ = −ė for a target at rest
  r.e_max = b.epsilon;
  r.ed_max = r.qd_max;
  r.qdd_des_max.setZero();
  r.fext_max = fext_max;
  return r;
}

proofs::ProofSystem with_gains(const proofs::ProofSystem& sys, const Vec3<double>& K) {
  proofs::ProofSystem s = sys;
  s.controller.switching.K = K;
  return s;
}

// Joint i's s-face of B at gains K: the only face K enters.
struct FaceRun {
  bool certified = false;
  Result result;
};
FaceRun s_face(const proofs::ProofSystem& sys, const Vec3<double>& K, int joint, const TrajectorySet& b,
               const Budget& budget) {
  const proofs::ProofSystem s = with_gains(sys, K);
  const Box box = set_box(s.controller, s.region, b);
  FaceRun f;
  f.result = prove_below(sliding_rate_problem(s, joint, box, b.sigma[joint], true), 0.0, budget);
  f.certified = f.result.outcome == Outcome::Certified;
  return f;
}

TrajectorySet scaled(const TrajectorySet& b, double alpha) {
  TrajectorySet r = b;
  r.scale = alpha;
  r.epsilon *= alpha;
  r.sigma *= alpha;
  return r;
}

}  // namespace

TrajectorySet containing_set(const control::ControllerConfig& c, const Vec3<double>& e0, const Vec3<double>& ed0,
                             double margin) {
  const Vec3<double> lambda = control::controller_lambda(c, e0, ed0);
  const Vec3<double> s0 = control::sliding_surface(e0, ed0, lambda);
  const LambdaRange lr = lambda_range(c);
  TrajectorySet b;
  b.scale = 1.0;
  for (int i = 0; i < 3; ++i) {
    b.sigma[i] = margin * std::max(std::abs(s0[i]), c.switching.phi[i]);
    b.epsilon[i] = margin * std::max(std::abs(e0[i]), b.sigma[i] / lr.lo[i]);
  }
  return b;
}

namespace {

void validate(const GainSearchOptions& o) {
  checks::require(o.max_boxes >= 1, "gain_search.max_boxes", "must be >= 1");
  checks::require(std::isfinite(o.margin) && o.margin > 1.0, "gain_search.margin", "must be > 1");
  checks::require(std::isfinite(o.cap) && o.cap >= 1.0, "gain_search.cap", "must be >= 1");
  checks::require(std::isfinite(o.floor) && o.floor > 0.0 && o.floor <= 1.0, "gain_search.floor", "must be in (0, 1]");
  checks::require(o.bisection_steps >= 0 && o.bisection_steps <= 30, "gain_search.bisection_steps",
                  "must be in [0, 30]");
}

// One search's inputs and bookkeeping: every branch-and-bound run is counted into the evidence's samples.
struct GainRun {
  const proofs::ProofSystem& sys0;  // the study's system (its region)
  proofs::ProofSystem sys;          // on the region of B* about the target
  const CertifyConfig& cfg;
  const GainSearchOptions& o;
  Vec3<double> target, fext_max, k_study;
  Budget budget;
  ProgressFn runs;
  Progress progress;
  std::size_t total_boxes = 0;
  int runs_done = 0;
  void step(const std::string& what) const {
    if (progress) progress("gain search: " + what);
  }
  void count(std::size_t boxes) {
    total_boxes += boxes;
    ++runs_done;
  }
};

// Joint i's least certified K_i: bracket [not certified, certified] by halving or doubling from the study's
// K_i, then bisect it geometrically.
struct JointGain {
  bool found = false;
  double k = 0.0;   // the least certified (the cap when none)
  double lo = 0.0;  // the largest tried that was not certified (0: none down to the floor)
  Result at_cap;    // the run at the cap when it was not certified
};
JointGain least_gain(GainRun& g, const TrajectorySet& set, int i) {
  const GainSearchOptions& o = g.o;
  const double base = g.k_study[i] > 0 ? g.k_study[i] : 1.0;
  JointGain out;
  auto certified = [&](double k) {
    Vec3<double> K = g.k_study;
    K[i] = k;
    const FaceRun f = s_face(g.sys, K, i, set, g.budget);
    g.count(f.result.boxes);
    std::ostringstream n;
    n.precision(6);
    n << "joint " << i + 1 << ": K = " << k << " " << (f.certified ? "certified" : "not certified");
    g.step(n.str());
    if (!f.certified && k >= base * o.cap) out.at_cap = f.result;
    return f.certified;
  };
  double lo = 0.0, hi = 0.0;
  if (certified(base)) {
    hi = base;
    for (double k = base / 2; k >= base * o.floor; k /= 2) {
      if (!certified(k)) {
        lo = k;
        break;
      }
      hi = k;
    }
  } else {
    lo = base;
    for (double k = base * 2; k <= base * o.cap * (1 + 1e-12); k *= 2) {
      if (certified(std::min(k, base * o.cap))) {
        hi = std::min(k, base * o.cap);
        break;
      }
      lo = std::min(k, base * o.cap);
    }
    if (hi == 0.0 && lo < base * o.cap && certified(base * o.cap)) hi = base * o.cap;
  }
  if (hi > 0.0 && lo > 0.0)
    for (int b = 0; b < o.bisection_steps; ++b) {
      const double m = std::sqrt(lo * hi);
      (certified(m) ? hi : lo) = m;
    }
  out.found = hi > 0.0;
  out.k = out.found ? hi : base * o.cap;
  out.lo = lo;
  return out;
}

// A joint not certified at the cap: what blocks it at the counterexample (the λ̇ e drift against the switching
// term), and the largest fraction α of B* whose s-face is certified at the cap (B* scaled keeps σ < λ_lo ε).
void explain_blocked(GainRun& g, GainSearch& out, const Vec3<double>& k_found, int i, const Result& r) {
  Evidence& e = out.evidence;
  std::ostringstream n;
  n.precision(4);
  n << "joint " << i + 1 << ": not certified up to K_" << i + 1 << " = " << k_found[i] << " (" << g.o.cap
    << " x the study's)";
  if (!r.counterexample.empty()) {
    const Box box = set_box(g.sys.controller, g.sys.region, out.set);
    const std::vector<double> x = face_point(with_gains(g.sys, k_found), i, box, out.set.sigma[i], r.counterexample);
    if (!x.empty()) {
      const proofs::RegionPoint<double> p = proofs::unpack_point(x);
      const double with_k = sliding_rate(with_gains(g.sys, k_found), p).sdot[i];
      const double drift = sliding_rate(with_gains(g.sys, Vec3<double>::Zero()), p).sdot[i];
      const double s = sliding_rate(g.sys, p).s[i];
      const double sign = s >= 0 ? 1.0 : -1.0;
      n << "; at the counterexample (e_" << i + 1 << " = " << p.e[i] << ", edot_" << i + 1 << " = " << p.ed[i]
        << ", q3 = " << p.q[2] << ") sign(s) sdot = " << sign * with_k << ": the lambdadot e term (sdot at K = 0) "
        << sign * drift << ", the switching term " << sign * (with_k - drift);
      e.figures[joint_key("blocking_drift", i)] = sign * drift;
      e.figures[joint_key("blocking_switching", i)] = sign * (with_k - drift);
      for (const auto& [name, v] : proofs::describe_point(x)) e.counterexample[name] = v;
    }
  } else {
    n << "; the run at the cap stopped " << to_string(r.outcome) << " with " << r.boxes << " boxes";
  }
  e.notes.push_back(n.str());
  double a = 0.0, z = 1.0;
  for (int b = 0; b < 6; ++b) {
    const double m = 0.5 * (a + z);
    proofs::ProofSystem sm = g.sys;
    const TrajectorySet bm = scaled(out.set, m);
    sm.region = set_region(g.sys0.region, g.sys0.controller, bm, g.target, g.fext_max);
    const FaceRun f = s_face(sm, k_found, i, bm, g.budget);
    g.count(f.result.boxes);
    (f.certified ? a : z) = m;
  }
  e.figures[joint_key("largest_fraction_at_cap", i)] = a;
  std::ostringstream f;
  f.precision(4);
  f << "joint " << i + 1 << ": at the cap, its s-face is certified on alpha B* for alpha = " << a << " (not at " << z
    << ")";
  e.notes.push_back(f.str());
}

// The certificate that counts: all nine faces of B* at the K found (R.invariant), then at the least uniform
// scale of the study's K covering it. Returns that scale.
double certify_found(GainRun& g, GainSearch& out, const Vec3<double>& k_found, bool all_joints) {
  Evidence& e = out.evidence;
  g.step("invariance at the K found");
  const Evidence inv = invariance_certificate(with_gains(g.sys, k_found), g.cfg, out.set, g.runs);
  g.count(static_cast<std::size_t>(inv.figures.at("boxes")));
  out.found = all_joints && inv.verdict == Verdict::Pass && inv.strength == Strength::Certified;
  for (const std::string& s : inv.solver_status) e.solver_status.push_back("at K found: " + s);
  double scale = 0.0;
  for (int i = 0; i < 3; ++i) scale = std::max(scale, k_found[i] / (g.k_study[i] > 0 ? g.k_study[i] : 1.0));
  if (!out.found) return scale;
  g.step("invariance at the uniform scale");
  const Evidence uni = invariance_certificate(with_gains(g.sys, scale * g.k_study), g.cfg, out.set, g.runs);
  g.count(static_cast<std::size_t>(uni.figures.at("boxes")));
  out.uniform_found = uni.verdict == Verdict::Pass && uni.strength == Strength::Certified;
  out.uniform_scale = out.uniform_found ? scale : 0.0;
  e.figures["uniform_scale"] = out.uniform_found ? scale : kNaN;
  std::ostringstream n;
  n.precision(4);
  n << "uniform scale c = " << scale << " (K = " << vec_text(scale * g.k_study) << "): invariance "
    << to_string(uni.verdict) << " (" << to_string(uni.strength) << ")";
  e.notes.push_back(n.str());
  return scale;
}

// R.settling from B* and R.sampled at the K found, beside the search's certificate.
void settle_and_hold(GainRun& g, GainSearch& out, const Vec3<double>& k_found) {
  Evidence& e = out.evidence;
  g.step("R.settling from B*");
  const Evidence st =
      settling_certificate(with_gains(g.sys, k_found), g.cfg, out.set,
                           "the paper: settling under 0.5 s; B* contains the initial state", out.settling, g.runs);
  g.count(st.samples);
  e.figures["settling_time_bound"] = out.settling.bound;
  e.figures["settling_certified"] = st.verdict == Verdict::Pass && st.strength == Strength::Certified ? 1.0 : 0.0;
  for (const std::string& n : st.notes) e.notes.push_back("R.settling at K found: " + n);
  g.step("R.sampled at the K found");
  TrajectorySets sets;
  sets.set_certified = true;
  sets.set = out.set;
  sets.settling = out.settling.inputs;
  sets.band = out.settling.band;
  sets.settling_bound = out.settling.bound;
  const Evidence sd =
      sampled_data_certificate(with_gains(g.sys, k_found), g.cfg, sets, g.o.sample_time, g.o.continuous, g.runs);
  g.count(sd.samples);
  e.figures["sampled_certified"] = sd.verdict == Verdict::Pass && sd.strength == Strength::Certified ? 1.0 : 0.0;
  for (const char* f : {"ts_max_estimate", "ts_max_checked"})
    if (sd.figures.count(f)) e.figures[std::string("sampled_") + f] = sd.figures.at(f);
  for (int i = 0; i < 3; ++i)
    if (sd.figures.count(joint_key("margin", i)))
      e.figures[joint_key("sampled_margin", i)] = sd.figures.at(joint_key("margin", i));
  e.notes.push_back("R.sampled at K found: " + std::string(to_string(sd.verdict)) + " (" + to_string(sd.strength) +
                    ")");
  for (const std::string& n : sd.notes) e.notes.push_back("R.sampled at K found: " + n);
}

// The search's evidence before any run: its claim, region, the form of ṡ and the figures of e(0), s(0), B*.
Evidence search_evidence(const GainRun& g, const GainSearch& out, const Vec3<double>& e0, const Vec3<double>& s0) {
  std::ostringstream claim;
  claim.precision(6);
  claim << "the least switching gains K whose certified forward-invariant set B* (eps = " << vec_text(out.set.epsilon)
        << ", sigma = " << vec_text(out.set.sigma) << ") contains the initial state e(0) = " << vec_text(e0)
        << ", s(0) = " << vec_text(s0) << " (constant target " << vec_text(g.target)
        << "; continuous time, R.sampled at the K found beside it)";
  Evidence e = make_evidence("R.gain_search", "eqs. (3), (7); s = edot + lambda e", {PaperItem::Eq3, PaperItem::Eq7},
                             claim.str());
  e.strength = Strength::Searched;
  e.region = proofs::describe_region(out.region) + "; plant " + model::to_string(g.sys.plant.variant());
  e.worst = kNaN;
  return e;
}

}  // namespace

GainSearch search_gains(const proofs::ProofSystem& sys0, const CertifyConfig& c, const Vec3<double>& target,
                        const Vec3<double>& q0, const Vec3<double>& qd0, const Vec3<double>& fext_max,
                        const GainSearchOptions& o, const Progress& progress, const ProgressFn& boxes) {
  validate(c);
  validate(o);
  CertifyConfig own = c;
  own.max_boxes = o.max_boxes;
  GainRun g{sys0,    sys0, own, o, target, fext_max, sys0.controller.switching.K, {}, prefixed(boxes, "gain search: "),
            progress};
  g.budget = budget_of(own, g.runs);

  GainSearch out;
  const Vec3<double> e0 = target - q0, ed0 = -qd0;  // e = q_d − q, q̇_d = 0
  out.set = containing_set(sys0.controller, e0, ed0, o.margin);
  out.region = set_region(sys0.region, sys0.controller, out.set, target, fext_max);
  g.sys.region = out.region;
  const Vec3<double> s0 = control::sliding_surface(e0, ed0, control::controller_lambda(g.sys.controller, e0, ed0));
  Evidence& e = out.evidence;
  e = search_evidence(g, out, e0, s0);
  if (!control::is_eq3_law(g.sys.controller.kind) || g.sys.controller.switching.kind == control::Switching::Sign) {
    e.worst_label = "not applicable";
    e.notes.push_back("not applicable: needs kind afsmc or smc with sat or tanh switching; not attempted");
    return out;
  }
  e.notes.push_back(structured_rate_applies(g.sys)
                        ? "s-dot by the structured closed loop (certify/sliding_rate.hpp)"
                        : "s-dot by the generic closed loop (dual numbers through the plant's forward dynamics)");
  for (int i = 0; i < 3; ++i) {
    e.figures[joint_key("e0", i)] = e0[i];
    e.figures[joint_key("s0", i)] = s0[i];
    e.figures[joint_key("epsilon", i)] = out.set.epsilon[i];
    e.figures[joint_key("sigma", i)] = out.set.sigma[i];
    e.figures[joint_key("K_study", i)] = g.k_study[i];
  }
  std::array<JointGain, 3> joint;
  Vec3<double> k_found;
  for (int i = 0; i < 3; ++i) {
    joint[i] = least_gain(g, out.set, i);
    k_found[i] = joint[i].k;
    e.figures[joint_key("K_found", i)] = joint[i].found ? joint[i].k : kNaN;
    e.figures[joint_key("K_not_certified", i)] = joint[i].lo;
  }
  out.gains = k_found;
  bool all_joints = true;
  for (int i = 0; i < 3; ++i)
    if (!joint[i].found) {
      all_joints = false;
      explain_blocked(g, out, k_found, i, joint[i].at_cap);
    }
  const double scale = certify_found(g, out, k_found, all_joints);
  if (out.found) {
    settle_and_hold(g, out, k_found);
    e.verdict = Verdict::Pass;
    e.strength = Strength::Certified;
    e.worst_label = "largest K_i / K_i(study) found";
    e.worst = scale;
    std::ostringstream n;
    n.precision(4);
    n << "K found " << vec_text(k_found) << " (" << vec_text(k_found.cwiseQuotient(g.k_study))
      << " x the study's): B* is certified forward invariant at it (all nine faces); the least K is searched, "
      << "not proven: each K_i below the bracket (figures K_not_certified.jointN) was not certified, which "
      << "does not show that no smaller K works";
    e.notes.push_back(n.str());
  } else {
    e.verdict = Verdict::Inconclusive;
    e.worst_label = "no K found up to the cap";
    e.notes.push_back(
        "no certified B* up to the cap: INCONCLUSIVE (a sufficient condition not met is no "
        "counterexample)");
  }
  e.samples = g.total_boxes;
  e.solver_runs = static_cast<std::size_t>(g.runs_done);
  e.figures["boxes"] = static_cast<double>(g.total_boxes);
  e.figures["branch_and_bound_runs"] = g.runs_done;
  for (int i = 0; i < 3; ++i) e.figures[joint_key("K", i)] = k_found[i];
  return out;
}

}  // namespace afsmc::certify
