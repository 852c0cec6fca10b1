#pragma once
// Reading fields of the JSON files afsmc reads back (results.json, campaign parts): each accessor throws
// InputError naming the full field path ("part-2.json.units.monte_carlo:3.metrics.duration") and what was
// expected, never a JSON library exception.
#include <nlohmann/json.hpp>
#include <string>

#include "common/errors.hpp"

namespace afsmc::campaign {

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
// Runs `read`, which reads a value of a file with nlohmann's get<T>(): a field of another type than it expects
// (a number where a string belongs, an array for a number), which nlohmann reports as type_error and which would
// escape as exit 70, becomes InputError naming `field` (exit 2).
template <class Read>
auto reading_json(const std::string& field, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(field, std::string("a value of another type than expected (") + e.what() + ")");
  }
}
inline int json_whole(const nlohmann::json& j, const char* key, const std::string& field) {
  const auto& v = json_member(j, key, field);
  if (!v.is_number_integer()) throw InputError(field + "." + key, "expected a whole number");
  return v.get<int>();
}

}  // namespace afsmc::campaign
