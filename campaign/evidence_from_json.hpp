#pragma once
// Evidence read back from its JSON form (common/evidence_json.hpp), e.g. from a results.json. Exact for
// finite numbers (nlohmann writes the shortest round-trip form); null reads back as NaN, so an infinite value,
// which the JSON form stores as null, comes back as NaN.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "campaign/results.hpp"
#include "common/evidence.hpp"

namespace afsmc::campaign {

// A number of either JSON form: null reads as NaN, "inf", "-inf", "nan", "-nan" as themselves.
double number_from_json(const nlohmann::json& v, const std::string& field);
// Throws InputError(field, reason) naming the JSON key that is missing or of the wrong type.
Evidence evidence_from_json(const nlohmann::json& j, const std::string& field = "evidence");
// The group `key` of a results.json (results_json.hpp), or nullopt when it has none.
std::optional<EvidenceGroup> group_from_results_json(const nlohmann::json& results, const std::string& key);

}  // namespace afsmc::campaign
