#include "campaign/collect.hpp"

#include <boost/math/special_functions/beta.hpp>
#include <chrono>
#include <cmath>
#include <functional>
#include <future>
#include <limits>
#include <mutex>
#include <optional>
#include <ostream>

#include "campaign/campaign.hpp"
#include "campaign/claims.hpp"
#include "campaign/enclosures.hpp"
#include "campaign/entry_times.hpp"
#include "campaign/errata_experiments.hpp"
#include "campaign/gating_groups.hpp"
#include "campaign/groups.hpp"
#include "campaign/monte_carlo_comparison.hpp"
#include "campaign/provenance.hpp"
#include "campaign/tuning_evidence.hpp"
#include "common/errors.hpp"
#include "common/special_values.hpp"
#include "common/text_format.hpp"
#include "control/compute_control.hpp"
#include "control/controller_config.hpp"
#include "control/validate.hpp"
#include "model/structural_checks.hpp"
#include "proofs/obligations.hpp"
#include "proofs/prove.hpp"
#include "properties/properties.hpp"
#include "simulation/monte_carlo.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"

namespace afsmc::campaign {
namespace {

using Clock = std::chrono::steady_clock;

using Say = std::function<void(const std::string&)>;

// Times one step of collect() and announces it on the progress stream.
class StepTimer {
 public:
  StepTimer(Timings& t, const Say& say) : t_(t), say_(say) {}
  template <class F>
  auto operator()(const std::string& name, F&& f) {
    if (say_) say_("afsmc: " + name + " ...");
    const auto start = Clock::now();
    if constexpr (std::is_void_v<decltype(f())>) {
      f();
      record(name, start);
    } else {
      auto r = f();
      record(name, start);
      return r;
    }
  }

 private:
  void record(const std::string& name, Clock::time_point start) {
    t_.steps.emplace_back(name, std::chrono::duration<double>(Clock::now() - start).count());
  }
  Timings& t_;
  const Say& say_;
};

// The upper end of the two-sided 95 % Clopper-Pearson interval for a rate of k in n.
double clopper_pearson_upper(int k, int n) {
  if (n <= 0) return std::numeric_limits<double>::quiet_NaN();
  if (k >= n) return 1.0;
  return boost::math::ibeta_inv(static_cast<double>(k + 1), static_cast<double>(n - k), 0.975);
}

Evidence monte_carlo_evidence_impl(const MonteCarloReport& mc) {
  Evidence e = make_evidence("monte_carlo.completed", "Section 5: robustness", {PaperItem::Section5},
                             "every Monte Carlo run (random initial state, plant parameters, disturbance) reaches "
                             "its end without divergence or a refused model");
  e.region = "scenario \"" + mc.scenario + "\", " + std::to_string(mc.config.runs) + " runs, q0 spread " +
             fmt_vec({mc.config.q0_spread[0], mc.config.q0_spread[1], mc.config.q0_spread[2]}) +
             ", plant parameters x(1 +/- " + fmt_num(mc.config.parameter_deviation) + ")" +
             (mc.config.random_disturbance ? ", noise disturbance" : "");
  e.seed = mc.config.seed;
  e.strength = Strength::Simulated;
  e.samples = static_cast<std::size_t>(mc.summary.runs);
  e.worst_label = "runs that did not end ok";
  e.worst = mc.summary.failures;
  e.tolerance = 0.0;
  e.figures["runs_complete"] = mc.summary.complete;
  const double upper = clopper_pearson_upper(mc.summary.failures, mc.summary.runs);
  e.figures["failure_rate_upper_95"] = upper;
  if (mc.summary.runs > 0)
    e.notes.push_back(std::to_string(mc.summary.failures) + " of " + std::to_string(mc.summary.runs) +
                      " runs failed: the failure rate over this campaign's distribution is below " +
                      fmt_num(100 * upper, 3) +
                      " % (Clopper-Pearson 95 % upper bound); it says nothing about states outside that distribution");
  e.figures["runs_lyapunov_monotone"] = mc.summary.lyapunov_monotone;
  for (const auto& [status, n] : mc.summary.by_status) e.figures["status_" + status] = n;
  e.verdict = judge(e.worst, e.tolerance, e.samples);
  // A run that ended in an integrator error, a NaN or an exception says nothing about the loop: when no
  // other run failed, the campaign is unknown, not failed (and never passed).
  int unknown = 0;
  for (const auto status : {sim::RunStatus::IntegratorError, sim::RunStatus::NonFinite,
                            sim::RunStatus::MassMatrixNonFinite, sim::RunStatus::Exception}) {
    const auto it = mc.summary.by_status.find(sim::to_string(status));
    if (it != mc.summary.by_status.end()) unknown += it->second;
  }
  if (e.verdict == Verdict::Fail && unknown >= mc.summary.failures) e.verdict = Verdict::Inconclusive;
  for (const auto& f : mc.failures) e.notes.push_back(f);
  return e;
}

Reproducibility reproducibility(const study::Study& loaded, const study::Study& run, const CollectOptions& o,
                                const std::vector<std::string>& changes) {
  Reproducibility r;
  r.study_name = loaded.name;
  r.config_source = o.config_source;
  r.config_hash = fnv1a64_hex(study::to_toml(loaded));
  r.effective_hash = fnv1a64_hex(study::to_toml(run));
  r.quick = o.quick;
  r.effective_changes = changes;
  r.seeds["proof.seed"] = run.proof.seed;
  r.seeds["properties.seed"] = run.properties.seed;
  r.seeds["monte_carlo.seed"] = run.monte_carlo.seed;
  for (const auto& sc : run.scenarios) {
    r.seeds["scenarios." + sc.name + ".trajectory.seed"] = sc.trajectory.seed;
    r.seeds["scenarios." + sc.name + ".disturbance.seed"] = sc.disturbance.seed;
  }
  r.versions = library_versions();
  r.afsmc_version = afsmc_version();
  r.git_commit = recorded_git_commit(o);
  return r;
}

properties::SuiteEvidence property_suite_from_units(const study::Study& s, const CampaignUnits& units) {
  properties::SuiteEvidence out;
  for (const auto& p : properties::make_suite(properties::suite_config(s))) {
    PropertyUnit u = property_unit_of(s, p, units);
    (u.gating ? out.gating : out.claims).push_back(std::move(u.evidence));
  }
  return out;
}

std::vector<sim::MonteCarloRun> monte_carlo_runs_from_units(const study::Study& s, const CampaignUnits& units) {
  std::vector<sim::MonteCarloRun> runs;
  for (int i = 0; i < s.monte_carlo.runs; ++i) {
    const std::string key = monte_carlo_unit_key(i);
    runs.push_back(monte_carlo_run_from_json(unit_data(units, key), key));
    if (runs.back().index != i) throw InputError("units." + key + ".index", "is " + std::to_string(runs.back().index));
  }
  return runs;
}

}  // namespace

Evidence monte_carlo_evidence(const MonteCarloReport& mc) { return monte_carlo_evidence_impl(mc); }

std::string recorded_git_commit(const CollectOptions& o) {
  if (o.git_commit) return *o.git_commit;
  return o.record_git_commit ? git_commit() : "not recorded (see the header of this report)";
}

std::vector<control::ControllerKind> compared_kinds(const control::ControllerConfig& c) {
  std::vector<control::ControllerKind> kinds{control::ControllerKind::Afsmc, control::ControllerKind::Smc,
                                             control::ControllerKind::Ctc};
  for (control::ControllerKind k : control::registered_baselines())
    if (!control::baseline_refused(c, k)) kinds.push_back(k);
  if (std::find(kinds.begin(), kinds.end(), c.kind) == kinds.end()) kinds.push_back(c.kind);
  return kinds;
}

std::vector<EvidenceGroup> reference_model_groups(const study::Study& s) {
  // The errata of eq. (2) are about the equation, so its references are checked over the workspace it is
  // meant for, whatever region the study's proofs ask about.
  return {
      {groups::kPrintedReference, "Reference: eq. (2) as printed, over the model workspace", false,
       model_checks(model::Model<double>(model::Variant::Printed, s.plant.params), s, "reference", model::StateBox{})},
      {groups::kLagrangianReference, "Reference: the consistent (lagrangian) model, over the model workspace", false,
       model_checks(model::Model<double>(model::Variant::Lagrangian, s.plant.params), s, "reference",
                    model::StateBox{})}};
}

TrackingRequirement tracking_requirement(const study::Study& s, const sim::Scenario& sc) {
  return TrackingRequirement{study::requirement_of(s, sc.name),
                             sc.trajectory.kind == control::TrajectoryKind::Constant};
}

namespace {

// One metric of a run against its bound per joint: the ratio metric / bound enters the evidence's worst.
struct RequiredMetric {
  const char* name;  // the figure's stem, e.g. "final_error"
  const char* what;  // in words, for the claim and the notes
  const char* unit;
  Vec3<double> bound;
};

std::vector<RequiredMetric> required_metrics(const TrackingRequirement& req) {
  std::vector<RequiredMetric> m{
      {"final_error", "final |e_i| (mean over the last 10 % of the run)", "rad, m, m", req.limits.final_error},
      {"peak_torque", "peak |tau_i|", "N m, N, N", req.limits.peak_torque}};
  if (req.step_response) {
    m.push_back({"settling_time", "2 % settling time", "s", req.limits.settling_time});
    m.push_back({"overshoot_pct", "overshoot", "% of the step", req.limits.overshoot});
  }
  std::erase_if(m, [](const RequiredMetric& r) { return !(r.bound.minCoeff() < kInf); });  // nothing required
  return m;
}

double metric_of(const sim::JointMetrics& j, const std::string& name) {
  if (name == "final_error") return j.steady_state_error;
  if (name == "peak_torque") return j.peak_torque;
  if (name == "settling_time") return j.settled ? j.settling_time : kInf;  // never settled: beyond every bound
  return j.overshoot_pct;
}

}  // namespace

Evidence scenario_evidence(const ScenarioRun& run, const std::string& equation, const PaperItems& paper_items) {
  TrackingRequirement none;
  const Vec3<double> any = Vec3<double>::Constant(kInf);
  none.limits = study::Requirement{any, any, any, any};
  return scenario_evidence(run, equation, paper_items, none);
}

Evidence scenario_evidence(const ScenarioRun& run, const std::string& equation, const PaperItems& paper_items,
                           const TrackingRequirement& req) {
  const std::vector<RequiredMetric> metrics = required_metrics(req);
  std::string required;
  for (const auto& m : metrics)
    required += std::string(required.empty() ? "" : ", ") + m.what + " <= " + fmt_vec3(m.bound) + " [" + m.unit + "]";
  Evidence e = make_evidence("scenario." + run.scenario + "." + run.controller, equation, paper_items,
                             "the closed loop of scenario \"" + run.scenario + "\" under " + run.controller +
                                 " runs to its end (no divergence, no refused mass matrix, no NaN)" +
                                 (metrics.empty() ? "" : " and meets the study's requirements: " + required));
  e.region = "scenario \"" + run.scenario + "\"";
  e.strength = Strength::Simulated;
  e.samples = run.series.size();
  e.solver_status.push_back(run.status);
  e.notes.push_back(run.message);
  e.figures["end_time"] = run.end_time;
  const bool ended_ok = run.ok && run.metrics.complete;
  if (metrics.empty()) {
    e.worst_label = "simulated time reached [s]";
    e.worst = run.end_time;
  } else {
    // The largest metric / bound over the required metrics and joints.
    e.worst_label =
        "largest metric / its required bound over the joints ([requirements]; a joint that never "
        "settled counts as inf)";
    e.tolerance = 1.0;
    double worst = 0.0;
    for (const auto& m : metrics)
      for (int i = 0; i < 3; ++i) {
        const auto& j = run.metrics.joint[static_cast<std::size_t>(i)];
        const double value = metric_of(j, m.name), bound = m.bound[i];
        const std::string joint = "_joint" + std::to_string(i + 1);
        e.figures[std::string(m.name) + joint] = std::isinf(value) ? std::nan("") : value;
        e.figures[std::string("required_") + m.name + joint] = bound;
        if (!(bound < kInf)) continue;
        const double ratio = value / bound;
        worst = std::isnan(ratio) || std::isnan(worst) ? std::nan("") : std::max(worst, ratio);
        if (ratio > 1.0)
          e.notes.push_back("joint " + std::to_string(i + 1) + ": " + m.what + " " +
                            (std::isinf(value) ? std::string("never reached") : fmt_num(value)) + " > required " +
                            fmt_num(bound) + " [" + m.unit + "]");
      }
    e.worst = ended_ok ? worst : std::nan("");
  }
  const bool unknown = run.status == sim::to_string(sim::RunStatus::IntegratorError) ||
                       run.status == sim::to_string(sim::RunStatus::NonFinite) ||
                       run.status == sim::to_string(sim::RunStatus::MassMatrixNonFinite) ||
                       run.status == sim::to_string(sim::RunStatus::Exception);
  if (unknown) e.verdict = Verdict::Inconclusive;  // nothing is known about the loop
  else if (!ended_ok) e.verdict = Verdict::Fail;
  else if (metrics.empty()) e.verdict = Verdict::Pass;
  else e.verdict = std::isnan(e.worst) ? Verdict::Inconclusive : e.worst <= 1.0 ? Verdict::Pass : Verdict::Fail;
  if (!run.series.empty()) {
    const auto& last = run.series.back();
    e.counterexample["t"] = {last.t};
    e.counterexample["q"] = {last.q[0], last.q[1], last.q[2]};
    e.counterexample["qd"] = {last.qd[0], last.qd[1], last.qd[2]};
  }
  return e;
}

study::Study quick_study(const study::Study& s, std::vector<std::string>* changes) {
  study::Study q = s;
  auto cap = [&](auto& field, auto limit, const char* key) {
    if (field > limit) {
      if (changes) changes->push_back(std::string(key) + ": " + std::to_string(field) + " -> " + std::to_string(limit));
      field = limit;
    }
  };
  cap(q.proof.starts, 1, "proof.starts");
  cap(q.proof.samples, 512, "proof.samples");
  cap(q.properties.cases, 20, "properties.cases");
  cap(q.monte_carlo.runs, 64, "monte_carlo.runs");  // 0 failures in 64: rate < 5.6 % (95 %), still informative
  // The tuning search keeps its full budget (≈ 17 s for the three searches and the sweeps on 2 cores): at 64
  // evaluations it found no AFSMC tuning that its full budget finds, so a capped citation would say less.
  return q;
}

namespace {

// One writer at a time on the progress stream, whichever thread: the stage lines, and the counts' line,
// cleared before each stage line; `detail`: every search of the obligations and the certificate being made.
class ProgressSinks {
 public:
  explicit ProgressSinks(const CollectOptions& o) {
    if (o.progress)
      say = [this, &o](const std::string& line) {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (o.counts) o.counts("", "", 0, 0);
        *o.progress << line << std::endl;
      };
    if (o.counts)
      counts = [this, &o](const std::string& stage, const char* unit, std::size_t done, std::size_t total) {
        const std::lock_guard<std::mutex> lock(mutex_);
        o.counts(stage, unit, done, total);
      };
    if (say && o.detailed_progress) detail = [this](const std::string& m) { say("afsmc:   " + m); };
  }
  ProgressSinks(const ProgressSinks&) = delete;
  ProgressSinks& operator=(const ProgressSinks&) = delete;
  Say say;
  ProgressFn counts;
  proofs::Progress detail;

 private:
  std::mutex mutex_;
};

// What a merged campaign's units stand in for (CollectOptions::units): the proof chain, the trajectory sets,
// the properties and Monte Carlo; partial units for those they hold.
struct GivenUnits {
  explicit GivenUnits(const CollectOptions& o) : units(o.units), all(o.units && !o.units->partial) {
    if (has(kProofChainUnit)) chain = proof_chain_from_json(unit_data(*units, kProofChainUnit));
  }
  bool has(const char* key) const { return units && (!units->partial || units->data.count(key) > 0); }
  const CampaignUnits* units;
  bool all;
  std::optional<ProofChain> chain;
};

// The proof chain beside the other steps: the obligations (Ipopt: the longest step) in a thread of their own
// with the certificates C.* after them (they need the searched constants), the trajectory sets R.* in another
// from the start (they need only the study). The other steps use neither Ipopt nor anything these touch; every
// step fills its own variables and the groups are assembled in a fixed order afterwards, so the results do not
// depend on the scheduling.
struct ProofChainRun {
  Timings proof_timing, trajectory_timing;
  std::future<EvidenceGroup> obligations;
  std::future<std::vector<Evidence>> trajectory_sets;
  std::future<std::pair<EvidenceGroup, std::optional<EvidenceGroup>>> certificates;
};

void start_proof_chain(ProofChainRun& run, const study::Study& s, const CollectOptions& o, const GivenUnits& given,
                       const ProgressSinks& p) {
  const std::launch policy = o.parallel ? std::launch::async : std::launch::deferred;
  run.obligations = std::async(policy, [&] {
    StepTimer step(run.proof_timing, p.say);
    return step("proof obligations", [&] {
      if (given.chain) return given.chain->obligations;
      return obligations_group(s, p.detail, p.counts, o.workers);
    });
  });
  run.trajectory_sets = std::async(policy, [&] {
    if (given.has(kTrajectorySetsUnit)) return trajectory_sets_from_json(unit_data(*given.units, kTrajectorySetsUnit));
    StepTimer step(run.trajectory_timing, p.say);
    if (!trajectory_sets_run(s, o)) return std::vector<Evidence>{};  // no stage line for a step that does not run
    return step("certified trajectory sets", [&] { return trajectory_certificates(s, o, p.detail, p.counts); });
  });
  run.certificates = std::async(policy, [&] {
    EvidenceGroup ob = run.obligations.get();
    std::optional<EvidenceGroup> certs;
    if (given.chain) {
      certs = given.chain->certificates;
    } else if (o.certificates && ob.gating) {
      StepTimer step(run.proof_timing, p.say);
      certs = step("certified enclosures", [&] { return certificates_group(s, o, ob, p.detail, p.counts); });
    }
    return std::make_pair(std::move(ob), std::move(certs));
  });
}

void describe_study(Results& r, const study::Study& loaded, const study::Study& s, const CollectOptions& o,
                    const std::vector<std::string>& changes) {
  r.study = s;
  r.study_name = s.name;
  r.study_description = s.description;
  r.controller = control::to_string(s.controller.kind);
  r.law = control::to_string(s.controller.law);
  r.switching = control::to_string(s.controller.switching.kind);
  r.plant_variant = model::to_string(s.plant.variant);
  r.nominal_variant = model::to_string(s.controller.nominal_variant);
  r.repro = reproducibility(loaded, s, o, changes);
}

properties::SuiteEvidence property_suite(const study::Study& s, const GivenUnits& given, const ProgressFn& counts) {
  if (given.all) return property_suite_from_units(s, *given.units);
  properties::SuiteProgress started;
  if (counts)
    started = [&](std::size_t k, std::size_t n, const std::string&) { counts("property suite", "properties", k, n); };
  properties::SuiteEvidence e = properties::run_property_suite(s, s.properties.cases, s.properties.seed, 0, started);
  const std::size_t n = e.gating.size() + e.claims.size();
  if (counts && n > 0) counts("property suite", "properties", n, n);  // the suite's end
  return e;
}

// Every scenario under every compared controller (r.runs), then the baselines at the AFSMC's actuator authority
// (r.equal_torque_runs; skipped when the AFSMC run failed or never pushed); the evidence of the controller under
// test.
EvidenceGroup run_scenarios(Results& r, const study::Study& s, const model::Model<double>& plant) {
  EvidenceGroup g{groups::kScenarios, groups::kScenariosTitle, true, {}};
  for (const auto& sc : s.scenarios) {
    Vec3<double> afsmc_peak = Vec3<double>::Constant(std::numeric_limits<double>::quiet_NaN());
    for (auto kind : compared_kinds(s.controller)) {
      const bool under_test = kind == s.controller.kind;
      r.runs.push_back(run_scenario_once(plant, control::with_kind(s.controller, kind), sc, s.integrator, under_test,
                                         s.plant.torque_limit));
      if (under_test)
        g.items.push_back(scenario_evidence(r.runs.back(), scenario_equation(sc), scenario_paper_items(sc),
                                            tracking_requirement(s, sc)));
      if (kind == control::ControllerKind::Afsmc && r.runs.back().ok)
        for (int i = 0; i < 3; ++i)
          afsmc_peak[i] = r.runs.back().metrics.joint[static_cast<std::size_t>(i)].peak_torque;
    }
    if (!afsmc_peak.allFinite() || !(afsmc_peak.minCoeff() > 0)) continue;
    const Vec3<double> limit = afsmc_peak.cwiseMin(s.plant.torque_limit);
    for (auto kind : compared_kinds(s.controller))
      if (kind != control::ControllerKind::Afsmc)
        r.equal_torque_runs.push_back(
            run_scenario_once(plant, control::with_kind(s.controller, kind), sc, s.integrator, false, limit));
  }
  return g;
}

}  // namespace

Collected collect(const study::Study& loaded, const CollectOptions& o) {
  Collected out;
  Results& r = out.results;
  const auto start = Clock::now();
  std::vector<std::string> changes;
  const study::Study s = o.quick ? quick_study(loaded, &changes) : loaded;
  describe_study(r, loaded, s, o, changes);
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  const GivenUnits given(o);
  ProgressSinks progress(o);
  ProofChainRun chain;
  start_proof_chain(chain, s, o, given, progress);

  StepTimer step(out.timings, progress.say);
  std::vector<EvidenceGroup> models = step("model structural checks", [&] {
    std::vector<EvidenceGroup> g = model_gating_groups(s);
    for (auto& ref : reference_model_groups(s)) g.push_back(std::move(ref));
    return g;
  });
  const properties::SuiteEvidence suite =
      step("property suite", [&] { return property_suite(s, given, progress.counts); });
  EvidenceGroup scenarios = step("closed-loop scenarios", [&] { return run_scenarios(r, s, plant); });
  const std::vector<RunEnclosure> enclosed = step("run enclosures", [&] {
    return o.certificates && o.enclosures ? enclose_scenario_runs(s) : std::vector<RunEnclosure>{};
  });
  for (const RunEnclosure& e : enclosed) r.enclosures.push_back(enclosure_series(e));
  step("Monte Carlo", [&] {
    r.monte_carlo = given.all ? monte_carlo_report_of(s, monte_carlo_runs_from_units(s, *given.units))
                              : monte_carlo_report(s, plant, progress.counts);
  });
  if (o.monte_carlo_comparison)
    r.monte_carlo_comparison = step("Monte Carlo comparison", [&] { return compare_over_monte_carlo(s, plant); });
  EvidenceGroup errata = step("errata experiments", [&] {
    return EvidenceGroup{groups::kErrata, "Experiments behind the errata", false, errata_experiments(s)};
  });

  // The groups in their fixed order.
  for (auto& g : models) r.groups.push_back(std::move(g));
  auto [obligation_group, certificate_group] = chain.certificates.get();
  r.groups.push_back(std::move(obligation_group));
  if (auto all = with_trajectory_sets(std::move(certificate_group), chain.trajectory_sets.get()))
    r.groups.push_back(std::move(*all));
  step("errata experiments on the searched constants", [&] {
    const EvidenceGroup* ob = r.group(groups::kObligations);
    for (auto& e : errata_experiments_with_constants(s, ob ? &ob->items : nullptr))
      errata.items.push_back(std::move(e));
  });
  for (const auto& t : chain.proof_timing.steps) out.timings.steps.push_back(t);
  for (const auto& t : chain.trajectory_timing.steps) out.timings.steps.push_back(t);
  r.groups.push_back({groups::kProperties, groups::kPropertiesTitle, true, suite.gating});
  r.groups.push_back(
      {groups::kPropertyClaims, "Property suite: the paper's comparison claims (Section 5)", false, suite.claims});
  r.groups.push_back(std::move(scenarios));
  r.groups.push_back({groups::kMonteCarlo, groups::kMonteCarloTitle, true, {monte_carlo_evidence_impl(r.monte_carlo)}});
  if (const EvidenceGroup* certs = r.group(groups::kCertificates))
    r.groups.push_back(
        {groups::kEntryTimes, "Trajectories meet the certified set", false, entry_time_evidence(r, *certs)});
  if (!enclosed.empty()) r.groups.push_back(enclosure_group(r, enclosed, r.group(groups::kCertificates)));
  r.groups.push_back(std::move(errata));
  if (o.tuning) {
    r.tuning = step("tuning search", [&] { return tuning::tune(s, tuning_requirements(s), tuning::TuneOptions{}); });
    r.groups.push_back(tuning_group(*r.tuning, "tuning.evaluations = " + std::to_string(s.tuning.evaluations)));
  }
  step("paper claims", [&] {
    r.groups.push_back({groups::kClaims, "The paper's claims", false, judge_claims(r, claim_settings(s))});
  });
  apply_enclosures(r);
  out.timings.wall = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

}  // namespace afsmc::campaign
