// R.sampled (certify/sampled_data.hpp).
#include "certify/sampled_data.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <utility>

#include "certify/budget.hpp"
#include "certify/evidence_names.hpp"
#include "certify/problem_inputs.hpp"
#include "certify/region_enclosure.hpp"
#include "certify/shared_run.hpp"
#include "certify/sliding_rate.hpp"
#include "common/dual.hpp"
#include "common/special_values.hpp"
#include "control/compute_control.hpp"
#include "proofs/law_rate.hpp"

namespace afsmc::certify {

namespace {

// Relative width at which the brackets stop, and their box budget (at most certify.max_boxes): only their
// proven upper ends are used, so a budget stop only loosens the bound.
constexpr double kRateTolerance = 0.1;
constexpr std::size_t kRateBoxes = 500;
// A variable is inert for a problem when its smear |∂f/∂x_j| w_j over the whole box is below this: it is then
// fixed at its centre and the most f can change along it, ½ |∂f/∂x_j| w_j, is added to the proven bound.
constexpr double kInertSmear = 1e-12;
// Points of B's box where |τ̇| is sampled (in double) to guess the hold's size; the guess is then checked.
constexpr int kGuessPoints = 1024;

// A constant of the box known only to lie in x (no gradient): the hold's Δτ.
Grad uncertain(const Interval& x) {
  Grad r;
  r.c = x;
  r.v = x;
  return r;
}

// Along the sampled motion at x (q̈ = q̈_d − ë, ë the continuous loop's minus the hold's M⁻¹Δτ: eq. 1 with
// τ + Δτ applied; q⃛_d = 0), the two parts of the law (eq. 3):
//   τ_eq = the law with K = 0, on dual numbers; λ enters as λ + ε λ̇ (λ̇ from fuzzy_lambda_rate, as the closed
//          loop does for V̇: it keeps ë out of the fuzzy system's intervals);
//   ṡ    = the structured sliding rate (certify/sliding_rate.hpp) less the hold's part (1 + e_i ∂λ_i/∂ė_i)
//          (M⁻¹Δτ)_i (λ̇ is linear in ë), for τ_sw = K∘sw(s), whose rate is |K_i sw'(s_i) ṡ_i| ≤ K_i/φ_i |ṡ_i|
//          (sat and tanh are 1/φ-Lipschitz).
template <class T>
struct Rate {
  Vec3<T> scaled_eq;  // M⁻¹ τ̇_eq
  Vec3<T> sdot;       // ṡ
  Vec3<T> slope;      // ∂λ_i/∂ė_i
  Vec3<T> tau;        // τ̇ = τ̇_eq + K∘(d/dt sw(s)), for the points of the guess
};

template <class T>
bool sampled_rate(const proofs::ProofSystem& sys, const proofs::RegionPoint<T>& x, const Vec3<T>& hold, Rate<T>& r) {
  using D = Dual<T>;
  const control::ControllerConfig& cfg = sys.controller;
  const SlidingRate<T> sr = sliding_rate(sys, x);
  if (!sr.ok) return false;
  const Mat3<T> M = proofs::deviated_plant(sys.plant, x.dev).M(x.q);
  const Vec3<T> zero = Vec3<T>::Constant(T(0.0));
  const Vec3<T> dq = solve_mass(M, hold);  // the hold's M⁻¹Δτ
  const Vec3<T> edd = sr.edd - dq;
  const Vec3<T> qdd = x.qdd_des - edd;
  const bool fuzzy = cfg.kind == control::ControllerKind::Afsmc;
  const Vec3<T> lambda_rate = fuzzy ? control::fuzzy_lambda_rate(cfg.fuzzy, x.e, x.ed, edd) : zero;
  const Vec3<T> tau_eq = proofs::equivalent_torque_rate(sys, x, qdd, sr.lambda, lambda_rate);
  r.scaled_eq = solve_mass(M, tau_eq);
  Vec3<D> sD;
  for (int i = 0; i < 3; ++i) {
    r.slope[i] = proofs::lambda_slope(cfg, i, x);
    r.sdot[i] = T(sr.sdot[i] - (T(1.0) + x.e[i] * r.slope[i]) * dq[i]);
    sD[i] = D(sr.s[i], r.sdot[i]);
  }
  r.tau = tau_eq + dual_part(control::switching_term(cfg.switching, sD));
  return true;
}

enum class Quantity { ScaledEq, SlidingRate, LambdaSlope };

// sign · (M⁻¹τ̇_eq)_joint or sign · ṡ_joint over `box`, with |Δτ_j| ≤ hold_j in the enclosures (0 at points).
Problem rate_problem(const proofs::ProofSystem& sys, Quantity q, int joint, double sign, const Box& box,
                     const Vec3<double>& hold) {
  auto sp = std::make_shared<const proofs::ProofSystem>(sys);
  auto pick = [q, joint, sign](const auto& r) {
    using T = std::decay_t<decltype(r.sdot[0])>;
    const T& v = q == Quantity::ScaledEq      ? r.scaled_eq[joint]
                 : q == Quantity::SlidingRate ? r.sdot[joint]
                                              : r.slope[joint];
    return T(sign * v);
  };
  Problem p;
  p.name = std::string(sign > 0 ? "" : "-") +
           (q == Quantity::ScaledEq      ? "(M^-1 taudot_eq)_"
            : q == Quantity::SlidingRate ? "sdot_"
                                         : "dlambda/d edot_") +
           std::to_string(joint + 1);
  p.box = box;
  p.inputs = problem_inputs(sys, {static_cast<double>(q), static_cast<double>(joint), sign, hold[0], hold[1], hold[2]});
  p.definition = {"sampled.rate",
                  {static_cast<double>(q), static_cast<double>(joint), sign, hold[0], hold[1], hold[2]}};
  p.enclose = [sp, pick, hold](const Box& b) {
    const Enclosures<1> e = enclose_outputs<1>(b, [&](const auto& x, auto& o) {
      Vec3<Grad> h;
      for (int j = 0; j < 3; ++j) h[j] = uncertain(Interval(-hold[j], hold[j]));
      Rate<Grad> r;
      if (!sampled_rate(*sp, proofs::unpack_point(x), h, r)) return false;
      o[0] = pick(r);
      return true;
    });
    return first_output(b, e);
  };
  p.point = [sp, pick](const std::vector<double>& x) {
    PointValue v;
    Rate<double> r;
    if (!sampled_rate(*sp, proofs::unpack_point(x), Vec3<double>(Vec3<double>::Zero()), r)) return v;
    v.value = pick(r);
    v.ok = std::isfinite(v.value);
    v.in_domain = true;
    return v;
  };
  return p;
}

// The problem with its inert variables fixed at their centres; `slack` the most that can change f.
struct Frozen {
  Problem problem;
  double slack = 0.0;
};
Frozen freeze_inert(Problem p, std::size_t& boxes) {
  const Box box = p.box;
  Frozen f;
  const BoxEnclosure root = p.enclose(p.box);
  ++boxes;
  if (root.ok && root.smear.size() == p.box.lo.size()) {
    Interval slack(0.0);
    for (std::size_t j = 0; j < p.box.lo.size(); ++j) {
      if (!(p.box.hi[j] > p.box.lo[j]) || !(root.smear[j] <= kInertSmear)) continue;
      slack += Interval(0.5) * Interval(root.smear[j]);
      const double c = 0.5 * (p.box.lo[j] + p.box.hi[j]);
      p.box.lo[j] = p.box.hi[j] = c;
    }
    f.slack = slack.upper();
  }
  p.covers = box;
  p.slack = f.slack;
  f.problem = std::move(p);
  return f;
}

// max over ± of the proven sup of ±quantity_joint: a proven bound of its magnitude over the box.
double magnitude_bound(const proofs::ProofSystem& sys, Quantity q, int joint, const Box& box, const Vec3<double>& hold,
                       const Budget& b, std::size_t& boxes) {
  Budget run = b;
  run.max_boxes = std::min(b.max_boxes, kRateBoxes);
  double up = -std::numeric_limits<double>::infinity();
  bool pending = false;
  for (double sign : {1.0, -1.0}) {
    const Frozen f = freeze_inert(rate_problem(sys, q, joint, sign, box, hold), boxes);
    const Result r = bracket_sup(f.problem, kRateTolerance, run);
    pending = pending || r.pending;
    if (r.pending) continue;
    boxes += r.boxes;
    up = std::max(up, (Interval(r.upper) + Interval(f.slack)).upper());  // proven whatever the bracket's width
  }
  return pending ? kNaN : up;
}

// |M|, |M⁻¹| and |d/dt M⁻¹| entrywise over the box (one enclosure each: they enter ρ as factors).
struct MassBounds {
  bool ok = false;
  Mat3<double> m, minv, minv_rate;
};

MassBounds mass_bounds(const proofs::ProofSystem& sys, const Box& box) {
  MassBounds mb;
  const Enclosures<27> m = enclose_outputs<27>(box, [&](const auto& x, auto& o) {
    using T = std::decay_t<decltype(o[0])>;
    using D = Dual<T>;
    const auto p = proofs::unpack_point(x);
    const model::Model<T> plant = proofs::deviated_plant(sys.plant, p.dev);
    const Mat3<T> M = plant.M(p.q), Minv = inverse_mass(M);
    const Mat3<T> Minv_rate = dual_part(inverse_mass(Mat3<D>(plant.template cast<D>().M(make_dual(p.q, p.qd)))));
    for (int k = 0; k < 9; ++k) {
      o[k] = M(k / 3, k % 3);
      o[9 + k] = Minv(k / 3, k % 3);
      o[18 + k] = Minv_rate(k / 3, k % 3);
    }
    return true;
  });
  if (!m.ok) return mb;
  for (int k = 0; k < 9; ++k) {
    mb.m(k / 3, k % 3) = boost::numeric::norm(m.value[k]);
    mb.minv(k / 3, k % 3) = boost::numeric::norm(m.value[9 + k]);
    mb.minv_rate(k / 3, k % 3) = boost::numeric::norm(m.value[18 + k]);
  }
  mb.ok = true;
  return mb;
}

// The largest |τ̇_j| at seeded points of the box (double): the guess of the hold's size, not a bound.
Vec3<double> sampled_torque_rate(const proofs::ProofSystem& sys, const Box& box) {
  std::mt19937_64 g(0x5a3b1e);
  Vec3<double> mx = Vec3<double>::Zero();
  std::vector<double> x(box.lo.size());
  for (int n = 0; n < kGuessPoints; ++n) {
    for (std::size_t j = 0; j < x.size(); ++j) x[j] = std::uniform_real_distribution<double>(box.lo[j], box.hi[j])(g);
    Rate<double> r;
    if (!sampled_rate(sys, proofs::unpack_point(x), Vec3<double>(Vec3<double>::Zero()), r)) continue;
    mx = mx.cwiseMax(r.tau.cwiseAbs());
  }
  return mx;
}

// The bound at one sample time, with |Δτ_j| ≤ Ts T_guess_j in the enclosures:
//   R_i = sup |(M⁻¹τ̇_eq)_i| + Σ_j |M⁻¹|_ij K_j/φ_j sup |ṡ_j|  ≥ sup |(M⁻¹τ̇)_i|,   T_j = Σ_k |M|_jk R_k ≥ sup |τ̇_j|,
//   |(M⁻¹Δτ)_i| ≤ Ts (R_i + Ts Σ_j |d/dt M⁻¹|_ij T_j)   (M⁻¹ now against τ̇ earlier in the sample),
//   ρ_i = (1 + ε_i L_i)(R_i + Ts Σ_j |d/dt M⁻¹|_ij T_j),   L_i = the global bound of |∂λ_i/∂ė_i|.
// Consistent when T ≤ T_guess: then |Δτ| ≤ Ts T_guess holds along the sample, as assumed.
struct HoldBound {
  bool finite = false, consistent = false;
  Vec3<double> R = Vec3<double>::Constant(kNaN), T = Vec3<double>::Constant(kNaN), rho = Vec3<double>::Constant(kNaN),
               margin = Vec3<double>::Constant(kNaN), sdot = Vec3<double>::Constant(kNaN);
  std::size_t boxes = 0;
  bool survives() const { return finite && consistent && margin.minCoeff() > 0; }
};

struct Inputs {
  Box box;
  MassBounds mass;
  Vec3<double> slope = Vec3<double>::Zero();  // L_i
  Vec3<double> guess = Vec3<double>::Zero();  // T_guess
};

HoldBound hold_bound(const proofs::ProofSystem& sys, const Inputs& in, const TrajectorySets& sets, double ts,
                     const Budget& b) {
  HoldBound h;
  const auto& sw = sys.controller.switching;
  Vec3<double> hold;
  for (int j = 0; j < 3; ++j) hold[j] = (Interval(ts) * Interval(in.guess[j])).upper();
  Vec3<double> eq;
  for (int j = 0; j < 3; ++j) {
    eq[j] = magnitude_bound(sys, Quantity::ScaledEq, j, in.box, hold, b, h.boxes);
    h.sdot[j] = magnitude_bound(sys, Quantity::SlidingRate, j, in.box, hold, b, h.boxes);
  }
  h.finite = eq.allFinite() && h.sdot.allFinite();
  if (!h.finite) return h;
  for (int i = 0; i < 3; ++i) {
    Interval r(eq[i]);
    for (int j = 0; j < 3; ++j)
      r += Interval(in.mass.minv(i, j)) * Interval(sw.K[j]) / Interval(sw.phi[j]) * Interval(h.sdot[j]);
    h.R[i] = r.upper();
  }
  for (int j = 0; j < 3; ++j) {
    Interval t(0.0);
    for (int k = 0; k < 3; ++k) t += Interval(in.mass.m(j, k)) * Interval(h.R[k]);
    h.T[j] = t.upper();
  }
  h.consistent = (h.T.array() <= in.guess.array()).all();
  for (int i = 0; i < 3; ++i) {
    Interval drift(0.0);
    for (int j = 0; j < 3; ++j) drift += Interval(in.mass.minv_rate(i, j)) * Interval(h.T[j]);
    const Interval rho = (Interval(1.0) + Interval(sets.set.epsilon[i]) * Interval(in.slope[i])) *
                         (Interval(h.R[i]) + Interval(ts) * drift);
    h.rho[i] = rho.upper();
    h.margin[i] = (Interval(sets.settling.eta[i]) - Interval(ts) * Interval(h.rho[i])).lower();
  }
  return h;
}

}  // namespace

namespace {

Evidence sampled_evidence(const proofs::ProofSystem& sys, double sample_time) {
  Evidence e = make_evidence(
      "R.sampled", "eqs. (1), (3), (7); zero-order hold", {PaperItem::Eq1, PaperItem::Eq3, PaperItem::Eq7},
      "the sliding condition over B survives the controller's zero-order hold: eta_i^B > Ts rho_i, "
      "rho_i bounding |d/dt (M^-1 tau)_i| over B (with the hold's own effect)");
  e.strength = Strength::Searched;
  e.region = proofs::describe_region(sys.region) + "; plant " + model::to_string(sys.plant.variant()) +
             "; B's covering box, references with zero jerk";
  e.worst = kNaN;
  e.tolerance = 0.0;
  e.figures["sample_time"] = sample_time;
  return e;
}

// What the hold's bound at the study's Ts rests on: the mass bounds over B's box, the slope of λ in ė and the
// hold's size (3 x the largest sampled |τ̇|; once more with twice the proven sup when that exceeds it).
struct HoldAtTs {
  Inputs in;
  HoldBound bound;
  std::size_t boxes = 0;
};
HoldAtTs hold_at_sample_time(const proofs::ProofSystem& sys, const TrajectorySets& sets, double sample_time,
                             const Budget& b) {
  HoldAtTs h;
  h.in.box = set_box(sys.controller, sys.region, sets.set);
  h.in.mass = mass_bounds(sys, h.in.box);
  if (sys.controller.kind == control::ControllerKind::Afsmc)
    for (int i = 0; i < 3; ++i)
      h.in.slope[i] =
          std::min(control::fuzzy_slope_bound_ed(sys.controller.fuzzy, i),  // global, and over B's box
                   magnitude_bound(sys, Quantity::LambdaSlope, i, h.in.box, Vec3<double>::Zero(), b, h.boxes));
  h.in.guess = 3.0 * sampled_torque_rate(sys, h.in.box);
  h.bound = hold_bound(sys, h.in, sets, sample_time, b);
  h.boxes += h.bound.boxes;
  if (h.bound.finite && !h.bound.consistent) {
    h.in.guess = 2.0 * h.bound.T;
    h.bound = hold_bound(sys, h.in, sets, sample_time, b);
    h.boxes += h.bound.boxes;
  }
  return h;
}

// The largest Ts: the linear estimate min_i η_i/ρ_i, checked (with its own hold) at 98 % of it and halved until
// it passes or falls to the study's Ts. A run left pending stops the walk (certify/shared_run.hpp).
std::pair<double, double> largest_sample_time(const proofs::ProofSystem& sys, const TrajectorySets& sets,
                                              double sample_time, HoldAtTs& h, const Budget& b, std::size_t mark) {
  double estimate = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i)
    estimate = std::min(estimate, (Interval(sets.settling.eta[i]) / Interval(h.bound.rho[i])).lower());
  double checked = h.bound.survives() ? sample_time : 0.0;
  for (double t = 0.98 * estimate; h.bound.survives() && t > sample_time && std::isfinite(t); t *= 0.5) {
    const HoldBound at = hold_bound(sys, h.in, sets, t, b);
    if (pending_runs(b) > mark) break;
    h.boxes += at.boxes;
    if (at.survives()) {
      checked = t;
      break;
    }
  }
  return {estimate, checked};
}

// eta^B > Ts rho_i for every joint: PASS certified; a bound that is not finite or not self-consistent, or a
// margin ≤ 0: INCONCLUSIVE (a sufficient condition, never a FAIL).
void judge_hold(Evidence& e, const proofs::ProofSystem& sys, const TrajectorySets& sets, double sample_time,
                HoldAtTs& h, const Budget& b, std::size_t mark) {
  const HoldBound& at_ts = h.bound;
  if (!h.in.mass.ok || !h.in.slope.allFinite() || !at_ts.finite) {
    e.verdict = Verdict::Inconclusive;
    e.notes.push_back("M, M^-1, their rate or the rates along the motion have no finite enclosure over B's box");
    return;
  }
  if (!at_ts.consistent) {
    e.verdict = Verdict::Inconclusive;
    e.worst_label = "largest proven sup |taudot_j| / the hold size assumed (<= 1 needed)";
    e.worst = (at_ts.T.array() / h.in.guess.array()).maxCoeff();
    e.notes.push_back("the hold's assumed size is not self-consistent at this Ts: the proven sup |taudot| " +
                      vec_text(at_ts.T) + " exceeds the assumed " + vec_text(h.in.guess) +
                      " (3 x the sampled largest, then 2 x the proven)");
    return;
  }
  const auto [estimate, checked] = largest_sample_time(sys, sets, sample_time, h, b, mark);
  e.figures["ts_max_estimate"] = estimate;
  e.figures["ts_max_checked"] = checked;
  e.worst_label = "least margin eta_i^B - Ts rho_i at the study's Ts";
  e.worst = at_ts.margin.minCoeff();
  std::ostringstream n;
  n.precision(6);
  n << "Ts = " << sample_time << " s: margins eta^B - Ts rho = " << vec_text(at_ts.margin)
    << " (eta^B = " << vec_text(sets.settling.eta) << ", Ts rho = " << vec_text(sample_time * at_ts.rho)
    << "); largest Ts: estimate " << estimate << " s, checked " << checked << " s";
  e.notes.push_back(n.str());
  if (at_ts.survives()) {
    e.verdict = Verdict::Pass;
    e.strength = Strength::Certified;
  } else {
    e.verdict = Verdict::Inconclusive;
    e.notes.push_back(
        "the margin is not positive for every joint: the hold is not shown harmless at this Ts "
        "(a sufficient condition, so not a FAIL)");
  }
}

}  // namespace

Evidence sampled_data_certificate(const proofs::ProofSystem& sys, const CertifyConfig& config,
                                  const TrajectorySets& sets, double sample_time, bool continuous,
                                  const ProgressFn& box_progress, proofs::SearchLedger* ledger,
                                  ProofRecorder* recorder) {
  Evidence e = sampled_evidence(sys, sample_time);
  if (!(sets.set_certified && sets.settling.eta.allFinite())) {
    e.verdict = Verdict::Inconclusive;
    e.notes.push_back("no certified sliding rate over B (R.invariant, R.settling): not attempted");
    return e;
  }
  for (int i = 0; i < 3; ++i) e.figures[joint_key("eta_set", i)] = sets.settling.eta[i];
  if (continuous) {
    e.verdict = Verdict::Pass;
    e.strength = Strength::Certified;
    e.worst_label = "least proven eta_i^B (no hold)";
    e.worst = sets.settling.eta.minCoeff();
    e.notes.push_back("continuous-time controller (integrator.mode = continuous): no hold, the margin is eta^B itself");
    return e;
  }
  if (!structured_rate_applies(sys)) {
    e.verdict = Verdict::Inconclusive;
    e.notes.push_back(
        "needs the structured closed loop (plant = nominal model up to the deviated parameters, derived law): not "
        "attempted");
    return e;
  }
  Budget b = budget_of(config, box_progress, ledger);
  b.recorder = recorder;
  b.certificate = "R.sampled";
  const std::size_t mark = pending_runs(b);
  HoldAtTs h = hold_at_sample_time(sys, sets, sample_time, b);
  if (pending_runs(b) > mark) return e;  // the largest Ts depends on every bound so far
  for (int i = 0; i < 3; ++i) {
    e.figures[joint_key("hold_guess_taudot", i)] = h.in.guess[i];
    e.figures[joint_key("taudot_max", i)] = h.bound.T[i];
    e.figures[joint_key("scaled_taudot_max", i)] = h.bound.R[i];
    e.figures[joint_key("sdot_max", i)] = h.bound.sdot[i];
    e.figures[joint_key("lambda_slope_ed", i)] = h.in.slope[i];
    e.figures[joint_key("rho", i)] = h.bound.rho[i];
    e.figures[joint_key("margin", i)] = h.bound.margin[i];
  }
  judge_hold(e, sys, sets, sample_time, h, b, mark);
  e.samples = h.boxes;
  e.figures["boxes"] = static_cast<double>(h.boxes);
  e.notes.push_back(
      "scope: B's trajectory class with zero jerk of the reference (at the largest scale: constant targets), "
      "f_ext held within the region's bound; argument: at a first exit from B the path had been in B, "
      "where |tau(t_k) - tau(t)| <= Ts sup|taudot|, so the s-faces stay inward (the e-faces do not "
      "depend on tau)");
  return e;
}

}  // namespace afsmc::certify
