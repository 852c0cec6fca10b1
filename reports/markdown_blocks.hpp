#pragma once
// Markdown building blocks of the stability report: tables, headings, links and the evidence table with
// its details. Text inside goes through md_escape/md_code (text_format.hpp); these only assemble.
#include <string>
#include <vector>

#include "campaign/results.hpp"
#include "common/evidence.hpp"
#include "common/scalar.hpp"
#include "reports/figures.hpp"

namespace afsmc::reports::md {

std::string link(const std::string& text, const std::string& anchor);
std::string verdict_md(Verdict v);
// A table; cells are Markdown already (escaped by the caller). Empty cells become a space.
std::string table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows);
std::string heading(int level, const std::string& text);
// Counterexample with 4 significant digits, for table cells.
std::string point_short(const Evidence& e);
// A table of evidence with, below it, region, seed, solver statuses, exact counterexamples of what did not
// pass, figures and notes.
// Each non-passing evidence whose counterexample is a point of the proof region gets its replay command,
// `afsmc eval --from-evidence ID --results results.json` (with `--config config_source` unless it is the
// built-in default).
std::string evidence_block(const std::vector<Evidence>& items, const std::string& config_source,
                           bool show_figures = true);
std::string figure_md(const NamedFigure& f);
// The group, or an empty one.
const campaign::EvidenceGroup& group_or_empty(const campaign::Results& r, const std::string& key);

}  // namespace afsmc::reports::md
