#pragma once
// The evidence groups of a campaign, named once: the keys (results.json, the gate's JUnit suites, the
// sensitivity campaign's stages, the errata's references) and the titles that do not depend on the study.
// and the anchor of the report section that shows them (the report's headings, the gate's links).
#include <string>

namespace afsmc::campaign::groups {

inline constexpr char kModelPlant[] = "model.plant";
inline constexpr char kModelNominal[] = "model.nominal";
inline constexpr char kPrintedReference[] = "model.reference.printed";
inline constexpr char kLagrangianReference[] = "model.reference.lagrangian";
inline constexpr char kObligations[] = "obligations";
inline constexpr char kCertificates[] = "certificates";
inline constexpr char kProperties[] = "properties";
inline constexpr char kPropertyClaims[] = "properties.claims";
inline constexpr char kScenarios[] = "scenarios";
inline constexpr char kMonteCarlo[] = "monte_carlo";
inline constexpr char kEntryTimes[] = "entry_times";
inline constexpr char kEnclosures[] = "enclosures";
inline constexpr char kErrata[] = "errata";
inline constexpr char kTuning[] = "tuning";
inline constexpr char kClaims[] = "claims";
inline constexpr char kSensitivity[] = "sensitivity";

inline constexpr char kObligationsTitle[] = "Proof obligations O5-O10";
inline constexpr char kCertificatesTitle[] = "Certified enclosures";
inline constexpr char kPropertiesTitle[] = "Property suite";
inline constexpr char kScenariosTitle[] = "Closed-loop scenarios of the controller under test";
inline constexpr char kMonteCarloTitle[] = "Monte Carlo robustness";

// The anchor of the report section that shows a gate case (group key and case name as in gate/gate.hpp).
std::string section_anchor(const std::string& group_key, const std::string& case_name);

}  // namespace afsmc::campaign::groups
