#include "campaign/claims.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "campaign/groups.hpp"
#include "common/special_values.hpp"
#include "common/text_format.hpp"
#include "control/law_registry.hpp"

namespace afsmc::campaign {
namespace {

// The run of `controller` on the scenario named `scenario`.
const ScenarioRun* first_run(const Results& r, const std::string& controller, const std::string& scenario) {
  for (const auto& run : r.runs)
    if (run.controller == controller && run.scenario == scenario) return &run;
  return nullptr;
}

// The name of the first scenario reproducing the given Section 4 figures, or "".
std::string scenario_for(const Results& r, const std::string& figures) {
  for (const auto& run : r.runs)
    if (run.paper_figures == figures) return run.scenario;
  return "";
}

// Runs that failed for lack of knowledge (the integrator gave up) make a claim INCONCLUSIVE, not FAIL.
bool integrator_gave_up(const ScenarioRun& run) {
  return !run.ok && run.status == sim::to_string(sim::RunStatus::IntegratorError);
}

Evidence missing(Evidence e, const std::string& what) {
  e.verdict = Verdict::Inconclusive;
  e.worst = kNaN;
  e.notes.push_back("not judged: " + what);
  return e;
}

// The claims are judged on simulated runs (claim.stable also on the obligations), each with what it measures and
// the bound it is held to.
Evidence simulated_evidence(std::string id, std::string equation, PaperItems paper_items, std::string claim,
                            std::string worst_label = "", double tolerance = 0.0) {
  Evidence e = make_evidence(std::move(id), std::move(equation), std::move(paper_items), std::move(claim));
  e.strength = Strength::Simulated;
  e.worst_label = std::move(worst_label);
  e.tolerance = tolerance;
  return e;
}

// A claim decided by another check: its verdict, scope and worst value, with that check's notes after `decided_by`.
void adopt_decision(Evidence& claim, const Evidence& from, const std::string& decided_by) {
  claim.verdict = from.verdict;
  claim.region = from.region;
  claim.samples = from.samples;
  claim.seed = from.seed;
  claim.worst_label = from.worst_label;
  claim.worst = from.worst;
  claim.tolerance = from.tolerance;
  claim.notes.push_back(decided_by);
  for (const auto& n : from.notes) claim.notes.push_back(n);
}

std::string joint(int i) { return "joint" + std::to_string(i + 1); }

// Records `values` as figures `figure`<joint> and returns the largest values_i / scale_i; NaN once one is NaN.
double worst_over_joints(Evidence& e, const std::string& figure, const Vec3<double>& values,
                         const Vec3<double>& scale = Vec3<double>::Ones()) {
  double worst = 0.0;
  for (int i = 0; i < 3; ++i) {
    e.figures[figure + joint(i)] = values[i];
    worst = std::isnan(values[i]) ? values[i] : std::max(worst, values[i] / scale[i]);
  }
  return worst;
}

// A run's metrics bound nothing when the run did not end: INCONCLUSIVE when the integrator gave up, FAIL when
// the loop failed; otherwise `judged`.
Verdict run_verdict(const ScenarioRun& run, Verdict judged) {
  if (integrator_gave_up(run)) return Verdict::Inconclusive;
  return run.ok ? judged : Verdict::Fail;
}

// The per-joint metric `m` of a run.
template <class Field>
Vec3<double> joint_metric(const ScenarioRun& run, Field m) {
  Vec3<double> v;
  for (int i = 0; i < 3; ++i) v[i] = run.metrics.joint[static_cast<std::size_t>(i)].*m;
  return v;
}

const Evidence* tuning_evidence(const Results& r, const std::string& id) {
  if (const EvidenceGroup* g = r.group(groups::kTuning))
    for (const auto& e : g->items)
      if (e.id == id) return &e;
  return nullptr;
}

// Section 4's claims over the parameters the paper leaves unstated (group "tuning", tuning_evidence.hpp): does
// any tuning in the searched space meet them, and does the AFSMC settle faster than the baselines searched
// under the same actuator limit and budget.
std::vector<Evidence> tuning_claims(const Results& r, const ClaimSettings& c) {
  std::vector<Evidence> out;
  Evidence some = simulated_evidence("claim.section4_some_tuning", "Section 4, Figures 3-6", {},
                                     "Section 4's claims (settling within " + fmt_num(c.settling_limit) +
                                         " s on every scenario, no overshoot, bounded torque) hold for some tuning of "
                                         "the unstated parameters (AFSMC, searched)");
  const Evidence* afsmc = tuning_evidence(r, "tuning.afsmc");
  if (!afsmc) {
    out.push_back(missing(std::move(some), "the tuning search did not run (afsmc tune; group tuning)"));
  } else {
    adopt_decision(some, *afsmc, "decided by tuning.afsmc (section Tuning search)");
    some.strength = afsmc->strength;
    for (const char* k : {"best_peak_ratio", "best_peak_torque_joint1", "best_peak_torque_joint2",
                          "best_peak_torque_joint3", "feasible", "evaluations"})
      if (afsmc->figures.count(k)) some.figures[k] = afsmc->figures.at(k);
    out.push_back(std::move(some));
  }
  Evidence better = simulated_evidence(
      "claim.better_tuned_equal_limits", "Section 5", {PaperItem::Section5},
      "\"better ... compared to conventional control methods\" with every controller tuned by the same search and "
      "budget under the same actuator limit: the AFSMC's fastest worst-joint settling time found is lower than that "
      "of the constant-lambda SMC and of computed-torque PD",
      "fastest settling found: AFSMC / best baseline", 1.0);
  const Evidence* smc = tuning_evidence(r, "tuning.smc");
  const Evidence* ctc = tuning_evidence(r, "tuning.ctc");
  if (!afsmc || !smc || !ctc) {
    out.push_back(missing(std::move(better), "the tuning searches of the AFSMC, SMC and CTC did not all run"));
    return out;
  }
  better.region = "the searched spaces of the section Tuning search";
  better.samples = afsmc->samples + smc->samples + ctc->samples;
  better.figures["fastest_settling_afsmc"] = afsmc->worst;
  better.figures["fastest_settling_smc"] = smc->worst;
  better.figures["fastest_settling_ctc"] = ctc->worst;
  const double baseline = std::min(smc->worst, ctc->worst);
  better.worst = afsmc->worst / baseline;
  better.verdict = !std::isfinite(afsmc->worst) && !std::isfinite(baseline) ? Verdict::Inconclusive
                   : better.worst < 1.0                                     ? Verdict::Pass
                                                                            : Verdict::Fail;
  out.push_back(std::move(better));
  return out;
}

// Section 3: "This ensures V̇ < 0 for all s ≠ 0, confirming system stability via Lyapunov theory." Judged
// on the paper's scope (the fixed experiment errata.eq10.global); claim_stable_in_region judges the study's region.
Evidence claim_stable(const Results& r) {
  Evidence e = simulated_evidence("claim.stable", "Section 3, eq. (10)", {PaperItem::Eq10},
                                  "\"This ensures dV/dt < 0 for all s != 0, confirming system stability via "
                                  "Lyapunov theory\": (10) holds and dV/dt < 0 for every s != 0, on the model "
                                  "workspace (the paper's scope)");
  e.strength = Strength::Sampled;
  const Evidence* global = nullptr;
  if (const EvidenceGroup* g = r.group(groups::kErrata))
    for (const auto& x : g->items)
      if (x.id == "errata.eq10.global") global = &x;
  if (!global) return missing(std::move(e), "the experiment errata.eq10.global did not run");
  adopt_decision(e, *global, "decided by errata.eq10.global, independent of the study's region");
  e.counterexample = global->counterexample;
  e.figures = global->figures;
  return e;
}

Evidence claim_stable_in_region(const Results& r) {
  Evidence e = simulated_evidence("claim.stable_in_region", "Section 3 on the study's region", {},
                                  "what the study's region supports: the obligations O5-O10 hold over the region "
                                  "and V never increases outside the boundary layer in the AFSMC runs");
  e.strength = Strength::Searched;
  e.worst_label = "V increases outside the boundary layer, over the AFSMC runs";
  e.region = "the study's region";
  const EvidenceGroup* ob = r.group(groups::kObligations);
  Verdict v = ob ? overall(ob->items) : Verdict::Inconclusive;
  if (!ob) e.notes.push_back("the proof obligations were not run");
  else e.notes.push_back("obligations O5-O10: " + std::string(to_string(v)));
  int increases = 0, intervals = 0;
  std::size_t runs = 0;
  for (const auto& run : r.runs) {
    if (run.controller != "afsmc") continue;
    ++runs;
    increases += run.metrics.lyapunov_increases;
    intervals += run.metrics.lyapunov_intervals_outside;
    if (!run.ok) v = combine(v, integrator_gave_up(run) ? Verdict::Inconclusive : Verdict::Fail);
    e.figures["lyapunov_increases_" + run.scenario] = run.metrics.lyapunov_increases;
  }
  e.samples = static_cast<std::size_t>(intervals);
  e.worst = runs ? increases : kNaN;
  e.tolerance = 0.0;
  v = combine(v, judge(e.worst, 0.0, std::max<std::size_t>(e.samples, runs)));
  e.verdict = v;
  return e;
}

// Section 4: "errors approaching zero in under 0.5 seconds".
Evidence claim_settling(const ScenarioRun* constant, const ClaimSettings& c) {
  Evidence e = simulated_evidence("claim.settling", "Section 4, Figures 3-4", {PaperItem::Section4Constant},
                                  "\"errors approaching zero in under " + fmt_num(c.settling_limit) +
                                      " seconds\": every joint settles into its 2 % band within " +
                                      fmt_num(c.settling_limit) + " s (constant target, AFSMC)",
                                  "largest 2 % settling time over the joints [s] (inf: some joint never settled)",
                                  c.settling_limit);
  if (!constant) return missing(std::move(e), "no AFSMC run of a constant-target scenario");
  e.region = "scenario \"" + constant->scenario + "\"";
  e.samples = constant->series.size();
  Vec3<double> settling;
  for (int i = 0; i < 3; ++i) {
    const auto& j = constant->metrics.joint[static_cast<std::size_t>(i)];
    settling[i] = j.settled ? j.settling_time : std::numeric_limits<double>::infinity();  // never settled: inf
  }
  e.worst = worst_over_joints(e, "settling_time_", settling);
  const Verdict judged = std::isnan(e.worst)          ? Verdict::Inconclusive
                         : e.worst > c.settling_limit ? Verdict::Fail
                                                      : Verdict::Pass;
  e.verdict = run_verdict(*constant, judged);
  if (!constant->ok) e.notes.push_back("the run did not end ok: " + constant->message);
  return e;
}

// Section 4: "There is no overshoot".
Evidence claim_no_overshoot(const ScenarioRun* constant, const ClaimSettings& c) {
  Evidence e = simulated_evidence("claim.no_overshoot", "Section 4, Figures 3-4", {PaperItem::Section4Constant},
                                  "\"There is no overshoot\": no joint travels past its target by more than " +
                                      fmt_num(c.overshoot_limit_pct) + " % of its step (constant target, AFSMC)",
                                  "largest overshoot over the joints [% of the step]", c.overshoot_limit_pct);
  if (!constant) return missing(std::move(e), "no AFSMC run of a constant-target scenario");
  e.region = "scenario \"" + constant->scenario + "\"";
  e.samples = constant->series.size();
  e.worst = worst_over_joints(e, "overshoot_pct_", joint_metric(*constant, &sim::JointMetrics::overshoot_pct));
  e.verdict = run_verdict(*constant, judge(e.worst, c.overshoot_limit_pct, e.samples));
  return e;
}

// Robustness over random initial states, parameters and disturbances (Monte Carlo, controller under test).
Evidence claim_robust_monte_carlo(const Results& r, const ClaimSettings& c, const std::string& bound_text) {
  Evidence e =
      simulated_evidence("claim.robust_monte_carlo", "Section 5", {PaperItem::Section5},
                         "\"improves adaptability to uncertainties and enhances robustness against external "
                         "disturbances\": every Monte Carlo run ends ok with its final error within the "
                         "boundary-layer bound",
                         "largest ratio (worst final error over the runs) / bound_i; inf when a run failed", 1.0);
  const MonteCarloReport& mc = r.monte_carlo;
  if (!mc.ran || mc.summary.runs == 0) return missing(std::move(e), "the Monte Carlo campaign did not run");
  e.region = "Monte Carlo over scenario \"" + mc.scenario + "\" with the controller under test (" + r.controller +
             "); bound_i = " + bound_text;
  e.samples = static_cast<std::size_t>(mc.summary.runs);
  e.seed = mc.config.seed;
  double worst = mc.summary.failures > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  for (const auto& st : mc.summary.metrics) {
    if (st.name != "steady_state_error") continue;
    for (int i = 0; i < 3; ++i) {
      e.figures["max_steady_state_error_" + joint(i)] = st.max[static_cast<std::size_t>(i)];
      worst = std::max(worst, st.max[static_cast<std::size_t>(i)] / c.error_bound[i]);
    }
  }
  e.figures["runs_failed"] = mc.summary.failures;
  e.worst = worst;
  // A failed run breaks the promise (it is not a number that could not be computed).
  e.verdict = mc.summary.failures > 0 ? Verdict::Fail : judge(worst, 1.0, e.samples);
  return e;
}

// Section 4's "under 0.5 s" against physics, on the radial joint 3 where the model makes it exact: with
// M33 = m3, no coupling into M's third row, no gravity and no friction on q3 (checked on the study's plant),
// τ3 = m3 q̈3 − m3 (q3 + c3) θ̇1². An outward rest-to-rest move of d in T must brake at |q̈3| ≥ 2d/T² at some
// instant (even after an instant start, cruising then braking at A covers at most A T²/2), and the centrifugal
// term only adds to that braking force, so |τ3| ≥ 2 m3 d/T²; a symmetric bang-bang move needs 4 m3 d/T².
// PASS: the study's actuators allow it (a FAIL of the claim then rests on the tuning, which the paper never
// states); FAIL: no controller meets it within them; INCONCLUSIVE: the model is not of that form.
Evidence claim_settling_feasibility(const Results& r, const ScenarioRun* constant, const ClaimSettings& c) {
  Evidence e = make_evidence("claim.settling_feasibility", "Section 4, Figures 3-4", {PaperItem::Section4Constant},
                             "settling in " + fmt_num(c.settling_limit) +
                                 " s is feasible within the actuators' limits: an outward rest-to-rest move of joint "
                                 "3's step in that time needs |tau_3| >= 2 m3 d / T^2 (4 m3 d / T^2 bang-bang)");
  e.strength = Strength::Fact;
  e.worst_label = "force joint 3's braking needs (2 m3 d / T^2) / its actuator limit";
  e.tolerance = 1.0;
  if (!constant || constant->series.empty()) return missing(std::move(e), "no AFSMC run of a constant-target scenario");
  const model::Model<double> plant(r.study.plant.variant, r.study.plant.params);
  const auto& p = r.study.plant.params;
  const Vec3<double> q_start = constant->series.front().q, q_target = constant->series.front().q_des;
  const double d = q_target[2] - q_start[2], T = c.settling_limit;
  bool exact = d > 0 && p.viscous[2] == 0 && p.coulomb[2] == 0 && std::min(q_start[2], q_target[2]) + p.c3 >= 0;
  for (const Vec3<double>& q : {q_start, q_target}) {
    const Mat3<double> M = plant.M(q);
    exact = exact && M(2, 2) == p.m3 && M(2, 0) == 0 && M(2, 1) == 0 && plant.G(q)[2] == 0;
  }
  e.samples = 1;
  e.region = "scenario \"" + constant->scenario + "\", joint 3 from " + fmt_num(q_start[2]) + " to " +
             fmt_num(q_target[2]) + " m";
  if (!exact)
    return missing(std::move(e),
                   "the bound needs an outward move on a frictionless radial axis with M33 = m3 and "
                   "no gravity or inertial coupling on it; the study's plant is not of that form");
  const double braking = 2 * p.m3 * d / (T * T), bang_bang = 2 * braking;
  const double limit = r.study.plant.torque_limit[2];
  e.figures["braking_force_needed"] = braking;
  e.figures["bang_bang_force"] = bang_bang;
  e.figures["torque_limit_joint3"] = limit;
  e.figures["afsmc_peak_torque_joint3"] = constant->metrics.joint[2].peak_torque;
  e.worst = braking / limit;
  e.verdict = braking <= limit ? Verdict::Pass : Verdict::Fail;
  const double peak = constant->metrics.joint[2].peak_torque;
  if (peak < braking)
    e.notes.push_back("the study's AFSMC run peaks at |tau_3| = " + fmt_num(peak) + " N, below the " +
                      fmt_num(braking) +
                      " N the move needs: at this tuning's torque the claim is out of reach whatever the law; at "
                      "gains the paper does not state it may be met (the tuning search)");
  return e;
}

// Tracking error bounds: constant (errors approach zero) and uncertain ("maintains low error").
Evidence error_claim(const Results& r, const ClaimSettings& c, const std::string& bound_text, const std::string& id,
                     const std::string& equation, const PaperItems& paper_items, const std::string& claim,
                     const std::string& scenario) {
  Evidence e = simulated_evidence(id, equation, paper_items, claim,
                                  "largest ratio (mean |e_i| over the last 10 % of the run) / bound_i", 1.0);
  const ScenarioRun* run = scenario.empty() ? nullptr : first_run(r, "afsmc", scenario);
  if (!run) return missing(std::move(e), "no AFSMC run of such a scenario");
  e.region = "scenario \"" + run->scenario + "\"; bound_i = " + bound_text;
  e.samples = run->series.size();
  e.worst = worst_over_joints(e, "steady_state_error_", joint_metric(*run, &sim::JointMetrics::steady_state_error),
                              c.error_bound);
  e.verdict = run_verdict(*run, judge(e.worst, 1.0, e.samples));
  e.notes.push_back("bound: the boundary-layer bound phi_i / lambda_min (at least 1e-3)");
  return e;
}

// Section 5 / abstract: "better ... compared to conventional control methods": with the configured actuators,
// and with every baseline limited to the AFSMC's own peak torque (equal actuator authority).
// The baselines of Section 5's comparison: smc, ctc, then the registered baselines (control/law.hpp) that ran.
std::vector<std::string> compared_baselines(const Results& r) {
  std::vector<std::string> out{"smc", "ctc"};
  for (control::ControllerKind k : control::registered_baselines()) {
    const std::string name = control::to_string(k);
    if (std::any_of(r.runs.begin(), r.runs.end(), [&](const ScenarioRun& run) { return run.controller == name; }))
      out.push_back(name);
  }
  return out;
}

// The report's line for a registered baseline (control/law.hpp): its traits' description.
std::string baseline_description(const std::string& name) {
  for (control::ControllerKind k : control::registered_baselines())
    if (name == control::to_string(k)) return control::law_traits(k)->description;
  return name;
}

std::string baseline_name(const std::string& baseline) {
  return baseline == "smc"   ? "conventional SMC (constant lambda)"
         : baseline == "ctc" ? "computed-torque PD"
                             : baseline_description(baseline);
}

// A difference in mean IAE within this fraction of the baseline's mean is a tie, not "better" nor "worse".
constexpr double kComparisonMateriality = 0.05;

// Section 5 over the Monte Carlo draws (campaign/monte_carlo_comparison.hpp), per joint on the relative mean
// difference d = (IAE(afsmc) - IAE(baseline)) / mean IAE(baseline) with its 95 % interval [lo, hi]: PASS when
// hi < 0 on every joint (better beyond the interval), FAIL when lo > the materiality on some joint (worse by
// more than a tie, beyond the interval), otherwise INCONCLUSIVE (a tie, or an interval that straddles).
Evidence monte_carlo_comparison_claim(const MonteCarloComparison& c) {
  Evidence e = simulated_evidence(
      "claim.better_than_" + c.baseline + "_monte_carlo", "Section 5", {PaperItem::Section5},
      "\"better trajectory accuracy, reduced tracking errors\" than " + baseline_name(c.baseline) +
          " over the Monte Carlo draws (every controller on the same draws, paired): the AFSMC's mean IAE lower on "
          "every joint beyond its 95 % interval; within +-" +
          fmt_num(100 * kComparisonMateriality) + " % of the baseline's mean IAE a difference is a tie",
      "largest lower end of the 95 % interval of the mean IAE difference / the baseline's mean IAE",
      kComparisonMateriality);
  e.samples = static_cast<std::size_t>(c.paired);
  e.region = "the Monte Carlo campaign's draws";
  double worst = -std::numeric_limits<double>::infinity();
  bool decided = c.paired >= 2 && c.failed == 0, better = true;
  for (int i = 0; i < 3; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const double base = c.mean_baseline[k];
    const double lo = (c.mean_difference[k] - c.half_width[k]) / base;
    const double hi = (c.mean_difference[k] + c.half_width[k]) / base;
    e.figures["relative_difference_lo_" + joint(i)] = lo;
    e.figures["relative_difference_hi_" + joint(i)] = hi;
    if (!(base > 0) || !std::isfinite(lo) || !std::isfinite(hi)) decided = false;
    worst = std::max(worst, lo);
    better = better && hi < 0;
  }
  e.worst = decided ? worst : kNaN;
  if (c.failed > 0) e.notes.push_back(std::to_string(c.failed) + " draws where a run did not end ok");
  e.verdict = !decided                         ? Verdict::Inconclusive
              : worst > kComparisonMateriality ? Verdict::Fail
              : better                         ? Verdict::Pass
                                               : Verdict::Inconclusive;
  if (decided && e.verdict == Verdict::Inconclusive)
    e.notes.push_back("a tie: no joint worse by more than the materiality, not better on every joint");
  return e;
}

Evidence comparison_claim(const Results& r, const std::string& baseline, const std::vector<ScenarioRun>& others,
                          bool equal_torque) {
  const std::string name = baseline_name(baseline);
  Evidence e = simulated_evidence(
      "claim.better_than_" + baseline + (equal_torque ? "_equal_torque" : ""), "Section 5", {PaperItem::Section5},
      "\"better trajectory accuracy, reduced tracking errors\" than " + name +
          (equal_torque ? " with its actuators limited to the AFSMC's own peak torque (equal actuator limits)" : "") +
          ": the AFSMC's IAE is lower on every joint of every scenario",
      "largest IAE(afsmc) / IAE(" + baseline + ") over scenarios and joints", 1.0);
  double worst = kNaN;
  std::size_t compared = 0;
  Verdict v = Verdict::Pass;
  for (const auto& run : r.runs) {
    if (run.controller != "afsmc") continue;
    const ScenarioRun* other = nullptr;
    for (const auto& o : others)
      if (o.controller == baseline && o.scenario == run.scenario) other = &o;
    if (!other) continue;
    if (!run.ok || !other->ok) {
      e.notes.push_back("scenario \"" + run.scenario + "\": afsmc " + run.status + ", " + baseline + " " +
                        other->status);
      if (!run.ok) v = combine(v, integrator_gave_up(run) ? Verdict::Inconclusive : Verdict::Fail);
      continue;
    }
    for (int i = 0; i < 3; ++i) {
      const double a = run.metrics.joint[static_cast<std::size_t>(i)].iae;
      const double b = other->metrics.joint[static_cast<std::size_t>(i)].iae;
      const double ratio = b > 0 ? a / b : (a > 0 ? std::numeric_limits<double>::infinity() : 1.0);
      e.figures["iae_ratio_" + run.scenario + "_" + joint(i)] = ratio;
      if (equal_torque) e.figures["torque_limit_" + run.scenario + "_" + joint(i)] = other->torque_limit[i];
      worst = std::isnan(worst) ? ratio : std::max(worst, ratio);
      ++compared;
    }
  }
  e.samples = compared;
  e.worst = worst;
  // "Lower on every joint": a ratio of exactly 1 is not better.
  e.verdict = combine(v, compared == 0 || !std::isfinite(worst) ? (compared ? Verdict::Fail : Verdict::Inconclusive)
                         : worst < 1.0                          ? Verdict::Pass
                                                                : Verdict::Fail);
  if (compared == 0) e.notes.push_back("not judged: no run of " + baseline + " to compare with");
  return e;
}

}  // namespace

ClaimSettings claim_settings(const study::Study& s) {
  ClaimSettings c;
  const auto& ctl = s.controller;
  const double lambda_min = ctl.kind == control::ControllerKind::Afsmc
                                ? *std::min_element(ctl.fuzzy.output.begin(), ctl.fuzzy.output.end())
                                : std::min({ctl.lambda[0], ctl.lambda[1], ctl.lambda[2]});
  for (int i = 0; i < 3; ++i) {
    const double phi = ctl.switching.kind == control::Switching::Sign ? 0.0 : ctl.switching.phi[i];
    c.error_bound[i] = std::max(1e-3, lambda_min > 0 ? phi / lambda_min : kNaN);
  }
  return c;
}

std::vector<Evidence> judge_claims(const Results& r, const ClaimSettings& c) {
  std::vector<Evidence> out;
  // The scenarios by their role: the constant target (Figures 3-4) and the uncertain trajectory (5-6).
  const std::string constant_name = scenario_for(r, "3-4"), uncertain_name = scenario_for(r, "5-6");
  const std::string bound_text = fmt_vec3(c.error_bound);

  out.push_back(claim_stable(r));
  out.push_back(claim_stable_in_region(r));

  const ScenarioRun* constant = constant_name.empty() ? nullptr : first_run(r, "afsmc", constant_name);
  out.push_back(claim_settling(constant, c));
  out.push_back(claim_settling_feasibility(r, constant, c));
  out.push_back(claim_no_overshoot(constant, c));
  out.push_back(error_claim(r, c, bound_text, "claim.errors_to_zero", "Section 4, Figures 3-4",
                            {PaperItem::Section4Constant},
                            "the tracking errors approach zero: their final level is within the boundary-layer bound "
                            "(constant target, AFSMC)",
                            constant_name));
  out.push_back(error_claim(r, c, bound_text, "claim.robust_uncertain", "Section 4, Figures 5-6",
                            {PaperItem::Section4Uncertain},
                            "\"The system maintains low error and high stability despite uncertainties and "
                            "disturbances\": the final tracking error stays within the boundary-layer bound "
                            "(uncertain trajectory with disturbance, AFSMC)",
                            uncertain_name));
  out.push_back(claim_robust_monte_carlo(r, c, bound_text));
  for (const std::string& baseline : compared_baselines(r)) out.push_back(comparison_claim(r, baseline, r.runs, false));
  for (const std::string& baseline : compared_baselines(r))
    out.push_back(comparison_claim(r, baseline, r.equal_torque_runs, true));
  // The Monte Carlo comparison's controller under test must be the paper's for a claim about it.
  if (r.controller == "afsmc")
    for (const MonteCarloComparison& m : r.monte_carlo_comparison) out.push_back(monte_carlo_comparison_claim(m));
  for (auto& e : tuning_claims(r, c)) out.push_back(std::move(e));
  return out;
}

}  // namespace afsmc::campaign
