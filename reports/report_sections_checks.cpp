#include <algorithm>
#include <cctype>
#include <cmath>

#include "campaign/groups.hpp"
#include "common/evidence_text.hpp"
#include "common/text_format.hpp"
#include "control/trajectory.hpp"
#include "gate/certificates_text.hpp"
#include "gate/gate.hpp"
#include "gate/scope.hpp"
#include "model/structural_checks.hpp"
#include "reports/errata.hpp"
#include "reports/figures.hpp"
#include "reports/markdown_blocks.hpp"
#include "reports/report_sections.hpp"
#include "reports/traceability.hpp"

namespace afsmc::reports::sections {

using namespace md;

namespace {

// How a group is judged, as a label after its title.
std::string gating_label(const campaign::EvidenceGroup& g) {
  if (g.gating) return "";
  if (g.key == campaign::groups::kCertificates) return " (full gate: the required and the decided ones)";
  return gate::about_the_study(g) ? " (the study's region, not gated)" : " (not gated)";
}

// "Plant model: 6 PASS; Reference ...: 4 FAIL (`a`, `b`), 2 INCONCLUSIVE (`c`)" for the evidence of one row.
std::string checks_by_group(const std::vector<std::pair<const campaign::EvidenceGroup*, const Evidence*>>& ev) {
  std::string out;
  std::vector<const campaign::EvidenceGroup*> groups;
  for (const auto& [g, e] : ev)
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  for (const campaign::EvidenceGroup* g : groups) {
    std::string part = md_escape(g->title) + gating_label(*g) + ":";
    for (Verdict v : {Verdict::Fail, Verdict::Inconclusive, Verdict::Pass}) {
      std::string ids;
      std::size_t n = 0;
      for (const auto& [gg, e] : ev) {
        if (gg != g || e->verdict != v) continue;
        ++n;
        ids += (ids.empty() ? "" : ", ") + md_code(e->id);
      }
      // appended piecewise: a chain of + here trips GCC 12's -Wrestrict false positive
      if (n)
        part.append(" ")
            .append(std::to_string(n))
            .append(" ")
            .append(to_string(v))
            .append(" (")
            .append(ids)
            .append(");");
    }
    part.pop_back();
    out += (out.empty() ? "" : "<br>") + part;
  }
  return out;
}

// A word safe for a POSIX shell: as is when it holds only safe characters, else single-quoted.
std::string shell_word(const std::string& w) {
  const bool safe = !w.empty() && std::all_of(w.begin(), w.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string("-_./=:,+").find(c) != std::string::npos;
  });
  if (safe) return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The command that replays one property of the suite with its seed and case count (as `afsmc check` prints
// it: the property's own seed is derived from the base seed and its id, so --only replays it exactly).
std::string replay_command(const campaign::Results& r, const Evidence& e) {
  const std::string config =
      r.repro.config_source.rfind("built-in default", 0) == 0 ? "" : " --config " + shell_word(r.repro.config_source);
  return "afsmc check" + config + " --seed " + std::to_string(r.study.properties.seed) + " --cases " +
         std::to_string(r.study.properties.cases) + " --only " + e.id;
}

// The property evidence of one layer ("P.fuzzy"), in suite order.
std::vector<Evidence> property_layer(const campaign::Results& r, const std::string& layer) {
  std::vector<Evidence> out;
  if (const campaign::EvidenceGroup* g = r.group(campaign::groups::kProperties))
    for (const auto& e : g->items)
      if (gate::case_name(campaign::groups::kProperties, e.id) == layer) out.push_back(e);
  return out;
}

// The traced statements of the paper the suite refutes on their own scope, by kind (most serious first).
struct RefutedStatement {
  std::string item, errata;  // "eq. (6)", the places of its confirmed errata
  const Evidence* deciding = nullptr;
};
struct RefutedStatements {
  int traced = 0, refuted = 0;
  std::vector<std::pair<FaultKind, RefutedStatement>> rows;  // most serious kind first, then in paper order
};
RefutedStatements refuted_statements(const campaign::Results& r) {
  RefutedStatements out;
  for (const auto& row : trace(r)) {
    ++out.traced;
    const RowJudgement j = judge_row(row, r);
    if (j.statement != StatementStatus::Refuted) continue;
    ++out.refuted;
    out.rows.push_back({j.kind, {row.item.item, j.confirmed_errata, j.deciding}});
  }
  std::stable_sort(out.rows.begin(), out.rows.end(),
                   [](const auto& a, const auto& b) { return static_cast<int>(a.first) < static_cast<int>(b.first); });
  return out;
}

// The reviewer's answer on the first screen: each refuted statement on one line, most serious kind first,
// with what refutes it and the strength of the deciding evidence.
std::string paper_answer(const RefutedStatements& rs) {
  std::string s = "**The paper**, judged on the scope it states: " + std::to_string(rs.refuted) + " of its " +
                  std::to_string(rs.traced) + " traced statements are refuted, most serious kind first (" +
                  link("Traceability", "traceability") + ", " + link("Errata", "errata") + ", " +
                  link("The paper's claims", "the-papers-claims") + "):\n\n";
  for (const auto& [kind, row] : rs.rows) {
    std::string line = "- **" + md_escape(row.item) + "**, " + to_string(kind) + ": ";
    if (!row.errata.empty()) line += md_escape("erratum " + row.errata) + (row.deciding ? "; " : "");
    if (row.deciding)
      line += md_code(row.deciding->id) + " FAIL, " + to_string(row.deciding->strength) + ": " +
              md_escape(key_figure(*row.deciding));
    s += line + "\n";
  }
  return s + "\n";
}

// The scenario runs whose gated requirements the enclosures certified, as `a`, `b` (empty: none).
std::string certified_runs(const campaign::Results& r) {
  const std::string prefix = "enclose.", suffix = ".requirements";
  std::string out;
  if (const campaign::EvidenceGroup* g = r.group(campaign::groups::kEnclosures))
    for (const auto& e : g->items)
      if (e.verdict == Verdict::Pass && e.id.size() > prefix.size() + suffix.size() &&
          e.id.compare(e.id.size() - suffix.size(), suffix.size(), suffix) == 0)
        out += (out.empty() ? "" : ", ") +
               md_code(e.id.substr(prefix.size(), e.id.size() - prefix.size() - suffix.size()));
  return out;
}
// The scenario runs whose enclosure meets B, certified (entry_times, upgraded by reports/enclosures.cpp).
std::string runs_meeting_set(const campaign::Results& r) {
  std::string out;
  if (const campaign::EvidenceGroup* g = r.group(campaign::groups::kEntryTimes))
    for (const auto& e : g->items)
      if (e.verdict == Verdict::Pass && e.strength == Strength::Certified)
        out += (out.empty() ? "" : ", ") + md_code(e.id.substr(std::string("entry.").size()));
  return out;
}

// What the headline's verdict does not cover, in bold beside it: how far outside the region the paper's runs
// go, and the reference class of the trajectory certificates (R.*: B's class, figures qd_des_max.jointN).
std::string scope_warning(const campaign::Results& r) {
  std::string s;
  double worst = 0.0;
  for (const auto& t : gate::trajectories_in_region(r))
    if (t.ran)
      for (double x : t.max_e_over_bound) worst = std::max(worst, x);
  if (worst > 1.0)
    s += " **" +
         md_escape("The paper's Section 4 runs reach errors " + fmt_num(worst, 3) + "x the region's |e| bound") + "**" +
         md_escape(
             ": the region is the study's choice, not the paper's scope, and the runs are covered only "
             "from the time they enter it (table below).");
  const double qd_des = campaign::set_reference_speed(r);
  if (std::isfinite(qd_des))
    s += qd_des <= 1e-12
             ? " **The trajectory certificates (R.\\*) hold for references at rest only**" +
                   md_escape(" (q_dot_des = 0: constant targets), not for a moving reference such as ") +
                   md_code("uncertain") + md_escape("'s.")
             : " **" +
                   md_escape("The trajectory certificates (R.*) hold for references with |q_dot_des,i| <= " +
                             fmt_num(qd_des) + " only") +
                   "**.";
  return s;
}

}  // namespace

std::string headline(const campaign::Results& r) {
  const Verdict v = gate::gate_verdict(r);
  const Strength strength = gate::argument_strength(r);
  const bool certified = strength == Strength::Certified;
  const bool corrected = gate::argument_certified_corrected(r);
  std::string s = "**Overall verdict: " + std::string(to_string(v)) + "** (" +
                  (corrected   ? "stability argument certified in its corrected form, eqs. (9') and (10')"
                   : certified ? "stability argument certified"
                               : "searched, not certified") +
                  ") over the region " + md_escape(gate::region_line(r.study)) + "." + scope_warning(r) + "\n\n";
  if (corrected)
    s += "**Robust scope**: the decrease of V is certified for the region's disturbance and model error (above) by "
         "the corrected theorem (control/DERIVATION.md step 9: the force bound C.O9.force, (9'), (10')), which "
         "covers the nominal case (no disturbance, exact model) as a part of the same region; the paper's printed "
         "(9) has neither term and fails there (an erratum).\n\n";
  s += "**This controller** (" + md_code(r.controller) + "): the gate's verdict on the study's own checks: " +
       std::string(v == Verdict::Pass ? "every gating check holds on that region" : "some gating check does not hold") +
       (gate::own_argument(r)
            ? std::string(" — the controller's own stability argument (O5-O7, OA: docs/controllers.md) ")
            : std::string(" — the stability argument (O5-O10) ")) +
       (certified && gate::own_argument(r)
            ? std::string("certified by sound interval enclosures (positive definiteness and the decrease of V "
                          "outside the boundary layer; its identities O6, O7, OA.vdot checked pointwise)")
        : certified ? std::string("certified by sound interval enclosures (its conditions: positive definiteness, ") +
                          (corrected ? "(9'), (10')" : "(9), (10)") +
                          " and the decrease of V; its identities O6-O8 checked pointwise)"
                    : "by local search and sampling, which found no counterexample (not a proof)") +
       ", the model checks and the properties by sampling, the scenarios by simulation" +
       (certified_runs(r).empty() ? std::string()
                                  : " and, for " + certified_runs(r) +
                                        ", by a validated enclosure of the run that certifies its requirements") +
       ". " + gate::certificates_sentence(r) + " It is not a verdict on the paper:\n\n";
  s += paper_answer(refuted_statements(r));
  for (const auto& f : phase_plane_figures(r))  // one paragraph: the picture and its caption
    s += "![" + md_escape(f.figure.title) + "](" + f.file + ")\n*" + md_escape(f.caption) + "*\n\n";
  // A region smaller than where the paper's runs go must say so here.
  std::vector<std::vector<std::string>> rows;
  bool outside = false;
  for (const auto& t : gate::trajectories_in_region(r)) {
    if (!t.ran) continue;
    outside |= !t.starts_inside;
    double worst = 0.0;
    for (double x : t.max_e_over_bound) worst = std::max(worst, x);
    rows.push_back({md_code(t.scenario), t.starts_inside ? "yes" : "no",
                    std::isnan(t.entry_time) ? "never (ends outside)" : fmt_num(t.entry_time, 4), fmt_num(worst),
                    fmt_num(t.max_abs_e), fmt_num(t.max_abs_ed), fmt_num(t.max_abs_qd), fmt_num(t.max_abs_s)});
  }
  if (outside) {
    s += "**The region is smaller than where the paper's runs go**: the scenarios below start outside it and are "
         "covered by the stability argument only from the time they enter it for good; before that they are "
         "simulated only";
    const std::string met = runs_meeting_set(r);
    s += met.empty() ? std::string(".")
                     : ", except where a validated enclosure of the run meets the certified set B (" + met +
                           "): that run's convergence to the boundary layer is certified from t = 0 (" +
                           link("Validated enclosures of the runs", "validated-enclosures-of-the-runs") + ").";
    s += " A B that contains a run's start needs larger gains: `afsmc reach` searches the least such K (not run by "
         "the report; certify/REACHING.md).\n\n";
  }
  if (!rows.empty())
    s += table(
        {"scenario (controller under test)", "starts inside?", "inside for good from t [s]",
         md_escape("max |e_i| / e_max,i"), md_escape("max |e| [rad or m]"), md_escape("max |e_dot| [rad/s or m/s]"),
         md_escape("max |q_dot| [rad/s or m/s]"), md_escape("max |s| [rad/s or m/s]")},
        rows);
  return s;
}

std::string header_section(const campaign::Results& r, const campaign::RenderOptions& o) {
  std::string s = heading(1, "Stability report: study " + md_escape(r.study_name));
  if (!o.header_note.empty()) s += "> " + o.header_note + "\n\n";
  if (!r.study_description.empty()) s += md_escape(r.study_description) + "\n\n";
  s += "Controller under test: " + md_code(r.controller) + " (law " + md_code(r.law) + ", switching " +
       md_code(r.switching) + ", K = " + fmt_vec3(r.study.controller.switching.K) +
       ", phi = " + fmt_vec3(r.study.controller.switching.phi) + "); plant model " + md_code(r.plant_variant) +
       ", nominal model " + md_code(r.nominal_variant) + ". Configuration hash (FNV-1a 64 of the canonical TOML) " +
       md_code(r.repro.config_hash) +
       (r.repro.quick ? "; **quick mode** (see " + link("Reproducibility", "reproducibility") + ")" : "") + "." +
       (o.command.empty() ? std::string() : " Produced by " + md_code(o.command) + ".") + "\n\n";
  s += headline(r);
  s += "Contents: " + link("Verdict summary", "verdict-summary") + " - " + link("Traceability", "traceability") +
       " - " + link("The paper's claims", "the-papers-claims") + " - " + link("Errata", "errata") + " - " +
       link("K analysis", "k-analysis") + " - " + link("Controller comparison", "controller-comparison") + " - " +
       link("Monte Carlo robustness", "monte-carlo-robustness") + " - " +
       link("How much this gate would catch", "how-much-this-gate-would-catch") +
       (o.link_timings ? " - [Timings](timings.md)" : "") +
       ". Appendix, every check in detail: " + link("Model structural checks", "model-structural-checks") + " - " +
       link("Fuzzy tuner checks", "fuzzy-tuner-checks") + " - " + link("Proof obligations", "proof-obligations") +
       " - " + link("Certified enclosures", "certified-enclosures") + " - " +
       link("Closed-loop scenarios", "closed-loop-scenarios") + " - " + link("Tuning search", "tuning-search") + " - " +
       link("Property suite", "property-suite") + " - " + link("Reproducibility", "reproducibility") + "\n\n";
  return s;
}

std::string verdict_summary_section(const campaign::Results& r) {
  std::string s = heading(2, "Verdict summary");
  s += "One row per gating check group (the gate's test cases): model checks, fuzzy tuner checks, each proof "
       "obligation, each property group, each scenario of the controller under test and the Monte Carlo campaign. "
       "Strength: *certified* (sound bound over the whole scope), *searched* (Ipopt multi-start plus sampling found "
       "no violation), *sampled* (random points), *simulated* (closed-loop runs), *identity* (an identity checked "
       "pointwise to a tolerance), *fact* (arithmetic on the configuration).\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : gate::gate_cases(r))
    rows.push_back({md_escape(c.suite), md_code(c.name), verdict_md(c.verdict), md_escape(c.strength),
                    md_escape(c.scope), md_escape(c.figure), c.anchor.empty() ? "" : link("section", c.anchor)});
  s += table({"group", "case", "verdict", "strength", "scope", "key figure", "see"}, rows);
  std::vector<std::vector<std::string>> info, study;
  for (const auto& g : r.groups)
    if (!g.gating)
      (gate::about_the_study(g) ? study : info)
          .push_back({md_escape(g.title), verdict_md(overall(g.items)), md_escape(gate::strengths_text(g.items)),
                      std::to_string(g.items.size()), link("section", campaign::groups::section_anchor(g.key, ""))});
  if (!study.empty()) {
    s += "Reported on the study's region, not gated as groups (the full gate's cases above include every required "
         "certificate and every decided one):\n\n";
    s += table({"group", "combined verdict", "strength", "checks", "see"}, study);
  }
  if (!info.empty()) {
    s += "Reported, not gated (a FAIL here is a finding about the paper or a reference, not about the study):\n\n";
    s += table({"group", "combined verdict", "strength", "checks", "see"}, info);
  }
  return s;
}

std::string traceability_section(const campaign::Results& r) {
  std::string s = heading(2, "Traceability");
  s += "Each equation, Figure 2 and each claim of Sections 4-5. Two verdicts per row, never merged: **the paper's "
       "statement**, judged on the scope the paper states (its errata and claims, decided by fixed experiments "
       "over the model workspace, the paper's own scenarios, all s != 0 where it says so): *refuted* when an "
       "erratum about it is confirmed or a check of the printed statement FAILs, weighed by kind (*error* of the "
       "model or the argument; *depends on unstated parameters*: an outcome at gains the paper never states; "
       "*consequence* of another refuted statement; *misprint*: the argument goes on with the evident reading); "
       "and **this study**, the gating "
       "checks on the study's region (the headline's; " +
       link("Assumptions of each proof objective", "assumptions-of-each-proof-objective") +
       "), with the strength of their "
       "evidence. A study PASS on its region does not make the paper's statement hold.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& row : trace(r)) {
    const RowJudgement j = judge_row(row, r);
    std::string statement = std::string("**") + to_string(j.statement) +
                            (j.statement == StatementStatus::Refuted ? std::string(": ") + to_string(j.kind) : "") +
                            "**";
    if (!j.statement_reason.empty()) statement += " (" + md_escape(j.statement_reason) + ")";
    std::string study = "not checked";
    if (j.study_checked)
      study = verdict_md(j.study) + " on the study's scope; " + md_escape(gate::strengths_text(j.study_evidence));
    std::string deciding;
    if (j.deciding) deciding = md_escape(j.deciding->id + ": " + key_figure(*j.deciding));
    else if (j.study_worst) deciding = md_escape(j.study_worst->id + ": " + key_figure(*j.study_worst));
    rows.push_back({md_escape(row.item.item), md_escape(row.item.paper), statement, study, deciding,
                    row.evidence.empty() ? "no check" : checks_by_group(row.evidence)});
  }
  s += table({"item", "the paper", "the paper's statement", "this study (region, strength)", "deciding evidence",
              "checks by group"},
             rows);
  return s;
}

std::string claims_section(const campaign::Results& r) {
  std::string s = heading(2, "The paper's claims");
  const auto& ctl = r.study.controller;
  s += "Each claim of Sections 3-5 against what the suite measured. Claims are judged on the AFSMC runs (the "
       "paper's controller); the thresholds are in the claim text. The stability claim is judged on the paper's "
       "scope (all s != 0, the model workspace: `claim.stable`) and, separately, on the study's region (the "
       "headline's: `claim.stable_in_region`).\n\n";
  s += "The paper does not state K, phi, the switching function, the fuzzy singletons, universes and membership "
       "shapes, nor the sample time. Every claim below is judged at this study's choice of them: K = " +
       fmt_vec3(ctl.switching.K) + ", phi = " + fmt_vec3(ctl.switching.phi) + ", switching " + md_code(r.switching) +
       ", singletons S..L = " + fmt_vec({ctl.fuzzy.output.begin(), ctl.fuzzy.output.end()}) + ", universes e " +
       fmt_vec3(ctl.fuzzy.e_universe) + ", e_dot " + fmt_vec3(ctl.fuzzy.ed_universe) + ", " +
       (ctl.fuzzy.membership == control::Membership::Triangular
            ? std::string("triangular")
            : "Gaussian (width " + fmt_num(ctl.fuzzy.gaussian_width) + ")") +
       " memberships, Ts = " + fmt_num(r.study.integrator.sample_time) +
       " s. A claim that fails here may hold at "
       "another choice; one that holds here may fail at another.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& e : group_or_empty(r, campaign::groups::kClaims).items) {
    std::string found = key_figure(e);
    const std::string f = figures_text(e);
    if (!f.empty()) found += "; " + f;
    const bool enclosed =
        e.strength == Strength::Certified && std::any_of(e.notes.begin(), e.notes.end(), [](const std::string& n) {
          return n.find("certified by the run's enclosure") != std::string::npos;
        });
    rows.push_back({md_escape(e.claim), md_escape(e.equation), verdict_md(e.verdict),
                    enclosed ? "certified (enclosure)" : to_string(e.strength), md_escape(found)});
  }
  s += table({"claim", "where", "holds?", "strength", "what the suite found"}, rows);
  for (const auto& e : group_or_empty(r, campaign::groups::kClaims).items)
    for (const auto& n : e.notes) s += "- " + md_code(e.id) + ": " + md_escape(n) + "\n";
  return s + "\n";
}

std::string errata_section(const campaign::Results& r) {
  std::string s = heading(2, "Errata");
  s += "Where the printed paper and the derived or consistent form differ, each decided by its own fixed "
       "experiment on the scope of the paper's statement (the model workspace for eq. (2), the paper's own "
       "configuration and scenario, all s != 0 for eq. (10), the scenarios' disturbance bound for eq. (9)), "
       "whatever region the study's proofs ask about. *Confirmed*: the printed form's check FAILs and the derived "
       "form's check PASSes; *not confirmed*: the printed form holds; *undecided*: a check is missing or "
       "inconclusive; *editorial*: text only, nothing to compute; a *fact* is arithmetic on the configuration.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& f : judge_errata(r))
    rows.push_back({md_escape(f.erratum.place), md_escape(f.erratum.printed), md_escape(f.erratum.derived),
                    std::string("**") + to_string(f.status) + "**", f.finding});
  s += table({"where", "printed", "derived / right", "status", "deciding evidence"}, rows);
  s += "The experiments behind the errata (fixed by the suite, not by the study's region):\n\n";
  s += evidence_block(group_or_empty(r, campaign::groups::kErrata).items, r.repro.config_source);
  return s;
}

std::string model_section(const campaign::Results& r) {
  std::string s = heading(2, "Model structural checks");
  s += "Structural identities over a (q, q_dot) box: its 64 corners, then seeded uniform points. The plant and "
       "the nominal model are gated, over the region's box; the two reference models decide the errata of eq. (2), "
       "over the model workspace box (" +
       md_escape(model::StateBox{}.describe()) +
       "), since an erratum about an "
       "equation is decided where the equation is meant to hold.\n\n";
  // The nominal model's checks, when they found exactly what the plant's did (the same model), are not repeated.
  const auto same_results = [](const campaign::EvidenceGroup& a, const campaign::EvidenceGroup& b) {
    if (a.items.size() != b.items.size()) return false;
    for (std::size_t i = 0; i < a.items.size(); ++i)
      if (a.items[i].id != b.items[i].id || a.items[i].verdict != b.items[i].verdict ||
          !(a.items[i].worst == b.items[i].worst))
        return false;
    return true;
  };
  const campaign::EvidenceGroup* plant = r.group(campaign::groups::kModelPlant);
  for (const char* key : {campaign::groups::kModelPlant, campaign::groups::kModelNominal,
                          campaign::groups::kPrintedReference, campaign::groups::kLagrangianReference}) {
    const campaign::EvidenceGroup* g = r.group(key);
    if (!g) continue;
    s += heading(3, md_escape(g->title) + (g->gating ? "" : " (not gated)"));
    if (g != plant && plant && std::string(key) == campaign::groups::kModelNominal && same_results(*plant, *g))
      s += "The same checks as the plant's, with the same verdicts and worst values (the nominal model is the "
           "plant's): see above.\n\n";
    else s += evidence_block(g->items, r.repro.config_source);
  }
  return s;
}

std::string fuzzy_section(const campaign::Results& r) {
  std::string s = heading(2, "Fuzzy tuner checks");
  const auto items = property_layer(r, "P.fuzzy");
  if (items.empty()) return s + "The fuzzy tuner checks (property layer P.fuzzy) did not run.\n\n";
  s += "The lambda tuner of eq. (4) and Figure 2 (" +
       md_escape(r.study.controller.fuzzy.membership == control::Membership::Triangular ? "triangular" : "gaussian") +
       " memberships, singletons S..L = " +
       fmt_vec({r.study.controller.fuzzy.output.begin(), r.study.controller.fuzzy.output.end()}) +
       "): the property layer P.fuzzy of the " + link("Property suite", "property-suite") +
       ", gated and shown there (" + link("Property group P.fuzzy", md_anchor("Property group P.fuzzy")) + "): ";
  for (std::size_t i = 0; i < items.size(); ++i)
    s += (i ? ", " : "") + md_code(items[i].id) + " " + to_string(items[i].verdict);
  return s + ".\n\n";
}

std::string obligations_section(const campaign::Results& r) {
  std::string s = heading(2, "Proof obligations");
  const campaign::EvidenceGroup* g = r.group(campaign::groups::kObligations);
  if (!g) return s + "The proof obligations did not run.\n\n";
  s += "The stability argument of eqs. (5)-(10), step by step; worst cases by Ipopt multi-start searches (every "
       "optimum re-evaluated in double) against random sampling with the same budget.\n\n";
  std::vector<std::string> names;
  for (const auto& e : g->items) {
    const std::string n = gate::case_name(campaign::groups::kObligations, e.id);
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  }
  for (const auto& n : names) {
    std::vector<Evidence> items;
    for (const auto& e : g->items)
      if (gate::case_name(campaign::groups::kObligations, e.id) == n) items.push_back(e);
    s += heading(3, "Obligation " + n);
    s += "Covers " + md_escape(items.front().equation) + ". Verdict " + verdict_md(overall(items)) + ".\n\n";
    s += evidence_block(items, r.repro.config_source);
  }
  return s;
}

namespace {

// The gains and the region (10) is asked over, and the scenarios that start outside it.
std::string k_region_text(const campaign::Results& r) {
  std::string s;
  const auto& sw = r.study.controller.switching;
  const auto& R = r.study.region;
  s += "Gain condition (10) against the configured switching gains K = " + fmt_vec3(sw.K) + " (" +
       md_escape(r.switching) + " switching, phi = " + fmt_vec3(sw.phi) +
       ") over the region |e| <= " + fmt_vec3(R.e_max) + ", |e_dot| <= " + fmt_vec3(R.ed_max) +
       ", |q_dot| <= " + fmt_vec3(R.qd_max) + ", |f_ext| <= " + fmt_vec3(R.fext_max) + ", parameter deviation " +
       fmt_num(R.parameter_deviation) + ", q in [" + fmt_vec3(R.q_lo) + ", " + fmt_vec3(R.q_hi) + "].\n\n";
  // A proof covers its region only: say which scenarios start outside it.
  for (const auto& sc : r.study.scenarios) {
    const Vec3<double> e0 = control::desired(sc.trajectory, 0.0).q - sc.q0;
    if ((e0.cwiseAbs().array() > R.e_max.array()).any()) {
      s += "Scenario " + md_code(sc.name) + " starts with |e(0)| = " + fmt_vec3(e0.cwiseAbs()) +
           ", outside the region: its runs show behaviour there, they are not covered by the proof.\n\n";
    }
  }
  return s;
}

// What (9)-(10) need of K and what the configured K covers; "" when O10 did not run.
std::string k_figures_table(const campaign::Results& r) {
  const auto& sw = r.study.controller.switching;
  const auto& R = r.study.region;
  std::string s;
  const Evidence* adequacy = r.find("O10.adequacy");
  const Evidence* scale = r.find("O10.gain_scale");
  const Evidence* soundness = r.find("O10.soundness");
  const Evidence* decrease = r.find("O10.decrease");
  if (!adequacy && !scale) return "";
  const Evidence* any = adequacy ? adequacy : scale;
  const double c = figure_or_nan(scale, "sufficient_gain_scale");
  const double rho = figure_or_nan(adequacy, "covered_error_scale");
  const bool certificate =
      scale && scale->verdict == Verdict::Fail && !std::isnan(figure_or_nan(scale, "certificate_min_over_c"));
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"configured K", fmt_vec3(sw.K), "the study"});
  rows.push_back({"constants of (9): beta1 = sup |M_dot|, beta2 = sup |lambda_dot|, mu = sup |M|",
                  fmt_num(figure_or_nan(any, "beta1")) + ", " + fmt_num(figure_or_nan(any, "beta2")) + ", " +
                      fmt_num(figure_or_nan(any, "mu")),
                  "O9 (searched over the region)"});
  if (adequacy)
    rows.push_back({"largest violation of (10) with the configured K: max RHS(10) - LHS(10)", fmt_num(adequacy->worst),
                    "O10.adequacy " + std::string(to_string(adequacy->verdict))});
  std::string required;
  if (certificate) required = "none: no uniform scale of K satisfies (10) over the region (certificate)";
  else if (std::isfinite(c)) required = fmt_num(c) + " x K = " + fmt_vec3(c * sw.K);
  else required = "not determined";
  if (scale)
    rows.push_back({"required K (least uniform scale found)", required,
                    "O10.gain_scale " + std::string(to_string(scale->verdict))});
  if (!std::isnan(rho))
    rows.push_back({"region the configured K covers: error-box scale rho",
                    fmt_num(rho) + ": |e| < " + fmt_vec3(rho * R.e_max) + ", |e_dot| < " + fmt_vec3(rho * R.ed_max),
                    "O10.adequacy"});
  const double reach = figure_or_nan(adequacy, "covered_box_max_s_over_phi");
  if (!std::isnan(reach))
    rows.push_back({"largest |s_i| / phi_i inside that box", fmt_num(reach),
                    reach < 1.0 ? "below 1: the covered box lies inside the boundary layer"
                                : "reaches outside the boundary layer"});
  if (decrease)
    rows.push_back({"max dV/dt over the region", fmt_num(decrease->worst),
                    "O10.decrease " + std::string(to_string(decrease->verdict))});
  if (soundness)
    rows.push_back({"max dV/dt where (10) holds", fmt_num(soundness->worst),
                    "O10.soundness " + std::string(to_string(soundness->verdict))});
  std::vector<std::vector<std::string>> esc;
  for (auto& row : rows) esc.push_back({md_escape(row[0]), md_escape(row[1]), md_escape(row[2])});
  s += table({"quantity", "value", "from"}, esc);
  for (const Evidence* e : {adequacy, scale})
    if (e)
      for (const auto& n : e->notes) s += "- " + md_code(e->id) + ": " + md_escape(n) + "\n";
  s += "\n";
  return s;
}

// Why a larger K does not settle (10): beta2 grows with it (errata.k_scaling); "" without that experiment.
std::string k_scaling_text(const campaign::Results& r) {
  const Evidence* ks = r.find("errata.k_scaling");
  if (!ks) return "";
  std::string s;
  s += "beta2 = sup |lambda_dot| grows with K (lambda_dot depends on e_dd, which K sw(s) drives), so a larger K "
       "raises the right-hand side of (10) too: their ratio tends to a constant, and whether (10) holds for large K "
       "depends on the region's |e|, not on K. Sampled over the study's region (" +
       std::to_string(ks->samples) +
       " evaluations, the same points for every scale: lower bounds of the sups), with (10) at the region's corner "
       "|e_i| = e_max,i, s_i = e_dot_max,i + lambda_max e_max,i (|s| = " +
       fmt_num(figure_or_nan(ks, "corner_norm_s")) + ", |e| = " + fmt_num(figure_or_nan(ks, "corner_norm_e")) +
       "):\n\n";
  std::vector<std::vector<std::string>> krows;
  for (const char* tag : {"x1", "x10", "x100"}) {
    const double b2 = figure_or_nan(ks, std::string("beta2_K") + tag);
    const double lhs = figure_or_nan(ks, std::string("lhs10_corner_K") + tag);
    const double rhs = figure_or_nan(ks, std::string("rhs10_corner_K") + tag);
    krows.push_back({std::string(tag).substr(1) + " K", fmt_num(b2), fmt_num(lhs), fmt_num(rhs),
                     std::isfinite(lhs) && std::isfinite(rhs) ? (lhs > rhs ? "holds" : "fails") : "n/a"});
  }
  s += table({"gain", "beta2 [1/s^2]", md_escape("LHS(10) = sum K_i s_i sw(s_i) [W]"),
              md_escape("RHS(10) = beta2 mu |s||e| + 1/2 beta1 |s|^2 [W]"), "(10) at the corner"},
             krows);
  return s;
}

}  // namespace

std::string k_analysis_section(const campaign::Results& r) {
  std::string s = heading(2, "K analysis") + k_region_text(r);
  const std::string figures = k_figures_table(r);
  if (figures.empty()) return s + "Obligation O10 did not run: no K analysis.\n\n";
  return s + figures + k_scaling_text(r);
}

std::string properties_section(const campaign::Results& r) {
  std::string s = heading(2, "Property suite");
  const campaign::EvidenceGroup* g = r.group(campaign::groups::kProperties);
  if (!g) return s + "The property suite did not run.\n\n";
  s += "rapidcheck properties over random states, trajectories, disturbances and parameter deviations within the "
       "region: " +
       std::to_string(r.study.properties.cases) + " cases each, base seed " + std::to_string(r.study.properties.seed) +
       " (each property's own seed is derived from it and its id). A "
       "failure shows its shrunk counterexample and the command that replays it.\n\n";
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> layers;
  for (const auto& e : g->items) {
    const std::string layer = gate::case_name(campaign::groups::kProperties, e.id);
    if (std::find(layers.begin(), layers.end(), layer) == layers.end()) layers.push_back(layer);
  }
  for (const auto& layer : layers) {
    const auto items = property_layer(r, layer);
    std::size_t failed = 0, cases = 0;
    for (const auto& e : items) {
      failed += e.verdict != Verdict::Pass;
      cases += e.samples;
    }
    rows.push_back({link(layer, campaign::groups::section_anchor(campaign::groups::kProperties, layer)),
                    std::to_string(items.size()), std::to_string(cases), std::to_string(failed),
                    verdict_md(overall(items))});
  }
  s += table({"group", "properties", "cases evaluated", "not passing", "verdict"}, rows);
  for (const auto& layer : layers) {
    const auto items = property_layer(r, layer);
    s += heading(3, "Property group " + layer);
    s += evidence_block(items, r.repro.config_source);
    for (const auto& e : items) {
      if (e.verdict == Verdict::Pass) continue;
      s += "Replay " + md_code(e.id) + ": " + md_code(replay_command(r, e)) + "\n\n";
    }
  }
  if (const campaign::EvidenceGroup* c = r.group(campaign::groups::kPropertyClaims); c && !c->items.empty()) {
    s += heading(3, "Comparison properties (not gated)");
    s += "The paper's performance claims of Section 5 as properties on equal terms: reported with their verdict, "
         "not part of the gate (a controller may be stable without beating computed torque).\n\n";
    s += evidence_block(c->items, r.repro.config_source);
    for (const auto& e : c->items) {
      if (e.verdict == Verdict::Pass) continue;
      s += "Replay " + md_code(e.id) + ": " + md_code(replay_command(r, e)) + "\n\n";
    }
  }
  return s;
}

}  // namespace afsmc::reports::sections
