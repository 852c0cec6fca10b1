#include "reports/figures.hpp"
#include "campaign/groups.hpp"
#include "certify/trajectory_set.hpp"
#include "common/evidence_text.hpp"
#include "gate/certificates_text.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>

namespace afsmc::reports {
namespace {

const char* const kJoint[3] = {"joint 1 (theta1, revolute)", "joint 2 (q2, prismatic)", "joint 3 (q3, prismatic)"};
// Units per joint of the quantities plotted: joint 1 revolute, joints 2-3 prismatic.
using Units = std::array<const char*, 3>;
const Units kPositionUnit{"[rad]", "[m]", "[m]"};
const Units kRateUnit{"[rad/s]", "[m/s]", "[m/s]"};
const char* const kJointShort[3] = {"theta1", "q2", "q3"};
const char* const kTorqueUnit[3] = {"[N m]", "[N]", "[N]"};

using Getter = std::function<double(const sim::Sample&, int)>;

PlotSeries series_of(const campaign::ScenarioRun& run, const std::string& label, int joint, const Getter& get,
                     bool dashed = false, int color = -1) {
  PlotSeries s;
  s.label = label;
  s.dashed = dashed;
  s.color = color;
  s.x.reserve(run.series.size());
  s.y.reserve(run.series.size());
  for (const auto& x : run.series) {
    s.x.push_back(x.t);
    s.y.push_back(get(x, joint));
  }
  return s;
}

PlotFigure one_panel_over_time(std::string title, PlotPanel p, int panel_height) {
  PlotFigure f;
  f.title = std::move(title);
  f.xlabel = "time [s]";
  f.panels.push_back(std::move(p));
  f.panel_height = panel_height;
  return f;
}

// Three panels, one per joint, of one quantity (and optionally its reference, dashed).
PlotFigure per_joint(const campaign::ScenarioRun& run, const std::string& title, const std::string& what,
                     const Getter& get, const Units& units, const Getter& reference = nullptr,
                     const std::string& reference_label = "") {
  PlotFigure f;
  f.title = title;
  f.xlabel = "time [s]";
  for (int i = 0; i < 3; ++i) {
    PlotPanel p;
    p.title = kJoint[i];
    p.ylabel = what + " " + units[static_cast<std::size_t>(i)];
    p.series.push_back(series_of(run, what + " " + kJointShort[i], i, get));
    if (reference) p.series.push_back(series_of(run, reference_label, i, reference, true, 1));
    f.panels.push_back(std::move(p));
  }
  return f;
}

std::string base_name(const campaign::ScenarioRun& run) {
  return "figures/" + run.scenario + "-" + run.controller + "-";
}

}  // namespace

std::vector<NamedFigure> run_figures(const campaign::ScenarioRun& run) {
  std::vector<NamedFigure> out;
  const std::string who = run.controller + ", scenario " + run.scenario;
  const std::string fig = run.paper_figures.empty() ? "" : " (cf. paper Figure " + run.paper_figures.substr(0, 1) + ")";
  out.push_back({base_name(run) + "positions.svg", "Joint positions against their targets" + fig + ".",
                 per_joint(
                     run, "Joint positions, " + who, "q", [](const sim::Sample& s, int i) { return s.q[i]; },
                     kPositionUnit, [](const sim::Sample& s, int i) { return s.q_des[i]; }, "target q_d")});
  const std::string efig = run.paper_figures.empty() ? "" : " (cf. paper Figure " + run.paper_figures.substr(2) + ")";
  out.push_back(
      {base_name(run) + "errors.svg", "Tracking errors e = q_d - q" + efig + ".",
       per_joint(
           run, "Tracking errors, " + who, "e", [](const sim::Sample& s, int i) { return s.e[i]; }, kPositionUnit)});
  {
    PlotFigure f;
    f.title = "Torques, " + who;
    f.xlabel = "time [s]";
    for (int i = 0; i < 3; ++i) {
      PlotPanel p;
      p.title = kJoint[i];
      p.ylabel = std::string("tau ") + kTorqueUnit[i];
      p.series.push_back(series_of(run, std::string("tau ") + kJointShort[i], i,
                                   [](const sim::Sample& s, int j) { return s.tau[j]; }));
      p.series.push_back(series_of(
          run, "f_ext", i, [](const sim::Sample& s, int j) { return s.f_ext[j]; }, true, 2));
      f.panels.push_back(std::move(p));
    }
    out.push_back({base_name(run) + "torques.svg", "Control torques and the external disturbance (dashed).", f});
  }
  out.push_back(
      {base_name(run) + "sliding.svg", "Sliding variables s = de/dt + lambda e.",
       per_joint(
           run, "Sliding variables, " + who, "s", [](const sim::Sample& s, int i) { return s.s[i]; }, kRateUnit)});
  PlotPanel v;
  v.title = "V (log scale)";
  v.ylabel = "V [J]";
  v.log_y = true;
  v.series.push_back(series_of(run, "V", 0, [](const sim::Sample& s, int) { return s.V; }));
  out.push_back({base_name(run) + "lyapunov.svg", "The Lyapunov function of eq. (5) along the run (plant M).",
                 one_panel_over_time("Lyapunov function V = 1/2 s^T M s, " + who, std::move(v), 220)});
  PlotPanel lambda;
  lambda.title = "lambda per joint";
  lambda.ylabel = "lambda [1/s]";
  for (int i = 0; i < 3; ++i)
    lambda.series.push_back(series_of(run, std::string("lambda ") + kJointShort[i], i,
                                      [](const sim::Sample& s, int j) { return s.lambda[j]; }));
  out.push_back({base_name(run) + "lambda.svg", "The lambda in force (fuzzy tuner, eq. (4), for the AFSMC).",
                 one_panel_over_time("Sliding-surface slopes lambda, " + who, std::move(lambda), 200)});
  return out;
}

NamedFigure comparison_figure(const campaign::Results& r, const std::string& scenario) {
  PlotFigure f;
  f.title = "Tracking errors by controller, scenario ";
  f.title += scenario;
  f.xlabel = "time [s]";
  for (int i = 0; i < 3; ++i) {
    PlotPanel p;
    p.title = kJoint[i];
    p.ylabel = std::string("error e ") + kPositionUnit[static_cast<std::size_t>(i)];
    int color = 0;
    for (const auto& run : r.runs) {
      if (run.scenario != scenario) continue;
      p.series.push_back(series_of(
          run, run.controller, i, [](const sim::Sample& s, int j) { return s.e[j]; }, run.controller != "afsmc",
          color++));
    }
    f.panels.push_back(std::move(p));
  }
  std::string file = "figures/";  // appended step by step: GCC 12 warns falsely (-Wrestrict) on "lit" + str
  file += scenario;
  file += "-comparison-errors.svg";
  return {file, "Tracking errors of the AFSMC against the baselines (dashed: smc, ctc, the registered laws).", f};
}

std::vector<NamedFigure> certified_set_figures(const campaign::Results& r) {
  std::vector<NamedFigure> out;
  const campaign::EvidenceGroup* certs = r.group(campaign::groups::kCertificates);
  const Evidence* inv = nullptr;
  if (certs)
    for (const auto& e : certs->items)
      if (e.id == "R.invariant") inv = &e;
  if (!inv || inv->verdict != Verdict::Pass || inv->strength != Strength::Certified) return out;
  auto fig = [&](const std::string& name) { return figure_or_nan(inv, name); };
  const campaign::EvidenceGroup* entries = r.group(campaign::groups::kEntryTimes);
  for (const auto& run : r.runs) {
    if (!run.under_test || run.series.empty()) continue;
    double entry = std::nan("");
    std::string uncovered;  // why B's certificates do not cover this run, when they do not
    if (entries)
      for (const auto& e : entries->items)
        if (e.id == "entry." + run.scenario) {
          entry = e.worst;
          if (e.verdict != Verdict::Pass && !e.notes.empty()) uncovered = e.notes.back();
        }
    PlotFigure f;
    f.title = "Against the certified set B, " + run.controller + ", scenario " + run.scenario;
    f.xlabel = "time [s]";
    for (int i = 0; i < 3; ++i) {
      const std::string j = ".joint" + std::to_string(i + 1);
      const double eps = fig("epsilon" + j), sigma = fig("sigma" + j);
      PlotPanel p;
      p.title = kJoint[i];
      p.ylabel = "ratio to the bound (log)";
      p.log_y = true;
      p.series.push_back(
          series_of(run, "|e|/eps", i, [eps](const sim::Sample& x, int k) { return std::abs(x.e[k]) / eps; }));
      p.series.push_back(
          series_of(run, "|s|/sigma", i, [sigma](const sim::Sample& x, int k) { return std::abs(x.s[k]) / sigma; }));
      PlotSeries bound;
      bound.label = "bound of B";
      bound.dashed = true;
      bound.color = 2;
      bound.x = {run.series.front().t, run.series.back().t};
      bound.y = {1.0, 1.0};
      p.series.push_back(std::move(bound));
      if (std::isfinite(entry)) {
        PlotSeries mark;
        mark.label = "inside for good";
        mark.dashed = true;
        mark.color = 3;
        mark.x = {entry, entry};
        mark.y = {1e-3, 1e3};
        p.series.push_back(std::move(mark));
      }
      f.panels.push_back(std::move(p));
    }
    out.push_back(
        {base_name(run) + "certified-set.svg",
         "|e_i|/eps_i and |s_i|/sigma_i against the certified forward-invariant set B (inside: both below 1); "
         "the vertical line marks the time from which the run stays in B and the box its certificate covers." +
             (uncovered.empty() ? std::string() : " Ratios below 1 here are not a certified entry: " + uncovered + "."),
         f});
  }
  return out;
}

std::vector<NamedFigure> phase_plane_figures(const campaign::Results& r) {
  // Below this |e| or |s| is not drawn: a log axis has no zero, and the runs converge far below it.
  constexpr double kFloor = 1e-6;
  const auto floored = [](double v) { return std::abs(v) >= kFloor ? std::abs(v) : std::nan(""); };
  std::vector<const campaign::ScenarioRun*> runs;
  for (const auto& run : r.runs)
    if (run.under_test && !run.series.empty()) runs.push_back(&run);
  if (runs.empty()) return {};
  const Evidence* inv = campaign::certified_certificate(r, "R.invariant");
  const campaign::EvidenceGroup* entries = r.group(campaign::groups::kEntryTimes);
  const auto& reg = r.study.region;
  const double lambda_hi = certify::lambda_range(r.study.controller).hi.maxCoeff();
  const auto corner = [&](const std::string& label, double e_edge, double s_edge, int color) {
    PlotSeries c;
    c.label = label;
    c.dashed = true;
    c.color = color;
    c.x = {kFloor, e_edge, e_edge};
    c.y = {s_edge, s_edge, kFloor};
    return c;
  };
  PlotFigure f;
  f.title = "Where the runs go: the proof region and the certified set B";
  f.xlabel = "|e_i| [rad or m], log axis";
  f.log_x = true;
  for (int i = 0; i < 3; ++i) {
    PlotPanel p;
    p.title = kJoint[i];
    p.ylabel = "|s_i| [rad/s or m/s] (log)";
    p.log_y = true;
    int color = 0;
    for (const campaign::ScenarioRun* run : runs) {
      PlotSeries path, start;
      path.label = run->scenario;
      path.color = color;
      for (const auto& x : run->series) {
        path.x.push_back(floored(x.e[i]));
        path.y.push_back(floored(x.s[i]));
      }
      start.label = run->scenario + " start";
      start.color = color;
      start.points_only = true;
      start.x = {path.x.front()};
      start.y = {path.y.front()};
      p.series.push_back(std::move(path));
      p.series.push_back(std::move(start));
      if (entries)
        for (const auto& e : entries->items)
          if (e.id == "entry." + run->scenario && e.verdict == Verdict::Pass && e.strength == Strength::Certified)
            for (const auto& x : run->series)
              if (x.t >= e.worst) {
                PlotSeries in;
                in.label = run->scenario + " in B (certified)";
                in.color = 4;
                in.points_only = true;
                in.x = {std::max(std::abs(x.e[i]), kFloor)};  // at the floor when below it
                in.y = {std::max(std::abs(x.s[i]), kFloor)};
                p.series.push_back(std::move(in));
                break;
              }
      ++color;
    }
    const std::string j = ".joint" + std::to_string(i + 1);
    p.series.push_back(corner("proof region", reg.e_max[i], reg.ed_max[i] + lambda_hi * reg.e_max[i], 2));
    if (inv) p.series.push_back(corner("B", figure_or_nan(inv, "epsilon" + j), figure_or_nan(inv, "sigma" + j), 3));
    f.panels.push_back(std::move(p));
  }
  return {{"figures/phase-plane.svg",
           "Each run of the controller under test in the (|e_i|, |s_i|) plane, log axes (values below 1e-6 not "
           "drawn), from its start (dot) to its end; dashed, the corner of the proof region (|e_i| <= e_max,i, "
           "|s_i| <= ed_max,i + lambda_hi e_max,i: where the stability argument is asked) and of the certified set B "
           "(|e_i| <= eps_i, |s_i| <= sigma_i, R.invariant); a violet dot where a run's certified stay in B begins (at "
           "1e-6 when below it).",
           f}};
}

std::string run_csv_file(const campaign::ScenarioRun& run) {
  return "data/" + run.scenario + "-" + run.controller + ".csv";
}

std::string run_csv(const campaign::ScenarioRun& run, std::size_t every) {
  std::string out = "t";
  for (const char* name : {"q", "qd", "q_des", "qd_des", "e", "s", "lambda", "tau", "f_ext"})
    for (int i = 1; i <= 3; ++i) out += std::string(",") + name + std::to_string(i);
  out += ",V\n";
  char buf[32];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.9g", v);
    out += buf;
  };
  const std::size_t n = run.series.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (every > 1 && k % every != 0 && k + 1 != n) continue;
    const auto& s = run.series[k];
    std::snprintf(buf, sizeof buf, "%.9g", s.t);
    out += buf;
    for (const Vec3<double>* v : {&s.q, &s.qd, &s.q_des, &s.qd_des, &s.e, &s.s, &s.lambda, &s.tau, &s.f_ext})
      for (int i = 0; i < 3; ++i) put((*v)[i]);
    put(s.V);
    out += "\n";
  }
  return out;
}

std::vector<NamedFigure> enclosure_figures(const campaign::Results& r) {
  std::vector<NamedFigure> out;
  for (const campaign::EnclosureSeries& e : r.enclosures) {
    PlotFigure f;
    f.title = "Width of the validated enclosure of the run, " + r.controller + ", scenario " + e.scenario;
    f.xlabel = "time [s]";
    for (int block = 0; block < 2; ++block) {
      PlotPanel p;
      p.title = block == 0 ? "positions q" : "velocities q_dot";
      p.ylabel = block == 0 ? "width [rad, m] (log)" : "width [rad/s, m/s] (log)";
      p.log_y = true;
      for (int i = 0; i < 3; ++i) {
        PlotSeries w;
        w.label = kJointShort[i];
        w.x = e.t;
        w.y = e.width[static_cast<std::size_t>(3 * block + i)];
        p.series.push_back(std::move(w));
      }
      f.panels.push_back(std::move(p));
    }
    out.push_back({"figures/" + e.scenario + "-enclosure-width.svg",
                   "Width (upper − lower bound) of the validated enclosure of each state component at every sample of "
                   "the " +
                       e.scenario + " run" +
                       (e.complete ? "" : " (it stopped early: the last sample shown is the last enclosed)") +
                       "; the true run lies within it, the simulated one is its floating-point approximation.",
                   f});
  }
  return out;
}

}  // namespace afsmc::reports
