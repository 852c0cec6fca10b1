#include "campaign/enclosures.hpp"

#include <cmath>

#include "campaign/claims.hpp"
#include "campaign/collect.hpp"
#include "campaign/gating_groups.hpp"
#include "campaign/groups.hpp"
#include "common/evidence_text.hpp"
#include "common/text_format.hpp"
#include "control/disturbance.hpp"
#include "enclose/study_loop.hpp"

namespace afsmc::campaign {
namespace {

const Evidence* find_in(const EvidenceGroup* g, const std::string& id) {
  if (!g) return nullptr;
  for (const auto& e : g->items)
    if (e.id == id) return &e;
  return nullptr;
}
Evidence* find_in(EvidenceGroup* g, const std::string& id) {
  if (!g) return nullptr;
  for (auto& e : g->items)
    if (e.id == id) return &e;
  return nullptr;
}

bool certified_pass(const Evidence* e) {
  return e && e->verdict == Verdict::Pass && e->strength == Strength::Certified;
}

// B as R.invariant certified it (scale 0 when it did not).
certify::TrajectorySet set_of(const Evidence* inv) {
  certify::TrajectorySet set;
  if (!certified_pass(inv)) return set;
  set.scale = figure_or_nan(inv, "scale");
  for (int i = 0; i < 3; ++i) {
    const std::string j = ".joint" + std::to_string(i + 1);
    set.epsilon[i] = figure_or_nan(inv, "epsilon" + j);
    set.sigma[i] = figure_or_nan(inv, "sigma" + j);
  }
  if (!set.epsilon.allFinite() || !set.sigma.allFinite()) set.scale = 0.0;
  return set;
}

// The simulated evidence `target` decided by the enclosure's `decided`: strength certified, the enclosure's
// verdict (said where it differs) and its figures beside the simulated ones.
void upgrade(Evidence& target, const Evidence& decided) {
  if (decided.strength != Strength::Certified || decided.verdict == Verdict::Inconclusive) return;
  if (decided.verdict != target.verdict)
    target.notes.push_back("the simulation said " + std::string(to_string(target.verdict)) +
                           "; the enclosure of the run decides " + to_string(decided.verdict));
  target.verdict = decided.verdict;
  target.strength = Strength::Certified;
  target.notes.push_back("certified by the run's enclosure (" + decided.id +
                         "; the true run of the sampled-data loop in exact arithmetic, " + decided.region +
                         "): " + figures_text(decided));
}

// The scenario's requirements ([requirements], what the gate asks of the simulated run) judged on the
// enclosure: PASS when every one is certified, FAIL when one is certified violated.
Evidence requirements_evidence(const Results& r, const RunEnclosure& run, const sim::Scenario& sc,
                               const std::string& scope) {
  const TrackingRequirement req = tracking_requirement(r.study, sc);
  enclose::ClaimThresholds th;
  th.settling_limit = req.limits.settling_time;
  th.overshoot_limit_pct = req.limits.overshoot;
  th.error_bound = req.limits.final_error;
  th.peak_torque = req.limits.peak_torque;
  Evidence e =
      make_evidence("enclose." + run.scenario + ".requirements", scenario_equation(sc), scenario_paper_items(sc),
                    "the scenario's requirements ([requirements]: final error, peak torque" +
                        std::string(req.step_response ? ", settling time, overshoot" : "") + ") hold on the true run");
  e.strength = Strength::Certified;
  e.region = scope;
  e.samples = run.result.samples.size();
  e.worst_label = "largest ratio (certified upper bound) / requirement over the metrics and joints";
  e.tolerance = 1.0;
  Verdict v = run.result.complete ? Verdict::Pass : Verdict::Inconclusive;
  double worst = 0.0;
  for (const Evidence& x : enclose::judge_enclosed_run(run.result, run.loop, th, enclose::SetToMeet{}, scope)) {
    const std::string what = x.id.substr(std::string("enclose.").size());
    if (what == "run" || what == "meets_set") continue;
    if (!req.step_response && (what == "settling" || what == "no_overshoot")) continue;
    v = combine(v, x.verdict);
    worst = std::max(worst, x.worst);
    e.figures[what] = x.worst;
  }
  e.worst = worst;
  e.verdict = v;
  return e;
}

}  // namespace

std::vector<RunEnclosure> enclose_scenario_runs(const study::Study& s) {
  std::vector<RunEnclosure> out;
  if (s.integrator.mode != sim::Mode::SampledData) return out;
  for (const sim::Scenario& sc : s.scenarios) {
    RunEnclosure e;
    e.scenario = sc.name;
    e.loop = enclose::loop_spec(s, sc);
    e.options.force = control::Disturbance(sc.disturbance).smooth_in_time() ? enclose::EnclosureOptions::Force::Signal
                                                                            : enclose::EnclosureOptions::Force::Bound;
    if (e.options.force == enclose::EnclosureOptions::Force::Bound)
      e.options.disturbance_bound = control::disturbance_bound(sc.disturbance);
    e.result = enclose::enclose_run(e.loop, e.options);
    out.push_back(std::move(e));
  }
  return out;
}

EnclosureSeries enclosure_series(const RunEnclosure& e) {
  EnclosureSeries s;
  s.scenario = e.scenario;
  s.complete = e.result.complete;
  for (const enclose::SampleEnclosure& x : e.result.samples) {
    s.t.push_back(x.t);
    for (int i = 0; i < 6; ++i) s.width[static_cast<std::size_t>(i)].push_back(boost::numeric::width(x.x[i]));
  }
  return s;
}

EvidenceGroup enclosure_group(const Results& r, const std::vector<RunEnclosure>& runs,
                              const EvidenceGroup* certificates) {
  EvidenceGroup g{groups::kEnclosures, "Validated enclosures of the scenario runs", false, {}};
  const certify::TrajectorySet set = set_of(find_in(certificates, "R.invariant"));
  const bool sampled = certified_pass(find_in(certificates, "R.sampled"));
  const ClaimSettings cs = claim_settings(r.study);
  for (const RunEnclosure& run : runs) {
    const sim::Scenario* sc = nullptr;
    for (const auto& x : r.study.scenarios)
      if (x.name == run.scenario) sc = &x;
    if (!sc) continue;
    enclose::ClaimThresholds th;
    th.settling_limit = Vec3<double>::Constant(cs.settling_limit);
    th.overshoot_limit_pct = Vec3<double>::Constant(cs.overshoot_limit_pct);
    th.error_bound = cs.error_bound;
    th.peak_torque = tracking_requirement(r.study, *sc).limits.peak_torque;
    const enclose::SetToMeet b =
        enclose::set_to_meet(set, set.scale > 0, sampled, r.study.region, run.loop, run.options);
    const std::string scope = enclose::enclosure_scope(run.loop, run.options);
    for (Evidence e : enclose::judge_enclosed_run(run.result, run.loop, th, b, scope, scenario_paper_items(*sc),
                                                  scenario_equation(*sc))) {
      e.id = "enclose." + run.scenario + e.id.substr(std::string("enclose").size());
      g.items.push_back(std::move(e));
    }
    g.items.push_back(requirements_evidence(r, run, *sc, scope));
  }
  return g;
}

void apply_enclosures(Results& r) {
  const EvidenceGroup* enc = r.group(groups::kEnclosures);
  if (!enc) return;
  if (EvidenceGroup* entries = r.group(groups::kEntryTimes))
    for (Evidence& e : entries->items) {
      const std::string scenario = e.id.substr(std::string("entry.").size());
      const Evidence* met = find_in(enc, "enclose." + scenario + ".meets_set");
      if (!certified_pass(met)) continue;
      e.strength = Strength::Certified;
      e.verdict = Verdict::Pass;
      e.worst = met->worst;
      e.figures["entry_time"] = met->worst;
      e.notes.clear();
      e.notes.push_back("certified by the run's enclosure (" + met->id +
                        "): the true run of the sampled-data loop "
                        "lies in B from t = " +
                        fmt_num(met->worst, 4) +
                        " s on; before that the enclosure itself bounds it, so convergence to the boundary layer is "
                        "certified from t = 0 (R.invariant, R.settling, the hold by R.sampled)");
    }
  // The gated scenario runs of the controller under test: certified where the enclosure decides every
  // requirement (or one violated).
  if (EvidenceGroup* scenarios = r.group(groups::kScenarios))
    for (Evidence& e : scenarios->items)
      for (const auto& sc : r.study.scenarios)
        if (e.id == "scenario." + sc.name + "." + r.controller)
          if (const Evidence* d = find_in(enc, "enclose." + sc.name + ".requirements")) upgrade(e, *d);
  if (r.controller != "afsmc") return;  // the claims are the paper's controller's
  EvidenceGroup* claims = r.group(groups::kClaims);
  if (!claims) return;
  const auto scenario_of = [&](const std::string& figures) {
    for (const auto& run : r.runs)
      if (run.paper_figures == figures) return run.scenario;
    return std::string();
  };
  const std::string constant = scenario_of("3-4"), uncertain = scenario_of("5-6");
  const std::pair<const char*, std::string> decided_by[] = {
      {"claim.settling", "enclose." + constant + ".settling"},
      {"claim.no_overshoot", "enclose." + constant + ".no_overshoot"},
      {"claim.errors_to_zero", "enclose." + constant + ".final_error"},
      {"claim.robust_uncertain", "enclose." + uncertain + ".final_error"},
  };
  for (const auto& [claim, by] : decided_by)
    if (Evidence* c = find_in(claims, claim))
      if (const Evidence* d = find_in(enc, by)) upgrade(*c, *d);
}

}  // namespace afsmc::campaign
