#include "reports/tuning_text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "campaign/groups.hpp"
#include "campaign/tuning_evidence.hpp"
#include "common/special_values.hpp"
#include "common/text_format.hpp"
#include "reports/markdown_blocks.hpp"
#include "reports/report_sections.hpp"

namespace afsmc::reports {
namespace {

using namespace md;

const Evidence* tuning_item(const campaign::EvidenceGroup& g, const std::string& id) {
  for (const auto& e : g.items)
    if (e.id == id) return &e;
  return nullptr;
}

// The scalar summaries the sensitivity shows, per evaluation.
struct Summary {
  const char* label;
  const char* unit;
  double (*value)(const tuning::Evaluation&);
};
const std::vector<Summary>& summaries() {
  static const std::vector<Summary> s{
      {"worst-joint settling", "s", [](const tuning::Evaluation& e) { return e.max_settling(); }},
      {"largest overshoot", "% of step", [](const tuning::Evaluation& e) { return e.overshoot_pct; }},
      {"IAE summed over joints", "rad s + m s", [](const tuning::Evaluation& e) { return e.iae.sum(); }},
      {"peak torque / limit", "max over joints", [](const tuning::Evaluation& e) { return e.peak_ratio; }},
  };
  return s;
}

std::string range_text(const std::vector<double>& v) {
  double lo = kNaN, hi = kNaN;
  int missing = 0;
  for (const double x : v) {
    if (std::isnan(x)) {
      ++missing;
      continue;
    }
    lo = std::isnan(lo) ? x : std::min(lo, x);
    hi = std::isnan(hi) ? x : std::max(hi, x);
  }
  std::string s = std::isnan(lo) ? std::string("n/a") : fmt_num(lo) + " .. " + fmt_num(hi);
  if (missing) s += " (" + std::to_string(missing) + " runs failed)";
  return s;
}

std::string file_part(std::string name) {
  std::replace(name.begin(), name.end(), '.', '-');
  std::replace(name.begin(), name.end(), '_', '-');
  return name;
}

// The Pareto figure's file: shown in the body, listed apart from the sensitivity figures.
constexpr char kParetoFigure[] = "figures/tuning-pareto.svg";

}  // namespace

std::vector<NamedFigure> tuning_figures(const tuning::TuneResult& t) {
  std::vector<NamedFigure> out;
  NamedFigure pareto{kParetoFigure,
                     "Pareto fronts of settling time against peak torque per joint, every controller searched under "
                     "the same actuator limit",
                     {}};
  pareto.figure.title = "Settling time against peak torque (Pareto fronts of the searches)";
  pareto.figure.xlabel = "peak |tau_j| / actuator limit_j";
  for (int j = 0; j < 3; ++j) {
    PlotPanel p;
    p.title = "joint " + std::to_string(j + 1) + " (limit " + fmt_num(t.limit[j]) + (j == 0 ? " N m)" : " N)");
    p.ylabel = "settling [s]";
    for (std::size_t c = 0; c < t.controllers.size(); ++c) {
      PlotSeries s;
      s.label = control::to_string(t.controllers[c].kind);
      s.color = static_cast<int>(c);
      for (const auto& pt : t.controllers[c].pareto[static_cast<std::size_t>(j)]) {
        s.x.push_back(pt.torque_ratio);
        s.y.push_back(pt.settling);
      }
      p.series.push_back(std::move(s));
    }
    PlotSeries claim{"claim " + fmt_num(t.requirements.settling_limit) + " s",
                     {0.0, 1.0},
                     {t.requirements.settling_limit, t.requirements.settling_limit},
                     true,
                     6};
    p.series.push_back(std::move(claim));
    p.log_y = true;
    pareto.figure.panels.push_back(std::move(p));
  }
  out.push_back(std::move(pareto));
  if (!t.sensitivity) return out;
  // One figure per parameter: its components as series, each summary a panel, x the position in the range.
  const tuning::Sensitivity& sens = *t.sensitivity;
  std::vector<std::string> params;
  for (const auto& sw : sens.sweeps)
    if (std::find(params.begin(), params.end(), sw.dim.parameter) == params.end()) params.push_back(sw.dim.parameter);
  for (const auto& param : params) {
    NamedFigure f{"figures/tuning-sensitivity-" + file_part(param) + ".svg",
                  "One-at-a-time sweep of " + param + " around the study's tuning",
                  {}};
    f.figure.title = "Sensitivity to " + param + " (others at the study's values)";
    f.figure.xlabel = "position in [min, max] (log scale; 0 = min, 1 = max)";
    for (const auto& sum : summaries()) {
      PlotPanel p;
      p.title = sum.label;
      p.ylabel = sum.unit;
      for (const auto& sw : sens.sweeps) {
        if (sw.dim.parameter != param) continue;
        PlotSeries s;
        s.label = sw.dim.name;
        for (const auto& pt : sw.points) {
          s.x.push_back(pt.unit.empty() ? kNaN : pt.unit[static_cast<std::size_t>(&sw - sens.sweeps.data())]);
          s.y.push_back(sum.value(pt));
        }
        p.series.push_back(std::move(s));
      }
      f.figure.panels.push_back(std::move(p));
    }
    out.push_back(std::move(f));
  }
  return out;
}

std::string tuning_evaluations_csv(const tuning::TuneResult& t) {
  std::string s =
      "controller,index,stage,outcome,cost,peak_ratio,settling1,settling2,settling3,peak1,peak2,peak3,"
      "overshoot_pct,iae1,iae2,iae3,parameters,reason\n";
  for (const auto& c : t.controllers)
    for (std::size_t k = 0; k < c.search.evaluations.size(); ++k) {
      const tuning::Evaluation& e = c.search.evaluations[k];
      std::string params;
      for (std::size_t d = 0; d < e.values.size(); ++d)
        params.append(d ? ";" : "").append(c.search.space.dims[d].name).append("=").append(fmt_num(e.values[d], 6));
      std::string reason = e.reason;
      std::replace(reason.begin(), reason.end(), ',', ';');
      std::replace(reason.begin(), reason.end(), '"', '\'');
      s.append(control::to_string(c.kind))
          .append(",")
          .append(std::to_string(k))
          .append(",")
          .append(e.stage)
          .append(",");
      s.append(tuning::to_string(e.outcome))
          .append(",")
          .append(fmt_num(e.cost, 6))
          .append(",")
          .append(fmt_num(e.peak_ratio, 6));
      for (int i = 0; i < 3; ++i) s.append(",").append(fmt_num(e.settling[i], 6));
      for (int i = 0; i < 3; ++i) s.append(",").append(fmt_num(e.peak_torque[i], 6));
      s.append(",").append(fmt_num(e.overshoot_pct, 6));
      for (int i = 0; i < 3; ++i) s.append(",").append(fmt_num(e.iae[i], 6));
      s.append(",").append(params).append(",").append(reason).append("\n");
    }
  return s;
}

std::string tuning_sensitivity_csv(const tuning::TuneResult& t) {
  std::string s = "parameter,value,outcome,max_settling,overshoot_pct,iae_sum,peak_ratio\n";
  if (!t.sensitivity) return s;
  for (const auto& sw : t.sensitivity->sweeps)
    for (const auto& p : sw.points) {
      const std::size_t k = static_cast<std::size_t>(&sw - t.sensitivity->sweeps.data());
      s.append(sw.dim.name)
          .append(",")
          .append(fmt_num(p.values.at(k), 6))
          .append(",")
          .append(tuning::to_string(p.outcome));
      for (const auto& sum : summaries()) s.append(",").append(fmt_num(sum.value(p), 6));
      s.append("\n");
    }
  return s;
}

namespace {

// What the search asked for, how it searched and what that evidence can say.
std::string tuning_method(const tuning::TuneResult& t) {
  return "Requirements (Section 4, thresholds of the claims table): every joint settles into its 2 % band within " +
         fmt_num(t.requirements.settling_limit) + " s on every scenario, no overshoot beyond " +
         fmt_num(t.requirements.overshoot_limit_pct) +
         " % of the step on the constant target, under the actuator limit " + md_escape(fmt_vec3(t.limit)) +
         " [N m, N, N] (the actuators saturate there). Every controller is searched under "
         "the same limit and budget. Method: the study's own point, a seeded Latin hypercube, then a compass pattern "
         "search "
         "(log-scaled ranges), minimising the peak torque / limit among tunings that meet the requirements "
         "(derivative-free: "
         "settling time is not smooth). Screening runs use RK4 at one step per sample; the best tuning is re-run with "
         "the "
         "study's integrator and counts only when that run meets the requirements too. Simulated evidence over the "
         "searched space: it is never a proof that no other tuning exists.\n\n";
}

// Per controller: whether some tuning met the claims, the best one and what it costs.
std::string tuning_best_table(const tuning::TuneResult& t, const campaign::EvidenceGroup& g) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : t.controllers) {
    const std::string name = control::to_string(c.kind);
    const Evidence* e = tuning_item(g, "tuning." + name);
    const tuning::SearchResult& r = c.search;
    std::string best = "none found", peak = "", settle = "";
    if (r.best_verified) {
      best = campaign::tuning_text(r.space, r.best_verified->values);
      peak = fmt_vec3(r.best_verified->peak_torque) + " (" + fmt_num(100 * r.best_verified->peak_ratio, 3) + " %)";
      settle = fmt_vec3(r.best_verified->settling);
    }
    rows.push_back(
        {md_code(name), e ? verdict_md(e->verdict) : "", std::to_string(r.evaluations.size()),
         std::to_string(r.feasible) + " / " + std::to_string(r.infeasible) + " / " + std::to_string(r.unknown),
         md_escape(best), md_escape(peak), md_escape(settle), e ? fmt_num(e->worst) : ""});
  }
  return table({"controller", "claims met by some tuning?", "evaluations", "feasible / infeasible / unknown",
                "best tuning (least peak torque)", "its peak torque (% of limit)", "its settling [s]",
                "fastest worst-joint settling found [s]"},
               rows);
}

std::string tuning_pareto_table(const tuning::TuneResult& t) {
  std::vector<std::vector<std::string>> rows;
  std::string s = std::string("\n![Pareto fronts](") + kParetoFigure + ")\n\n";
  s += "Pareto fronts (settling time of the joint against its peak torque, over every evaluation that ran to its end; "
       "figure above): points on the front, and its fastest settling with the torque it takes.\n\n";
  for (const auto& c : t.controllers)
    for (int j = 0; j < 3; ++j) {
      const auto& f = c.pareto[static_cast<std::size_t>(j)];
      rows.push_back({md_code(control::to_string(c.kind)), "joint " + std::to_string(j + 1), std::to_string(f.size()),
                      f.empty() ? "n/a" : fmt_num(f.back().settling),
                      f.empty() ? "n/a" : fmt_num(f.back().torque_ratio * t.limit[j])});
    }
  s += table({"controller", "joint", "points on the front", "fastest settling [s]", "at peak torque"}, rows);
  return s;
}

// The one-at-a-time sweep around the study's tuning and its figures.
std::string tuning_sensitivity_text(const tuning::TuneResult& t, const tuning::Sensitivity& sens) {
  std::string s;
  std::vector<std::vector<std::string>> rows;
  s += "\nOne-at-a-time sensitivity around the study's tuning (" + md_code(control::to_string(sens.space.kind)) + ", " +
       std::to_string(sens.evaluations) +
       " evaluations, same limit and screening): each parameter over its whole "
       "range, the others at the study's values. At the study's point: worst-joint settling " +
       fmt_num(sens.at_start.max_settling()) + " s, overshoot " + fmt_num(sens.at_start.overshoot_pct) + " %, IAE " +
       fmt_num(sens.at_start.iae.sum()) + ", peak torque / limit " + fmt_num(sens.at_start.peak_ratio) + " (" +
       md_escape(tuning::to_string(sens.at_start.outcome)) + ").\n\n";
  for (const auto& sw : sens.sweeps) {
    std::vector<std::string> row{md_code(sw.dim.name), fmt_num(sw.dim.start),
                                 md_escape("[" + fmt_num(sw.dim.min) + ", " + fmt_num(sw.dim.max) + "]")};
    for (const auto& sum : summaries()) {
      std::vector<double> v;
      for (const auto& p : sw.points) v.push_back(sum.value(p));
      row.push_back(md_escape(range_text(v)));
    }
    int feasible = 0;
    for (const auto& p : sw.points) feasible += p.outcome == tuning::Outcome::Feasible;
    row.push_back(std::to_string(feasible) + " of " + std::to_string(sw.points.size()));
    rows.push_back(std::move(row));
  }
  std::vector<std::string> head{"parameter", "study's value", "range"};
  for (const auto& sum : summaries()) head.push_back(std::string(sum.label) + " [" + sum.unit + "] over the sweep");
  head.push_back("points meeting the claims");
  s += table(head, rows);
  s += "\nFigures: ";
  bool first = true;
  for (const auto& f : tuning_figures(t))
    if (f.file != kParetoFigure) {
      s += (first ? "" : ", ") + std::string("[") + md_escape(f.file.substr(8)) + "](" + f.file + ")";
      first = false;
    }
  s += ".\n";
  return s;
}

}  // namespace

std::string tuning_body(const tuning::TuneResult& t, const campaign::EvidenceGroup& g) {
  std::string s = tuning_method(t) + tuning_best_table(t, g);
  for (const auto& e : g.items)
    for (const auto& n : e.notes) s += "- " + md_code(e.id) + ": " + md_escape(n) + "\n";
  s += "\nSearched spaces:\n\n";
  for (const auto& c : t.controllers)
    s += "- " + md_code(control::to_string(c.kind)) + ": " + md_escape(campaign::space_text(c.search.space)) + "\n";
  s += tuning_pareto_table(t);
  if (t.sensitivity) s += tuning_sensitivity_text(t, *t.sensitivity);
  return s;
}

namespace sections {
std::string tuning_section(const campaign::Results& r) {
  std::string s = heading(2, "Tuning search");
  const campaign::EvidenceGroup* g = r.group(campaign::groups::kTuning);
  if (!r.tuning || !g)
    return s +
           "Not run here (`afsmc gate` and `afsmc baseline` leave it out: it is not gating). `afsmc tune --out DIR` "
           "runs it on its own.\n\n";
  s +=
      "The paper states neither K, phi, the switching function, the fuzzy singletons, universes and membership shapes, "
      "nor the sample time. Is there any tuning under which Section 4's claims hold? The search below (`[tuning]`, " +
      std::to_string(r.tuning->controllers.empty() ? 0 : r.tuning->controllers.front().search.evaluations.size()) +
      " evaluations per controller, seed " + std::to_string(r.study.tuning.seed) +
      ") answers it for this study's searched space with the same budget as `afsmc tune`, which also writes the ready "
      "TOML of each best tuning (`afsmc tune --out DIR`; here `data/tuning-evaluations.csv` holds every evaluation). "
      "The claims table cites it as `claim.section4_some_tuning` and `claim.better_tuned_equal_limits`.\n\n";
  return s + tuning_body(*r.tuning, *g) + "\n";
}
}  // namespace sections

std::string tuning_markdown(const tuning::TuneResult& t, const campaign::EvidenceGroup& g,
                            const std::string& study_name, const std::string& config_hash, const std::string& command,
                            const std::vector<std::string>& toml_files) {
  std::string s = heading(1, "Tuning search: study " + md_escape(study_name));
  s += "Produced by " + md_code(command) + "; configuration hash " + md_code(config_hash) +
       " (FNV-1a 64 of the "
       "canonical TOML). " +
       std::to_string(t.evaluations()) +
       " closed-loop evaluations in all. Wall times are printed "
       "on stderr, never here.\n\n";
  s += tuning_body(t, g);
  if (!toml_files.empty()) {
    s += "\nReady configurations of the best tunings (the study with the tuning applied and the actuator limit as "
         "`plant.torque_limit`; run `afsmc report --config FILE` on one): ";
    for (std::size_t i = 0; i < toml_files.size(); ++i) s += (i ? ", " : "") + md_code(toml_files[i]);
    s += ".\n";
  }
  return s;
}

}  // namespace afsmc::reports
