#pragma once
// The report's figures and CSV data, built from the scenario runs' series (Figures 3-6 of the paper and
// the controller comparison).
#include <string>
#include <vector>

#include "campaign/results.hpp"
#include "reports/svg_plot.hpp"

namespace afsmc::reports {

struct NamedFigure {
  std::string file;     // relative path, e.g. "figures/constant-positions.svg"
  std::string caption;  // one sentence
  PlotFigure figure;
};

// For one run: joint positions against targets, errors, torques, sliding variables, V (log scale), λ.
std::vector<NamedFigure> run_figures(const campaign::ScenarioRun& run);
// Tracking errors of every controller that ran the scenario, per joint, overlaid.
NamedFigure comparison_figure(const campaign::Results& r, const std::string& scenario);

// Each run of the controller under test against the certified set B of R.invariant (group certificates):
// per joint |e_i|/ε_i and |s_i|/σ_i on a log axis with the set's bound 1 (dashed) and the entry time of group
// entry_times marked. None when B is not certified.
std::vector<NamedFigure> certified_set_figures(const campaign::Results& r);
// The first screen's picture: every run of the controller under test in the (|e_i|, |s_i|) plane per joint (log
// axes), with its start, the proof region's corner and, where R.invariant is certified, the set B and the
// certified entries into it. Empty when no run of the controller under test has a series.
std::vector<NamedFigure> phase_plane_figures(const campaign::Results& r);
// For each enclosed scenario run: the width of its validated enclosure of q and q̇ over time (log scale).
std::vector<NamedFigure> enclosure_figures(const campaign::Results& r);

// CSV of a run: t, q, q̇, q_d, q̇_d, e, s, λ, τ, f_ext, V (one row every `every` samples, and the last).
std::string run_csv(const campaign::ScenarioRun& run, std::size_t every);
// File name of a run's CSV: "data/<scenario>-<controller>.csv".
std::string run_csv_file(const campaign::ScenarioRun& run);

}  // namespace afsmc::reports
