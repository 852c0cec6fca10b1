#include "campaign/groups.hpp"

#include "common/text_format.hpp"

namespace afsmc::campaign::groups {

std::string section_anchor(const std::string& group_key, const std::string& case_name) {
  if (group_key.rfind("model.", 0) == 0) return "model-structural-checks";
  if (group_key == kObligations) return case_name.empty() ? "proof-obligations" : md_anchor("Obligation " + case_name);
  if (group_key == kProperties) return case_name.empty() ? "property-suite" : md_anchor("Property group " + case_name);
  if (group_key == kScenarios) {
    // case "scenario.<name>.<controller>"
    const auto a = case_name.find('.'), b = case_name.rfind('.');
    if (a == std::string::npos || b == a) return "closed-loop-scenarios";
    return md_anchor("Scenario " + case_name.substr(a + 1, b - a - 1));
  }
  if (group_key == kPropertyClaims) return "comparison-properties-not-gated";
  if (group_key == kMonteCarlo) return "monte-carlo-robustness";
  if (group_key == kClaims) return "the-papers-claims";
  if (group_key == kErrata) return kErrata;
  if (group_key == kCertificates) return "certified-enclosures";
  if (group_key == kEntryTimes) return "trajectories-meet-the-certificates";
  if (group_key == kEnclosures) return "validated-enclosures-of-the-runs";
  if (group_key == kTuning) return "tuning-search";
  return "verdict-summary";
}

}  // namespace afsmc::campaign::groups
