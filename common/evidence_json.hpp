#pragma once
// JSON form of evidence, shared by every --json output and results.json.
#include <nlohmann/json.hpp>

#include "common/evidence.hpp"

namespace afsmc {
void to_json(nlohmann::json& j, const Evidence& e);
// Non-finite numbers become null: JSON has no NaN.
nlohmann::json number_or_null(double x);

// The lossless form of the campaign parts (campaign/campaign_part.hpp): non-finite numbers as the strings
// "inf", "-inf", "nan", so that evidence read back renders to the same bytes.
nlohmann::json number_lossless(double x);
nlohmann::json evidence_lossless(const Evidence& e);
}  // namespace afsmc
