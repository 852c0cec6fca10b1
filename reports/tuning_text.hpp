#pragma once
// What `afsmc tune` writes, and the report's section on it: tuning.md (what was searched, the best tuning and
// its metrics, the Pareto fronts, the sensitivity table), the figures (Pareto fronts of settling time against
// peak torque per joint for every controller; one sensitivity figure per parameter) and CSV data. Pure functions
// of the result: same result, same bytes.
#include <string>
#include <vector>

#include "campaign/results.hpp"
#include "reports/figures.hpp"
#include "tuning/tune.hpp"

namespace afsmc::reports {

std::vector<NamedFigure> tuning_figures(const tuning::TuneResult& t);

// data/tuning-evaluations.csv (every evaluation of every search) and data/tuning-sensitivity.csv.
std::string tuning_evaluations_csv(const tuning::TuneResult& t);
std::string tuning_sensitivity_csv(const tuning::TuneResult& t);

// The body shared by tuning.md and the report's section: result table, notes, Pareto and sensitivity tables
// with figure links relative to the directory holding the figures/ folder.
std::string tuning_body(const tuning::TuneResult& t, const campaign::EvidenceGroup& g);

std::string tuning_markdown(const tuning::TuneResult& t, const campaign::EvidenceGroup& g,
                            const std::string& study_name, const std::string& config_hash, const std::string& command,
                            const std::vector<std::string>& toml_files);

}  // namespace afsmc::reports
