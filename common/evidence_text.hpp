#pragma once
// One-line texts of a piece of evidence, shared by the report, the gate summary and the JUnit file.
#include <string>

#include "common/evidence.hpp"

namespace afsmc {

// "<worst_label> = <worst> (tolerance <tolerance>)", or "nothing evaluated" when worst is NaN and no
// samples were taken.
std::string key_figure(const Evidence& e);

// The named figure of e, NaN when e is null or has no such figure.
double figure_or_nan(const Evidence* e, const std::string& name);
// "q = [..], qd = [..]" with 17 significant digits (replayable); "" when there is no counterexample.
std::string counterexample_text(const Evidence& e);
// The solver statuses counted, in order of first appearance: "Succeeded x 40, MaxIterations x 2".
std::string solver_status_summary(const Evidence& e);
// The evidence's named figures except the point counts, "name = value, ...".
std::string figures_text(const Evidence& e);
// Every field, one per line (for JUnit bodies and the report's detail blocks).
std::string evidence_details(const Evidence& e);

}  // namespace afsmc
