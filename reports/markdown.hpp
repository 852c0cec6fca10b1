#pragma once
// The stability report: stability.md with its figures (SVG), CSV data and results.json, rendered from a
// collected Results. Everything here is a pure function of the Results (same results, same bytes); the
// timings go to a separate timings.md that stability.md links to.
#include <string>
#include <vector>

#include "campaign/render_options.hpp"
#include "campaign/results.hpp"

namespace afsmc::reports {

struct ReportFile {
  std::string path;  // relative to the report directory: "stability.md", "figures/x.svg", ...
  std::string content;
};

using RenderOptions = campaign::RenderOptions;

// stability.md, stability-appendix.md, figures/*.svg, data/*.csv and results.json. Deterministic.
std::vector<ReportFile> render_report(const campaign::Results& r, const campaign::RenderOptions& o);
// The report for its two readers: the first screen's answers, the verdict summary, the paper's statements
// (traceability, claims, errata), K, the comparison, Monte Carlo and reproducibility (stability.md); the
// per-check detail (model, fuzzy tuner, obligations, certificates, scenarios, tuning, properties) in
// stability-appendix.md. Links between the two name the other file.
std::string render_stability_md(const campaign::Results& r, const campaign::RenderOptions& o);
std::string render_appendix_md(const campaign::Results& r, const campaign::RenderOptions& o);
inline constexpr const char* kAppendixFile = "stability-appendix.md";
// timings.md: wall-clock seconds per step (not deterministic, hence its own file).
std::string render_timings_md(const campaign::Timings& t, const campaign::Results& r);

// Writes render_report() and timings.md under `dir` (created with its subdirectories); IoError when a
// file cannot be written.
void write_report(const std::string& dir, const campaign::Results& r, const campaign::Timings& t,
                  const campaign::RenderOptions& o);

}  // namespace afsmc::reports
