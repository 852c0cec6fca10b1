#pragma once
// Reading fields of the JSON files afsmc reads back (results.json, campaign parts): each accessor throws
// InputError naming the full field path ("part-2.json.units.monte_carlo:3.metrics.duration") and what was
// expected, never a JSON library exception.
#include <nlohmann/json.hpp>
#include <string>

#include "common/errors.hpp"

namespace afsmc::reports {

inline const nlohmann::json& json_member(const nlohmann::json& j, const char* key, const std::string& field) {
  if (!j.is_object() || !j.contains(key)) throw InputError(field + "." + key, "missing");
  return j.at(key);
}
inline std::string json_text(const nlohmann::json& j, const char* key, const std::string& field) {
  const auto& v = json_member(j, key, field);
  if (!v.is_string()) throw InputError(field + "." + key, "expected a string");
  return v.get<std::string>();
}
inline bool json_flag(const nlohmann::json& j, const char* key, const std::string& field) {
  const auto& v = json_member(j, key, field);
  if (!v.is_boolean()) throw InputError(field + "." + key, "expected true or false");
  return v.get<bool>();
}
inline int json_whole(const nlohmann::json& j, const char* key, const std::string& field) {
  const auto& v = json_member(j, key, field);
  if (!v.is_number_integer()) throw InputError(field + "." + key, "expected a whole number");
  return v.get<int>();
}

}  // namespace afsmc::reports
