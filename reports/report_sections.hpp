#pragma once
// The sections of stability.md, each a pure function of the results (markdown.cpp assembles them).
#include <string>

#include "campaign/results.hpp"
#include "reports/markdown.hpp"

namespace afsmc::reports::sections {

// Checks and their judgements (report_sections_checks.cpp).
std::string header_section(const campaign::Results& r, const campaign::RenderOptions& o);
// The overall verdict with its strength and the study's region, and the scenarios against the region.
std::string headline(const campaign::Results& r);
std::string verdict_summary_section(const campaign::Results& r);
// What each proof objective assumes: region, plant, f_ext, reference class, time, switching, arithmetic
// (report_section_assumptions.cpp).
std::string assumptions_section(const campaign::Results& r);
std::string traceability_section(const campaign::Results& r);
std::string claims_section(const campaign::Results& r);
std::string errata_section(const campaign::Results& r);
std::string model_section(const campaign::Results& r);
std::string fuzzy_section(const campaign::Results& r);
std::string obligations_section(const campaign::Results& r);
// The certificates (report_section_certificates.cpp).
std::string certificates_section(const campaign::Results& r);
std::string k_analysis_section(const campaign::Results& r);
std::string properties_section(const campaign::Results& r);
// The closed-loop runs and provenance (report_sections_runs.cpp).
std::string scenarios_section(const campaign::Results& r, const campaign::RenderOptions& o);
std::string comparison_section(const campaign::Results& r);
std::string monte_carlo_section(const campaign::Results& r);
// How much the gate would catch: the sensitivity campaign (sensitivity_text.cpp), when it ran.
std::string sensitivity_section(const campaign::Results& r);
// The search over the unstated parameters (tuning_text.cpp), when it ran.
std::string tuning_section(const campaign::Results& r);
std::string reproducibility_section(const campaign::Results& r);

}  // namespace afsmc::reports::sections
