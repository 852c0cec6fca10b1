#include "reports/markdown.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/errors.hpp"
#include "reports/errata.hpp"
#include "reports/evidence_text.hpp"
#include "reports/figures.hpp"
#include "reports/gate.hpp"
#include "reports/results_json.hpp"
#include "reports/svg_plot.hpp"
#include "reports/text_format.hpp"
#include "reports/traceability.hpp"

namespace afsmc::reports {
namespace {

// ---------------------------------------------------------------------------------------------------
// Small Markdown builders.

std::string link(const std::string& text, const std::string& anchor) { return "[" + text + "](#" + anchor + ")"; }

std::string verdict_md(Verdict v) { return std::string("**") + to_string(v) + "**"; }

std::string table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows) {
  std::string t = "|";
  for (const auto& h : head) t += " " + h + " |";
  t += "\n|";
  for (std::size_t i = 0; i < head.size(); ++i) t += " --- |";
  t += "\n";
  for (const auto& r : rows) {
    t += "|";
    for (const auto& c : r) t += " " + (c.empty() ? std::string(" ") : c) + " |";
    t += "\n";
  }
  return t + "\n";
}

std::string heading(int level, const std::string& text) { return std::string(static_cast<std::size_t>(level), '#') + " " + text + "\n\n"; }

// Counterexample with 4 significant digits, for table cells.
std::string point_short(const Evidence& e) {
  std::string s;
  for (const auto& [name, v] : e.counterexample) {
    if (!s.empty()) s += ", ";
    s += name + " = " + fmt_vec(v);
  }
  return s;
}

std::string figures_text(const Evidence& e) {
  std::string s;
  for (const auto& [k, v] : e.figures) {
    if (k == "points_evaluated" || k == "points_not_evaluated" || k == "points_violating") continue;
    s += (s.empty() ? "" : ", ") + k + " = " + fmt_num(v);
  }
  return s;
}

// A table of evidence with, below it, the full counterexamples of what did not pass and every note.
std::string evidence_block(const std::vector<Evidence>& items, bool show_figures = true) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& e : items) {
    rows.push_back({md_code(e.id), md_escape(e.claim), verdict_md(e.verdict), std::to_string(e.samples),
                    md_escape(key_figure(e)), md_escape(point_short(e))});
  }
  std::string s = table({"check", "claim", "verdict", "points", "worst (tolerance)", "at"}, rows);
  std::string details;
  for (const auto& e : items) {
    std::string lines;
    if (!e.region.empty()) lines += "  - region: " + md_escape(e.region) + "\n";
    if (e.seed) lines += "  - seed: " + std::to_string(*e.seed) + "\n";
    if (e.solver_runs) lines += "  - solver runs: " + std::to_string(e.solver_runs) + "\n";
    if (!e.solver_status.empty()) lines += "  - solver status: " + md_escape(solver_status_summary(e)) + "\n";
    if (e.verdict != Verdict::Pass && !e.counterexample.empty())
      lines += "  - counterexample (exact): " + md_code(counterexample_text(e)) + "\n";
    if (show_figures) {
      const std::string f = figures_text(e);
      if (!f.empty()) lines += "  - figures: " + md_escape(f) + "\n";
    }
    for (const auto& n : e.notes) lines += "  - " + md_escape(n) + "\n";
    if (!lines.empty()) details += "- " + md_code(e.id) + " (" + md_escape(e.equation) + ")\n" + lines;
  }
  if (!details.empty()) s += details + "\n";
  return s;
}

std::string figure_md(const NamedFigure& f) {
  return "![" + md_escape(f.caption) + "](" + f.file + ")\n\n*" + md_escape(f.caption) + "*\n\n";
}

const EvidenceGroup kEmpty{};
const EvidenceGroup& group_or_empty(const Results& r, const std::string& key) {
  const EvidenceGroup* g = r.group(key);
  return g ? *g : kEmpty;
}

std::string vec3(const Vec3<double>& v) { return fmt_vec({v[0], v[1], v[2]}); }

// ---------------------------------------------------------------------------------------------------
// Sections.

std::string header(const Results& r, const RenderOptions& o) {
  std::string s = heading(1, "Stability report: study " + md_escape(r.study_name));
  if (!o.header_note.empty()) s += "> " + o.header_note + "\n\n";
  if (!r.study_description.empty()) s += md_escape(r.study_description) + "\n\n";
  s += "Controller under test: " + md_code(r.controller) + " (law " + md_code(r.law) + ", switching " +
       md_code(r.switching) + ", K = " + vec3(r.study.controller.switching.K) + ", phi = " +
       vec3(r.study.controller.switching.phi) + "); plant model " + md_code(r.plant_variant) + ", nominal model " +
       md_code(r.nominal_variant) + ". Configuration hash (FNV-1a 64 of the canonical TOML) " +
       md_code(r.repro.config_hash) + (r.repro.quick ? "; **quick mode** (see " + link("Reproducibility", "reproducibility") + ")" : "") +
       ".\n\n";
  if (!o.command.empty()) s += "Produced by " + md_code(o.command) + ".\n\n";
  const Verdict v = overall_gating(r);
  s += "**Overall verdict: " + std::string(to_string(v)) + "** (every gating check; the paper's claims and the errata " +
       "are reported, not gated).\n\n";
  s += "Contents: " + link("Verdict summary", "verdict-summary") + " - " + link("Traceability", "traceability") + " - " +
       link("The paper's claims", "the-papers-claims") + " - " + link("Errata", "errata") + " - " +
       link("Model structural checks", "model-structural-checks") + " - " +
       link("Fuzzy tuner checks", "fuzzy-tuner-checks") + " - " + link("Proof obligations", "proof-obligations") +
       " - " + link("K analysis", "k-analysis") + " - " + link("Closed-loop scenarios", "closed-loop-scenarios") +
       " - " + link("Controller comparison", "controller-comparison") + " - " +
       link("Monte Carlo robustness", "monte-carlo-robustness") + " - " + link("Property suite", "property-suite") +
       " - " + link("Reproducibility", "reproducibility") + " - [Timings](timings.md)\n\n";
  return s;
}

std::string verdict_summary(const Results& r) {
  std::string s = heading(2, "Verdict summary");
  s += "One row per gating check group (the gate's test cases): model checks, fuzzy tuner checks, each proof "
       "obligation, each property group, each scenario of the controller under test and the Monte Carlo campaign.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : gate_cases(r))
    rows.push_back({md_escape(c.suite), md_code(c.name), verdict_md(c.verdict), md_escape(c.figure),
                    c.anchor.empty() ? "" : link("section", c.anchor)});
  s += table({"group", "case", "verdict", "key figure", "see"}, rows);
  std::vector<std::vector<std::string>> info;
  for (const auto& g : r.groups)
    if (!g.gating)
      info.push_back({md_escape(g.title), verdict_md(overall(g.items)), std::to_string(g.items.size()),
                      link("section", section_anchor(g.key, ""))});
  if (!info.empty()) {
    s += "Reported, not gated:\n\n";
    s += table({"group", "combined verdict", "checks", "see"}, info);
  }
  return s;
}

// "Plant model: 6 PASS; Reference ...: 4 FAIL (`a`, `b`), 2 INCONCLUSIVE (`c`)" for the evidence of one row.
std::string checks_by_group(const std::vector<std::pair<const EvidenceGroup*, const Evidence*>>& ev) {
  std::string out;
  std::vector<const EvidenceGroup*> groups;
  for (const auto& [g, e] : ev)
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  for (const EvidenceGroup* g : groups) {
    std::string part = md_escape(g->title) + (g->gating ? "" : " (not gated)") + ":";
    for (Verdict v : {Verdict::Fail, Verdict::Inconclusive, Verdict::Pass}) {
      std::string ids;
      std::size_t n = 0;
      for (const auto& [gg, e] : ev) {
        if (gg != g || e->verdict != v) continue;
        ++n;
        ids += (ids.empty() ? "" : ", ") + md_code(e->id);
      }
      if (n) part += " " + std::to_string(n) + " " + to_string(v) + " (" + ids + ");";
    }
    part.pop_back();
    out += (out.empty() ? "" : "<br>") + part;
  }
  return out;
}

std::string traceability(const Results& r) {
  std::string s = heading(2, "Traceability");
  s += "Each equation, Figure 2 and each claim of Sections 4-5, the checks whose evidence is tagged with it, and "
       "their verdicts, by group. The verdict column combines the gating checks only; groups marked \"not gated\" "
       "(the reference models behind the errata, the errata experiments, the paper's claims) are shown for what "
       "they decide.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& row : trace(r)) {
    Verdict v = Verdict::Pass;
    bool any_gating = false;
    const Evidence* worst = nullptr;
    for (const auto& [g, e] : row.evidence) {
      if (!g->gating) continue;
      v = any_gating ? combine(v, e->verdict) : e->verdict;
      any_gating = true;
      if (!worst || (e->verdict != Verdict::Pass && worst->verdict == Verdict::Pass) ||
          (e->verdict == Verdict::Fail && worst->verdict != Verdict::Fail))
        worst = e;
    }
    rows.push_back({md_escape(row.item.item), md_escape(row.item.paper),
                    row.evidence.empty() ? "no check" : checks_by_group(row.evidence),
                    any_gating ? verdict_md(v) : (row.evidence.empty() ? "not covered" : "reported only"),
                    worst ? md_escape(worst->id + ": " + key_figure(*worst)) : ""});
  }
  s += table({"item", "the paper", "checks by group", "verdict", "deciding evidence"}, rows);
  return s;
}

std::string claims(const Results& r) {
  std::string s = heading(2, "The paper's claims");
  s += "Each claim of Sections 3-5 against what the suite measured. Claims are judged on the AFSMC runs (the "
       "paper's controller) with this study's settings; the thresholds are in the claim text.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& e : group_or_empty(r, "claims").items) {
    std::string found = key_figure(e);
    const std::string f = figures_text(e);
    if (!f.empty()) found += "; " + f;
    rows.push_back({md_escape(e.claim), md_escape(e.equation), verdict_md(e.verdict), md_escape(found)});
  }
  s += table({"claim", "where", "holds?", "what the suite found"}, rows);
  for (const auto& e : group_or_empty(r, "claims").items)
    for (const auto& n : e.notes) s += "- " + md_code(e.id) + ": " + md_escape(n) + "\n";
  return s + "\n";
}

std::string errata(const Results& r) {
  std::string s = heading(2, "Errata");
  s += "Where the printed paper and the derived or consistent form differ. *Confirmed*: the printed form's check "
       "FAILs and the derived form's check PASSes; *not confirmed*: the printed form holds; *undecided*: a check is "
       "missing or inconclusive; *editorial*: text only, nothing to compute.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& f : judge_errata(r))
    rows.push_back({md_escape(f.erratum.place), md_escape(f.erratum.printed), md_escape(f.erratum.derived),
                    std::string("**") + to_string(f.status) + "**", f.finding});
  s += table({"where", "printed", "derived / right", "status", "deciding evidence"}, rows);
  s += "The experiments behind the eq. (3) entry (the printed and the derived law on the consistent plant):\n\n";
  s += evidence_block(group_or_empty(r, "errata").items);
  return s;
}

std::string model_section(const Results& r) {
  std::string s = heading(2, "Model structural checks");
  s += "Structural identities over the region's (q, q_dot) box: its 64 corners, then seeded uniform points. The "
       "plant and the nominal model are gated; the two reference models decide the errata of eq. (2).\n\n";
  for (const char* key : {"model.plant", "model.nominal", "model.reference.printed", "model.reference.lagrangian"}) {
    const EvidenceGroup* g = r.group(key);
    if (!g) continue;
    s += heading(3, md_escape(g->title) + (g->gating ? "" : " (not gated)"));
    s += evidence_block(g->items);
  }
  return s;
}

// The command that replays one property of the suite with its seed and case count.
std::string replay_command(const Results& r, const Evidence& e) {
  const std::string config =
      r.repro.config_source.rfind("built-in default", 0) == 0 ? "" : " --config " + r.repro.config_source;
  return "afsmc check" + config + " --only " + e.id + " --cases " + std::to_string(r.study.properties.cases) +
         " --seed " + std::to_string(r.study.properties.seed);
}

// The property evidence of one layer ("P.fuzzy"), in suite order.
std::vector<Evidence> property_layer(const Results& r, const std::string& layer) {
  std::vector<Evidence> out;
  if (const EvidenceGroup* g = r.group("properties"))
    for (const auto& e : g->items)
      if (case_name("properties", e.id) == layer) out.push_back(e);
  return out;
}

std::string fuzzy_section(const Results& r) {
  std::string s = heading(2, "Fuzzy tuner checks");
  const auto items = property_layer(r, "P.fuzzy");
  if (items.empty()) return s + "The fuzzy tuner checks (property layer P.fuzzy) did not run.\n\n";
  s += "The lambda tuner of eq. (4) and Figure 2 (" + md_escape(r.study.controller.fuzzy.membership ==
                                                               control::Membership::Triangular
                                                           ? "triangular"
                                                           : "gaussian") +
       " memberships, singletons S..L = " +
       fmt_vec({r.study.controller.fuzzy.output.begin(), r.study.controller.fuzzy.output.end()}) +
       "): the property layer P.fuzzy of the " + link("Property suite", "property-suite") + ", gated there.\n\n";
  return s + evidence_block(items);
}

std::string obligations_section(const Results& r) {
  std::string s = heading(2, "Proof obligations");
  const EvidenceGroup* g = r.group("obligations");
  if (!g) return s + "The proof obligations did not run.\n\n";
  s += "The stability argument of eqs. (5)-(10), step by step; worst cases by Ipopt multi-start searches (every "
       "optimum re-evaluated in double) against random sampling with the same budget.\n\n";
  std::vector<std::string> names;
  for (const auto& e : g->items) {
    const std::string n = case_name("obligations", e.id);
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  }
  for (const auto& n : names) {
    std::vector<Evidence> items;
    for (const auto& e : g->items)
      if (case_name("obligations", e.id) == n) items.push_back(e);
    s += heading(3, "Obligation " + n);
    s += "Covers " + md_escape(items.front().equation) + ". Verdict " + verdict_md(overall(items)) + ".\n\n";
    s += evidence_block(items);
  }
  return s;
}

double figure_or_nan(const Evidence* e, const std::string& name) {
  if (!e) return std::nan("");
  const auto it = e->figures.find(name);
  return it == e->figures.end() ? std::nan("") : it->second;
}

std::string k_analysis(const Results& r) {
  std::string s = heading(2, "K analysis");
  const auto& sw = r.study.controller.switching;
  const auto& R = r.study.region;
  s += "Gain condition (10) against the configured switching gains K = " + vec3(sw.K) + " (" + md_escape(r.switching) +
       " switching, phi = " + vec3(sw.phi) + ") over the region |e| <= " + vec3(R.e_max) + ", |e_dot| <= " +
       vec3(R.ed_max) + ", |q_dot| <= " + vec3(R.qd_max) + ", |f_ext| <= " + vec3(R.fext_max) +
       ", parameter deviation " + fmt_num(R.parameter_deviation) + ".\n\n";
  const Evidence* adequacy = r.find("O10.adequacy");
  const Evidence* scale = r.find("O10.gain_scale");
  const Evidence* soundness = r.find("O10.soundness");
  const Evidence* decrease = r.find("O10.decrease");
  if (!adequacy && !scale) return s + "Obligation O10 did not run: no K analysis.\n\n";
  const Evidence* any = adequacy ? adequacy : scale;
  const double c = figure_or_nan(scale, "sufficient_gain_scale");
  const double rho = figure_or_nan(adequacy, "covered_error_scale");
  const bool certificate = scale && scale->verdict == Verdict::Fail && !std::isnan(figure_or_nan(scale, "certificate_min_over_c"));
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"configured K", vec3(sw.K), "the study"});
  rows.push_back({"constants of (9): beta1 = sup |M_dot|, beta2 = sup |lambda_dot|, mu = sup |M|",
                  fmt_num(figure_or_nan(any, "beta1")) + ", " + fmt_num(figure_or_nan(any, "beta2")) + ", " +
                      fmt_num(figure_or_nan(any, "mu")),
                  "O9 (searched over the region)"});
  if (adequacy)
    rows.push_back({"largest violation of (10) with the configured K: max RHS(10) - LHS(10)", fmt_num(adequacy->worst),
                    "O10.adequacy " + std::string(to_string(adequacy->verdict))});
  std::string required;
  if (certificate) required = "none: no uniform scale of K satisfies (10) over the region (certificate)";
  else if (std::isfinite(c)) required = fmt_num(c) + " x K = " + vec3(c * sw.K);
  else required = "not determined";
  if (scale) rows.push_back({"required K (least uniform scale found)", required, "O10.gain_scale " + std::string(to_string(scale->verdict))});
  if (!std::isnan(rho))
    rows.push_back({"region the configured K covers: error-box scale rho", fmt_num(rho) + ": |e| < " + vec3(rho * R.e_max) +
                        ", |e_dot| < " + vec3(rho * R.ed_max),
                    "O10.adequacy"});
  const double reach = figure_or_nan(adequacy, "covered_box_max_s_over_phi");
  if (!std::isnan(reach))
    rows.push_back({"largest |s_i| / phi_i inside that box", fmt_num(reach),
                    reach < 1.0 ? "below 1: the covered box lies inside the boundary layer" : "reaches outside the boundary layer"});
  if (decrease) rows.push_back({"max dV/dt over the region", fmt_num(decrease->worst), "O10.decrease " + std::string(to_string(decrease->verdict))});
  if (soundness) rows.push_back({"max dV/dt where (10) holds", fmt_num(soundness->worst), "O10.soundness " + std::string(to_string(soundness->verdict))});
  std::vector<std::vector<std::string>> esc;
  for (auto& row : rows) esc.push_back({md_escape(row[0]), md_escape(row[1]), md_escape(row[2])});
  s += table({"quantity", "value", "from"}, esc);
  for (const Evidence* e : {adequacy, scale})
    if (e)
      for (const auto& n : e->notes) s += "- " + md_code(e->id) + ": " + md_escape(n) + "\n";
  return s + "\n";
}

std::string metrics_table(const ScenarioRun& run) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& f : sim::joint_metric_fields()) {
    std::vector<std::string> row{md_escape(f.name)};
    for (const auto& j : run.metrics.joint) row.push_back(fmt_num(j.*f.value));
    rows.push_back(row);
  }
  return table({"metric", "joint 1", "joint 2", "joint 3"}, rows);
}

std::string scenarios_section(const Results& r, const RenderOptions& o) {
  std::string s = heading(2, "Closed-loop scenarios");
  s += "Each scenario of the study under the controller under test (" + md_code(r.controller) +
       "), simulated by CVODE; figures reproduce the paper's Figures 3-6 and add what the paper does not show "
       "(torques, s, V, lambda). The CSV data hold every " + std::to_string(o.csv_every) +
       "-th sample (and the last) of each run; `afsmc simulate --csv` writes every sample.\n\n";
  for (const auto& sc : r.study.scenarios) {
    const ScenarioRun* run = nullptr;
    for (const auto& x : r.runs)
      if (x.scenario == sc.name && x.under_test) run = &x;
    s += heading(3, "Scenario " + sc.name);
    if (!sc.description.empty()) s += md_escape(sc.description) + "\n\n";
    if (!run) {
      s += "Not run.\n\n";
      continue;
    }
    s += "Status " + md_code(run->status) + ": " + md_escape(run->message) + " (end time " + fmt_num(run->end_time) +
         " s, " + std::to_string(run->series.size()) + " samples). V = 1/2 s^T M s increased on " +
         std::to_string(run->metrics.lyapunov_increases) + " of " +
         std::to_string(run->metrics.lyapunov_intervals_outside) +
         " sample intervals that started outside the boundary layer. Data: [" + run_csv_file(*run) + "](" +
         run_csv_file(*run) + ").\n\n";
    s += metrics_table(*run);
    for (const auto& f : run_figures(*run)) s += figure_md(f);
  }
  return s;
}

std::string comparison_section(const Results& r) {
  std::string s = heading(2, "Controller comparison");
  s += "AFSMC against conventional SMC (constant lambda = " + vec3(r.study.controller.lambda) +
       ") and computed-torque PD (kp = " + vec3(r.study.controller.kp) + ", kd = " + vec3(r.study.controller.kd) +
       "), each with this study's nominal model, switching and scenarios. Per joint as j1 / j2 / j3; settling and "
       "overshoot are the largest over the joints.\n\n";
  auto triple = [](const ScenarioRun& run, double sim::JointMetrics::*m) {
    return fmt_num(run.metrics.joint[0].*m) + " / " + fmt_num(run.metrics.joint[1].*m) + " / " +
           fmt_num(run.metrics.joint[2].*m);
  };
  auto largest = [](const ScenarioRun& run, double sim::JointMetrics::*m) {
    double x = 0.0;
    for (const auto& j : run.metrics.joint) x = std::isnan(j.*m) || std::isnan(x) ? std::nan("") : std::max(x, j.*m);
    return fmt_num(x);
  };
  std::vector<std::vector<std::string>> rows;
  for (const auto& run : r.runs)
    rows.push_back({md_code(run.scenario), md_code(run.controller) + (run.under_test ? " (under test)" : ""),
                    md_code(run.status), triple(run, &sim::JointMetrics::iae),
                    largest(run, &sim::JointMetrics::settling_time), largest(run, &sim::JointMetrics::overshoot_pct),
                    triple(run, &sim::JointMetrics::peak_torque), triple(run, &sim::JointMetrics::chattering)});
  s += table({"scenario", "controller", "status", "IAE", "settling [s]", "overshoot [%]", "peak torque",
              "chattering (TV of tau)"},
             rows);
  s += "Settling: n/a when a joint never entered its 2 % band for good. Chattering: total variation of the torque "
       "over the run.\n\n";
  std::vector<std::string> done;
  for (const auto& run : r.runs) {
    if (std::find(done.begin(), done.end(), run.scenario) != done.end()) continue;
    done.push_back(run.scenario);
    s += figure_md(comparison_figure(r, run.scenario));
  }
  return s;
}

std::string monte_carlo_section(const Results& r) {
  std::string s = heading(2, "Monte Carlo robustness");
  const MonteCarloReport& mc = r.monte_carlo;
  if (!mc.ran) return s + "The Monte Carlo campaign did not run.\n\n";
  const auto& c = mc.config;
  s += "Scenario " + md_code(mc.scenario) + ", " + std::to_string(mc.summary.runs) + " runs (seed " +
       std::to_string(c.seed) + "): initial positions uniform in q0 +/- " + vec3(c.q0_spread) +
       ", plant masses and inertia x(1 +/- " + fmt_num(c.parameter_deviation) + ") against the fixed nominal model" +
       (c.random_disturbance ? ", seeded noise disturbance of the scenario's amplitude" : "") + ".\n\n";
  s += std::to_string(mc.summary.complete) + " runs ended ok, " + std::to_string(mc.summary.failures) + " did not; " +
       std::to_string(mc.summary.lyapunov_monotone) +
       " complete runs had V non-increasing outside the boundary layer.\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : mc.summary.metrics) {
    std::vector<std::string> row{md_escape(m.name)};
    for (std::size_t i = 0; i < 3; ++i)
      row.push_back(fmt_num(m.mean[i]) + " [" + fmt_num(m.min[i]) + ", " + fmt_num(m.max[i]) + "]" +
                    (m.undefined[i] ? " (" + std::to_string(m.undefined[i]) + " undefined)" : ""));
    rows.push_back(row);
  }
  s += table({"metric: mean [min, max]", "joint 1", "joint 2", "joint 3"}, rows);
  if (!mc.failures.empty()) {
    s += "Runs that did not end ok:\n\n";
    for (const auto& f : mc.failures) s += "- " + md_escape(f) + "\n";
    s += "\n";
  }
  s += evidence_block(group_or_empty(r, "monte_carlo").items);
  return s;
}

std::string properties_section(const Results& r) {
  std::string s = heading(2, "Property suite");
  const EvidenceGroup* g = r.group("properties");
  if (!g) return s + "The property suite did not run.\n\n";
  s += "rapidcheck properties over random states, trajectories, disturbances and parameter deviations within the "
       "region: " + std::to_string(r.study.properties.cases) + " cases each, base seed " +
       std::to_string(r.study.properties.seed) + " (each property's own seed is derived from it and its id). A "
       "failure shows its shrunk counterexample and the command that replays it.\n\n";
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> layers;
  for (const auto& e : g->items) {
    const std::string layer = case_name("properties", e.id);
    if (std::find(layers.begin(), layers.end(), layer) == layers.end()) layers.push_back(layer);
  }
  for (const auto& layer : layers) {
    const auto items = property_layer(r, layer);
    std::size_t failed = 0, cases = 0;
    for (const auto& e : items) {
      failed += e.verdict != Verdict::Pass;
      cases += e.samples;
    }
    rows.push_back({link(layer, section_anchor("properties", layer)), std::to_string(items.size()),
                    std::to_string(cases), std::to_string(failed), verdict_md(overall(items))});
  }
  s += table({"group", "properties", "cases evaluated", "not passing", "verdict"}, rows);
  for (const auto& layer : layers) {
    const auto items = property_layer(r, layer);
    s += heading(3, "Property group " + layer);
    s += evidence_block(items);
    for (const auto& e : items) {
      if (e.verdict == Verdict::Pass) continue;
      s += "Replay " + md_code(e.id) + ": " + md_code(replay_command(r, e)) + "\n\n";
    }
  }
  return s;
}

std::string reproducibility(const Results& r) {
  const auto& p = r.repro;
  std::string s = heading(2, "Reproducibility");
  s += "- study: " + md_code(p.study_name) + " from " + md_escape(p.config_source) + "\n";
  s += "- configuration hash (FNV-1a 64 of `afsmc config --print`): " + md_code(p.config_hash) + "\n";
  s += "- configuration actually run: " + md_code(p.effective_hash) +
       (p.quick ? " (quick mode)" : " (the same: no --quick)") + "\n";
  for (const auto& c : p.effective_changes) s += "  - " + md_escape(c) + "\n";
  s += "- seeds:\n";
  for (const auto& [k, v] : p.seeds) s += "  - " + md_code(k) + " = " + std::to_string(v) + "\n";
  s += "- afsmc-verify " + md_escape(p.afsmc_version) + ", git commit " + md_code(p.git_commit) + "\n";
  s += "- libraries (from their headers' version macros):\n";
  for (const auto& [k, v] : p.versions) s += "  - " + md_escape(k) + ": " + md_escape(v) + "\n";
  s += "- machine-readable: [results.json](results.json); the configuration: `afsmc config --config F --print`\n\n";
  s += heading(2, "Timings");
  s += "Wall-clock times vary from run to run, so they are in [timings.md](timings.md): this file stays "
       "byte-identical for the same configuration and seeds.\n";
  return s;
}

}  // namespace

std::string section_anchor(const std::string& group_key, const std::string& case_name) {
  if (group_key.rfind("model.", 0) == 0) return "model-structural-checks";
  if (group_key == "obligations") return case_name.empty() ? "proof-obligations" : md_anchor("Obligation " + case_name);
  if (group_key == "properties") return case_name.empty() ? "property-suite" : md_anchor("Property group " + case_name);
  if (group_key == "scenarios") {
    // case "scenario.<name>.<controller>"
    const auto a = case_name.find('.'), b = case_name.rfind('.');
    if (a == std::string::npos || b == a) return "closed-loop-scenarios";
    return md_anchor("Scenario " + case_name.substr(a + 1, b - a - 1));
  }
  if (group_key == "monte_carlo") return "monte-carlo-robustness";
  if (group_key == "claims") return "the-papers-claims";
  if (group_key == "errata") return "errata";
  return "verdict-summary";
}

std::string render_stability_md(const Results& r, const RenderOptions& o) {
  return header(r, o) + verdict_summary(r) + traceability(r) + claims(r) + errata(r) + model_section(r) +
         fuzzy_section(r) + obligations_section(r) + k_analysis(r) + scenarios_section(r, o) + comparison_section(r) +
         monte_carlo_section(r) + properties_section(r) + reproducibility(r);
}

std::vector<ReportFile> render_report(const Results& r, const RenderOptions& o) {
  std::vector<ReportFile> files;
  files.push_back({"stability.md", render_stability_md(r, o)});
  for (const auto& run : r.runs) {
    if (run.under_test)
      for (const auto& f : run_figures(run)) files.push_back({f.file, render_svg(f.figure)});
    files.push_back({run_csv_file(run), run_csv(run, o.csv_every)});
  }
  std::vector<std::string> done;
  for (const auto& run : r.runs) {
    if (std::find(done.begin(), done.end(), run.scenario) != done.end()) continue;
    done.push_back(run.scenario);
    const NamedFigure f = comparison_figure(r, run.scenario);
    files.push_back({f.file, render_svg(f.figure)});
  }
  files.push_back({"results.json", results_json(r).dump(2) + "\n"});
  return files;
}

std::string render_timings_md(const Timings& t, const Results& r) {
  std::string s = heading(1, "Timings: study " + md_escape(r.study_name));
  s += "Wall-clock seconds per step of `afsmc report` (not deterministic; [the report](stability.md) is).\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& [name, sec] : t.steps) rows.push_back({md_escape(name), fmt_num(sec, 3)});
  rows.push_back({"**total**", fmt_num(t.total(), 3)});
  return s + table({"step", "seconds"}, rows);
}

void write_report(const std::string& dir, const Results& r, const Timings& t, const RenderOptions& o) {
  namespace fs = std::filesystem;
  auto files = render_report(r, o);
  files.push_back({"timings.md", render_timings_md(t, r)});
  for (const auto& f : files) {
    const fs::path path = fs::path(dir) / f.path;
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    if (ec) throw IoError("cannot create directory '" + path.parent_path().string() + "': " + ec.message());
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << f.content;
    out.close();
    if (!out) throw IoError("cannot write '" + path.string() + "'");
  }
}

}  // namespace afsmc::reports
