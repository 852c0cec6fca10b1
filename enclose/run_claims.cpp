#include "enclose/run_claims.hpp"

#include <cmath>
#include <limits>

#include "common/text.hpp"
#include "control/disturbance.hpp"
#include "enclose/edge_straddle.hpp"

namespace afsmc::enclose {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSettlingBand = 0.02;   // simulation/metrics.cpp
constexpr double kSteadyFraction = 0.1;  // simulation/metrics.cpp

using boost::numeric::abs;

std::string joint_name(int i) { return "joint" + std::to_string(i + 1); }
std::string vec_text(const Vec3<double>& v) {
  if (v[0] == v[1] && v[1] == v[2]) return format_number(v[0]);
  return "[" + format_number(v[0]) + ", " + format_number(v[1]) + ", " + format_number(v[2]) + "]";
}

Evidence enclosed_evidence(std::string id, std::string claim, const std::string& scope, const EnclosureResult& run,
                           const PaperItems& items, const std::string& equation = "Section 4") {
  Evidence e = make_evidence(std::move(id), items.empty() ? "Section 4" : equation, items, std::move(claim));
  e.strength = Strength::Certified;
  e.region = scope;
  e.samples = run.samples.size();
  if (!run.complete) e.notes.push_back("the enclosure stopped early (" + run.failure + "): a PASS needs the whole run");
  return e;
}

// PASS when `pass` holds and the run is enclosed to its end, FAIL when `fail` (certified on the enclosed
// part), INCONCLUSIVE otherwise.
Verdict decide(bool pass, bool fail, const EnclosureResult& run) {
  if (fail) return Verdict::Fail;
  return pass && run.complete ? Verdict::Pass : Verdict::Inconclusive;
}

bool constant_target(const LoopSpec& loop) {
  return loop.scenario.trajectory.kind == control::TrajectoryKind::Constant;
}

// |target − q_i(0)| over the initial box.
Interval step_size(const EnclosureResult& run, const LoopSpec& loop, int i) {
  return abs(Interval(loop.scenario.trajectory.target[i]) - run.samples.front().x[i]);
}

}  // namespace

Bracket settling_bracket(const EnclosureResult& run, const LoopSpec& loop, int i) {
  const Interval band = Interval(kSettlingBand) * step_size(run, loop, i);
  const std::size_t n = run.samples.size();
  const auto inside = [&](std::size_t k) { return abs(run.samples[k].e[i]).upper() <= band.lower(); };
  const auto outside = [&](std::size_t k) { return abs(run.samples[k].e[i]).lower() > band.upper(); };
  Bracket b;
  std::size_t k = n;
  while (k > 0 && inside(k - 1)) --k;
  b.hi = !run.complete || k == n ? kInf : run.samples[k].t;
  std::size_t last_out = n;
  for (std::size_t j = n; j-- > 0;)
    if (outside(j)) {
      last_out = j;
      break;
    }
  if (last_out == n) b.lo = 0.0;
  else if (last_out + 1 == n) b.lo = run.complete ? kInf : run.samples[last_out].t;
  else b.lo = run.samples[last_out + 1].t;
  return b;
}

SetToMeet set_to_meet(const certify::TrajectorySet& set, bool invariant_certified, bool sampled_certified,
                      const proofs::Region& region, const LoopSpec& loop, const EnclosureOptions& o) {
  SetToMeet b;
  b.set = set;
  for (int i = 0; i < 3; ++i) {
    b.region_box[i] = Interval(region.q_lo[i], region.q_hi[i]);
    b.region_box[3 + i] = Interval(-region.qd_max[i], region.qd_max[i]);
  }
  std::vector<std::string> why;
  if (!invariant_certified) why.push_back("R.invariant is not certified on the region");
  if (!sampled_certified) why.push_back("R.sampled is not certified (the hold of Ts is not covered)");
  if (loop.scenario.trajectory.kind != control::TrajectoryKind::Constant)
    why.push_back("B's certificates are for references at rest, this scenario's moves");
  const bool forced = (o.force == EnclosureOptions::Force::Signal &&
                       loop.scenario.disturbance.kind != control::DisturbanceKind::None) ||
                      o.force == EnclosureOptions::Force::Bound;
  const Vec3<double> bound = o.force == EnclosureOptions::Force::Bound
                                 ? o.disturbance_bound
                                 : control::disturbance_bound(loop.scenario.disturbance);
  if (forced)
    for (int i = 0; i < 3; ++i)
      if (bound[i] > region.fext_max[i]) {
        why.push_back("the run's |f_ext| bound exceeds the region's fext_max");
        break;
      }
  if (o.parameter_deviation > region.parameter_deviation)
    why.push_back("the run's parameter box exceeds the region's parameter_deviation");
  b.applies = why.empty();
  for (std::size_t k = 0; k < why.size(); ++k) b.why_not += (k ? "; " : "") + why[k];
  return b;
}

std::string enclosure_scope(const LoopSpec& loop, const EnclosureOptions& o) {
  std::string s = "scenario \"" + loop.scenario.name + "\", sampled-data at Ts = " + format_number(loop.sample_time) +
                  " s; initial state q0, q̇0 ± " + format_number(o.x0_radius) + "; plant " +
                  model::to_string(loop.plant.variant()) +
                  (o.parameter_deviation > 0
                       ? " with m1, m2, m3, Iz constant in ×(1 ± " + format_number(o.parameter_deviation) + ")"
                       : " with the study's parameters") +
                  "; f_ext ";
  if (o.force == EnclosureOptions::Force::Bound && o.disturbance_bound.maxCoeff() > 0)
    s += "any signal with |f_ext,i| ≤ [" + format_number(o.disturbance_bound[0]) + ", " +
         format_number(o.disturbance_bound[1]) + ", " + format_number(o.disturbance_bound[2]) +
         "] (contains the scenario's own)";
  else if (o.force == EnclosureOptions::Force::Signal &&
           loop.scenario.disturbance.kind != control::DisturbanceKind::None)
    s += "the scenario's own signal (seed " + std::to_string(loop.scenario.disturbance.seed) + ")";
  else s += "= 0";
  s += "; the reference and the controller in exact arithmetic";
  return s;
}

namespace {

// What every claim on an enclosed run is judged with.
struct RunClaims {
  const EnclosureResult& run;
  const LoopSpec& loop;
  const ClaimThresholds& c;
  const SetToMeet& b;
  const std::string& scope;
  const PaperItems& paper_items;  // the paper's statements the Section 4 claims judge
  const std::string& equation;

  // A claim's evidence, of the paper's statements (`paper`) or of the project's own.
  Evidence evidence(std::string id, std::string claim, bool paper) const {
    return paper ? enclosed_evidence(std::move(id), std::move(claim), scope, run, paper_items, equation)
                 : enclosed_evidence(std::move(id), std::move(claim), scope, run, {});
  }
};

// Whether the enclosure reached the run's end: every other claim is certified only on the enclosed part.
Evidence run_evidence(const RunClaims& x) {
  Evidence e = x.evidence("enclose.run", "the enclosure of the run reaches its end", false);
  e.verdict = x.run.complete ? Verdict::Pass : Verdict::Inconclusive;
  e.worst_label = "largest width of a state component at the last enclosed sample";
  double w = 0.0;
  for (int i = 0; i < 6; ++i) w = std::max(w, boost::numeric::width(x.run.samples.back().x[i]));
  e.worst = w;
  e.figures["end_time"] = x.run.samples.back().t;
  e.figures["qr_fallbacks"] = static_cast<double>(x.run.qr_fallbacks);
  if (!x.run.complete) {
    e.figures["failed_sample"] = static_cast<double>(x.run.failed_sample);
    for (const EdgeStraddle& st : edge_straddles(x.run, x.loop.controller)) {
      e.notes.push_back(straddle_note(st, x.run, x.loop.controller));
      e.figures["edge_straddled_since." + joint_name(st.joint)] = static_cast<double>(st.since);
    }
  }
  return e;
}

// A claim judged joint by joint against limits: PASS when every certified upper end is within its limit,
// FAIL when a certified lower end is beyond one; the worst is the largest ratio upper end / limit.
struct JointRatios {
  Evidence e;
  bool pass = true, fail = false;
  double worst = 0.0;

  void add(double lo, double hi, double limit) {
    pass = pass && hi <= limit;
    fail = fail || lo > limit;
    worst = std::max(worst, hi / limit);
  }
  // Joint i's certified range [lo, hi] of `quantity`: its figures, and against its limit.
  void joint(const std::string& quantity, int i, double lo, double hi, double limit) {
    e.figures[quantity + "_lo." + joint_name(i)] = lo;
    e.figures[quantity + "_hi." + joint_name(i)] = hi;
    add(lo, hi, limit);
  }
  Evidence judged(std::string worst_label, const EnclosureResult& run) {
    e.worst_label = std::move(worst_label);
    e.tolerance = 1.0;
    e.worst = worst;
    e.verdict = decide(pass, fail, run);
    return std::move(e);
  }
};

// Section 4's "errors approaching zero in under 0.5 seconds": the 2 % settling time bracketed per joint.
Evidence settling_evidence(const RunClaims& x) {
  JointRatios r{x.evidence("enclose.settling",
                           "every joint settles into its 2 % band within " + vec_text(x.c.settling_limit) +
                               " s (Section 4: \"errors approaching zero in under 0.5 seconds\")",
                           true)};
  for (int i = 0; i < 3; ++i) {
    const Bracket s = settling_bracket(x.run, x.loop, i);
    r.joint("settling", i, s.lo, s.hi, x.c.settling_limit[i]);
  }
  return r.judged("largest ratio (certified upper bound of the 2 % settling time) / limit_i", x.run);
}

// Section 4's "There is no overshoot": how far each joint travels past its target, in % of its step.
Evidence overshoot_evidence(const RunClaims& x) {
  bool decided = true;  // every joint's direction of travel is one
  JointRatios r{x.evidence("enclose.no_overshoot",
                           "no joint travels past its target by more than " + vec_text(x.c.overshoot_limit_pct) +
                               " % of its step (Section 4: \"There is no overshoot\")",
                           true)};
  for (int i = 0; i < 3; ++i) {
    const Interval q0 = x.run.samples.front().x[i];
    const double target = x.loop.scenario.trajectory.target[i];
    if (!(target > q0.upper() || target < q0.lower())) {
      decided = false;  // the initial box straddles the target: the direction of travel is not one
      continue;
    }
    const double dir = target > q0.upper() ? 1.0 : -1.0;
    double lo = 0.0, hi = 0.0;
    for (const SampleEnclosure& s : x.run.samples) {
      const Interval past = Interval(-dir) * s.e[i];
      lo = std::max(lo, past.lower());
      hi = std::max(hi, past.upper());
    }
    const Interval step = step_size(x.run, x.loop, i);
    const double pct_hi = (Interval(100.0) * Interval(hi) / Interval(step.lower())).upper();
    const double pct_lo = (Interval(100.0) * Interval(lo) / Interval(step.upper())).lower();
    r.e.figures["overshoot_lo." + joint_name(i)] = std::max(0.0, pct_lo);  // the metric is max(0, ...)
    r.e.figures["overshoot_hi." + joint_name(i)] = pct_hi;
    r.add(pct_lo, pct_hi, x.c.overshoot_limit_pct[i]);
  }
  if (!decided) {  // no PASS, and no worst ratio to speak of
    r.pass = false;
    r.worst = kNaN;
  }
  return r.judged("largest ratio (certified upper bound of the overshoot [% of the step]) / limit_i", x.run);
}

// Section 4's "errors approach zero", "low error": the mean |e_i| over the run's last 10 %.
Evidence final_error_evidence(const RunClaims& x) {
  JointRatios r{x.evidence("enclose.final_error",
                           "mean |e_i| over the last 10 % of the run within " + vec_text(x.c.error_bound) +
                               " (Section 4: \"errors approach zero\", \"low error\")",
                           true)};
  const double t_end = x.run.samples.back().t;
  const double t_steady = t_end - kSteadyFraction * (t_end - x.run.samples.front().t);
  for (int i = 0; i < 3; ++i) {
    Interval sum(0.0);
    int count = 0;
    for (const SampleEnclosure& s : x.run.samples)
      if (s.t >= t_steady) {
        sum += abs(s.e[i]);
        ++count;
      }
    const Interval mean = sum / Interval(static_cast<double>(std::max(count, 1)));
    r.e.figures["final_error_lo." + joint_name(i)] = mean.lower();
    r.e.figures["final_error_hi." + joint_name(i)] = mean.upper();
    // The mean over a run enclosed only in part is no FAIL: its last 10 % are another stretch.
    r.add(x.run.complete ? mean.lower() : -kInf, mean.upper(), x.c.error_bound[i]);
  }
  return r.judged("largest ratio (certified upper bound of the mean |e_i|) / bound_i", x.run);
}

// The torque requirement: the peak |τ_i| over the run.
Evidence peak_torque_evidence(const RunClaims& x) {
  JointRatios r{
      x.evidence("enclose.peak_torque", "the peak torque max_t |τ_i| within " + vec_text(x.c.peak_torque), false)};
  for (int i = 0; i < 3; ++i) {
    double lo = 0.0, hi = 0.0;
    for (const SampleEnclosure& s : x.run.samples) {
      lo = std::max(lo, abs(s.tau[i]).lower());
      hi = std::max(hi, abs(s.tau[i]).upper());
    }
    r.joint("peak_torque", i, lo, hi, x.c.peak_torque[i]);
  }
  return r.judged("largest ratio (certified upper bound of the peak |τ_i|) / limit_i", x.run);
}

// Convergence from t = 0: the first sample from which the enclosure stays in the certified set B, where
// R.invariant and R.sampled take over.
Evidence meets_set_evidence(const RunClaims& x) {
  Evidence e = x.evidence("enclose.meets_set",
                          "the enclosure enters the certified set B (R.invariant, held by R.sampled) and stays "
                          "in it to the end: convergence to the boundary layer certified from t = 0",
                          false);
  e.worst_label = "first sample time from which every later enclosure lies in B and in the region's q, q̇ box [s]";
  const SetToMeet& b = x.b;
  const auto in_b = [&](const SampleEnclosure& s) {
    for (int i = 0; i < 3; ++i)
      if (!(abs(s.e[i]).upper() <= b.set.epsilon[i] && abs(s.s[i]).upper() <= b.set.sigma[i])) return false;
    for (int i = 0; i < 6; ++i)
      if (!(s.x[i].lower() >= b.region_box[i].lower() && s.x[i].upper() <= b.region_box[i].upper())) return false;
    return true;
  };
  const std::vector<SampleEnclosure>& samples = x.run.samples;
  std::size_t k = samples.size();
  if (b.set.scale > 0)
    while (k > 0 && in_b(samples[k - 1])) --k;
  const bool met = b.set.scale > 0 && k < samples.size();
  e.worst = met ? samples[k].t : kNaN;
  e.figures["set_scale"] = b.set.scale;
  if (met) e.figures["entry_time"] = samples[k].t;
  if (!b.applies) e.notes.push_back("B's certificates do not cover this run: " + b.why_not);
  e.verdict = met && b.applies && x.run.complete ? Verdict::Pass : Verdict::Inconclusive;
  return e;
}

}  // namespace

// Section 4's claims on one enclosed run, in the report's order; settling and overshoot only for a
// reference at rest (a step), where they are defined.
std::vector<Evidence> judge_enclosed_run(const EnclosureResult& run, const LoopSpec& loop, const ClaimThresholds& c,
                                         const SetToMeet& b, const std::string& scope, const PaperItems& paper_items,
                                         const std::string& equation) {
  std::vector<Evidence> out;
  if (run.samples.empty()) return out;
  const RunClaims x{run, loop, c, b, scope, paper_items, equation};
  out.push_back(run_evidence(x));
  if (constant_target(loop)) {
    out.push_back(settling_evidence(x));
    out.push_back(overshoot_evidence(x));
  }
  out.push_back(final_error_evidence(x));
  out.push_back(peak_torque_evidence(x));
  out.push_back(meets_set_evidence(x));
  return out;
}

}  // namespace afsmc::enclose
