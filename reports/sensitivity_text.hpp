#pragma once
// The sensitivity campaign (sensitivity/campaign.hpp) rendered from its evidence group "sensitivity": the
// table fault -> gate verdict -> the check that rejected it, the kill rate and the documented limits. Used by
// the report's section and by `afsmc sensitivity --out DIR` (DIR/sensitivity.md).
#include <string>

#include "campaign/results.hpp"

namespace afsmc::reports {

// The table, the kill-rate sentence and the limits (no heading).
std::string sensitivity_body(const campaign::EvidenceGroup& g);

// A whole sensitivity.md: title, the study and how it was run, then the body.
std::string sensitivity_markdown(const campaign::EvidenceGroup& g, const std::string& study_name,
                                 const std::string& config_hash, const std::string& command);

}  // namespace afsmc::reports
