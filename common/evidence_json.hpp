#pragma once
// JSON form of evidence, shared by every --json output and results.json.
#include <nlohmann/json.hpp>

#include "common/evidence.hpp"

namespace afsmc {
void to_json(nlohmann::json& j, const Evidence& e);
// Non-finite numbers become null: JSON has no NaN.
nlohmann::json number_or_null(double x);
}  // namespace afsmc
