#pragma once
// Hand-made results for the report and gate tests: small, fully controlled, no component run.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "campaign/results.hpp"
#include "study/load.hpp"

namespace afsmc::test {

inline Evidence ev(const std::string& id, const std::string& equation, const PaperItems& items, Verdict v,
                   double worst = 0.1, double tol = 1.0) {
  Evidence e = make_evidence(id, equation, items, "claim of " + id);
  e.verdict = v;
  e.worst = worst;
  e.tolerance = tol;
  e.samples = 10;
  e.worst_label = "worst of " + id;
  return e;
}

// Evidence `id` of `equation` with a verdict and a strength, nothing else.
inline Evidence judged(const std::string& id, const std::string& equation, Verdict v, Strength s) {
  Evidence e = make_evidence(id, equation, {}, "claim");
  e.verdict = v;
  e.strength = s;
  return e;
}

// A run of `n` samples over [0, duration]: e decays like exp(-t/tau) from the step.
inline campaign::ScenarioRun run(const std::string& scenario, const std::string& controller, bool under_test,
                                 const std::string& figures, double settling, double overshoot, double iae,
                                 int n = 50) {
  campaign::ScenarioRun r;
  r.scenario = scenario;
  r.controller = controller;
  r.under_test = under_test;
  r.paper_figures = figures;
  r.status = "ok";
  r.message = "ok";
  r.ok = true;
  r.end_time = 1.0;
  r.metrics.complete = true;
  r.metrics.status = "ok";
  r.metrics.duration = 1.0;
  for (auto& j : r.metrics.joint) {
    j.settled = std::isfinite(settling);
    j.settling_time = settling;
    j.overshoot_pct = overshoot;
    j.iae = iae;
    j.steady_state_error = 1e-4;
    j.peak_torque = 10.0;
    j.chattering = 1.0;
  }
  for (int k = 0; k < n; ++k) {
    sim::Sample s;
    s.t = k / double(n - 1);
    for (int i = 0; i < 3; ++i) {
      s.q_des[i] = 1.0;
      s.e[i] = std::exp(-5.0 * s.t);
      s.q[i] = 1.0 - s.e[i];
      s.qd[i] = 0.0;
      s.qd_des[i] = 0.0;
      s.s[i] = s.e[i];
      s.lambda[i] = 8.0;
      s.tau[i] = 10.0 * s.e[i];
      s.f_ext[i] = 0.0;
    }
    s.V = 0.5 * s.e[0] * s.e[0];
    r.series.push_back(s);
  }
  return r;
}

// Every gating group present; verdicts as given for the obligations.
inline campaign::Results results(Verdict obligations = Verdict::Pass) {
  campaign::Results r;
  r.study = study::default_study();
  r.study_name = "fixture";
  r.study_description = "a hand-made result";
  r.controller = "afsmc";
  r.law = "derived";
  r.switching = "sat";
  r.plant_variant = "lagrangian";
  r.nominal_variant = "lagrangian";
  r.repro.study_name = "fixture";
  r.repro.config_hash = "0123456789abcdef";
  r.repro.git_commit = "not recorded";
  r.groups.push_back({"model.plant",
                      "Plant model",
                      true,
                      {ev("model.symmetry", "eq. (1): M(q) symmetric", {PaperItem::Eq1}, Verdict::Pass),
                       ev("model.positive_definite", "eq. (1), eq. (5): M(q) positive definite",
                          {PaperItem::Eq1, PaperItem::Eq5}, Verdict::Pass)}});
  r.groups.push_back({"model.reference.printed",
                      "Reference: eq. (2) as printed",
                      false,
                      {ev("model.symmetry", "eq. (1): M(q) symmetric", {PaperItem::Eq1}, Verdict::Fail, 0.5, 1e-12)}});
  r.groups.push_back({"model.reference.lagrangian",
                      "Reference: lagrangian",
                      false,
                      {ev("model.symmetry", "eq. (1): M(q) symmetric", {PaperItem::Eq1}, Verdict::Pass, 0.0, 1e-12)}});
  r.groups.push_back(
      {"obligations",
       "Proof obligations",
       true,
       {ev("O5.symmetric", "eq. (5)", {PaperItem::Eq5}, Verdict::Pass),
        ev("O5.positive_definite", "eq. (5)", {PaperItem::Eq5}, Verdict::Pass),
        ev("O6", "eq. (6)", {PaperItem::Eq6}, Verdict::Pass), ev("O7", "eq. (7)", {PaperItem::Eq7}, Verdict::Pass),
        ev("O8.nominal", "eq. (8)", {PaperItem::Eq8}, Verdict::Pass),
        ev("O8.perturbed", "eq. (8)", {PaperItem::Eq8}, Verdict::Pass),
        ev("O9.bound", "eq. (9)", {PaperItem::Eq9}, Verdict::Pass),
        ev("O10.soundness", "eq. (10)", {PaperItem::Eq10}, Verdict::Pass),
        ev("O10.adequacy", "eq. (10)", {PaperItem::Eq10}, obligations)}});
  // The certificates as the default study gets them, all certified but one (below).
  campaign::EvidenceGroup certs{"certificates", "Certified enclosures", false, {}};
  for (const char* id : {"C.O5.lambda_min", "C.O5.mu", "C.O9.beta1", "C.O9.beta2"}) {
    certs.items.push_back(ev(id, "eq. (5)", {PaperItem::Eq5}, Verdict::Pass));
    certs.items.back().strength = Strength::Certified;
    certs.items.back().figures["relative_width"] = 0.001;
  }
  for (const char* id : {"C.O9.bound", "C.O10.adequacy", "R.reaching", "R.invariant", "R.settling", "R.sampled"}) {
    certs.items.push_back(ev(id, "eq. (10)", {PaperItem::Eq10}, Verdict::Pass));
    certs.items.back().strength = Strength::Certified;
    certs.items.back().figures["proven_fraction"] = 1.0;
  }
  // One left open, which this fixture's study does not require (the default study requires it): the tests
  // of undecided certificates need one.
  certs.items.push_back(ev("C.O10.decrease", "eq. (10)", {PaperItem::Eq10}, Verdict::Inconclusive));
  certs.items.back().strength = Strength::Searched;
  certs.items.back().figures["proven_fraction"] = 0.5;
  auto& required = r.study.gate.require_certified;
  required.erase(std::remove(required.begin(), required.end(), "C.O10.decrease"), required.end());
  r.groups.push_back(std::move(certs));
  r.groups.push_back({"properties",
                      "Property suite",
                      true,
                      {ev("P.model.symmetry", "eq. (1)", {PaperItem::Eq1}, Verdict::Pass),
                       ev("P.model.energy", "eq. (1)", {PaperItem::Eq1}, Verdict::Pass),
                       ev("P.fuzzy.weights", "eq. (4)", {PaperItem::Eq4}, Verdict::Pass),
                       ev("P.law.identity8", "eq. (8)", {PaperItem::Eq8}, Verdict::Pass)}});
  r.runs.push_back(run("constant", "afsmc", true, "3-4", 0.3, 0.0, 0.1));
  r.runs.push_back(run("constant", "smc", false, "3-4", 0.4, 0.0, 0.2));
  r.runs.push_back(run("constant", "ctc", false, "3-4", 0.6, 0.0, 0.3));
  r.groups.push_back(
      {"scenarios",
       "Scenarios",
       true,
       {ev("scenario.constant.afsmc", "Section 4, Figures 3-4", {PaperItem::Section4Constant}, Verdict::Pass)}});
  return r;
}

// `r` without the certificate `id` (neither run nor required): an obligation it would decide stays undecided.
inline campaign::Results without_certificate(campaign::Results r, const std::string& id) {
  if (auto* g = r.group("certificates"))
    g->items.erase(std::remove_if(g->items.begin(), g->items.end(), [&](const Evidence& e) { return e.id == id; }),
                   g->items.end());
  auto& required = r.study.gate.require_certified;
  required.erase(std::remove(required.begin(), required.end(), id), required.end());
  return r;
}

}  // namespace afsmc::test
