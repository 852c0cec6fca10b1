#pragma once
// The leaves of a TOML document by key path ("controller.fuzzy.output", "scenarios[1].trajectory.kind"),
// each with its value as toml++ prints it: what the study tests compare key for key.
#include <toml++/toml.h>

#include <map>
#include <set>
#include <sstream>
#include <string>

namespace afsmc::test {

inline void toml_leaves(const toml::table& t, const std::string& path, std::map<std::string, std::string>& out) {
  for (const auto& [key, node] : t) {
    const std::string p = path.empty() ? std::string(key.str()) : path + "." + std::string(key.str());
    if (const auto* sub = node.as_table()) {
      toml_leaves(*sub, p, out);
    } else if (const auto* arr = node.as_array(); arr && arr->is_array_of_tables()) {
      for (std::size_t i = 0; i < arr->size(); ++i)
        toml_leaves(*(*arr)[i].as_table(), p + "[" + std::to_string(i) + "]", out);
    } else {
      std::ostringstream s;
      node.visit([&](const auto& n) { s << n; });
      out[p] = s.str();
    }
  }
}

inline std::map<std::string, std::string> leaf_values(const std::string& text) {
  std::map<std::string, std::string> out;
  toml_leaves(toml::parse(text), "", out);
  return out;
}

inline std::set<std::string> leaf_keys(const std::string& text) {
  std::set<std::string> keys;
  for (const auto& [k, v] : leaf_values(text)) keys.insert(k);
  return keys;
}

}  // namespace afsmc::test
