#pragma once
// The stability report: stability.md with its figures (SVG), CSV data and results.json, rendered from a
// collected Results. Everything here is a pure function of the Results (same results, same bytes); the
// timings go to a separate timings.md that stability.md links to.
#include <string>
#include <vector>

#include "reports/results.hpp"

namespace afsmc::reports {

struct ReportFile {
  std::string path;  // relative to the report directory: "stability.md", "figures/x.svg", ...
  std::string content;
};

struct RenderOptions {
  std::string header_note;     // Markdown paragraph shown under the title (e.g. for the committed copy)
  std::string command;         // the command that produced the report, shown in the header
  std::size_t csv_every = 10;  // CSV rows: every n-th sample (10 = 100 Hz at the default 1 kHz)
  bool link_timings = true;    // link timings.md from the contents (false where it is not kept beside it)
};

// stability.md, stability-appendix.md, figures/*.svg, data/*.csv and results.json. Deterministic.
std::vector<ReportFile> render_report(const Results& r, const RenderOptions& o);
// The report for its two readers: the first screen's answers, the verdict summary, the paper's statements
// (traceability, claims, errata), K, the comparison, Monte Carlo and reproducibility (stability.md); the
// per-check detail (model, fuzzy tuner, obligations, certificates, scenarios, tuning, properties) in
// stability-appendix.md. Links between the two name the other file.
std::string render_stability_md(const Results& r, const RenderOptions& o);
std::string render_appendix_md(const Results& r, const RenderOptions& o);
inline constexpr const char* kAppendixFile = "stability-appendix.md";
// timings.md: wall-clock seconds per step (not deterministic, hence its own file).
std::string render_timings_md(const Timings& t, const Results& r);

// Writes render_report() and timings.md under `dir` (created with its subdirectories); IoError when a
// file cannot be written.
void write_report(const std::string& dir, const Results& r, const Timings& t, const RenderOptions& o);

// The anchor of the report section that shows a gate case (group key and case name as in gate.hpp).
std::string section_anchor(const std::string& group_key, const std::string& case_name);

}  // namespace afsmc::reports
