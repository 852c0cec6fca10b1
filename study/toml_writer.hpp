#pragma once
// Writes a study as TOML through the schema (schema.hpp): every key, in schema order, exact numbers.
// Internal to study/; the public entry point is to_toml() in load.hpp.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/scalar.hpp"
#include "control/controller_config.hpp"
#include "study/enum_names.hpp"

namespace afsmc::study::detail {

// A TOML table being written: its key = value lines, then its sub-tables and arrays of tables
// (TOML requires the plain keys of a table before any sub-table header).
struct TomlNode {
  struct Child {
    std::string key;
    bool array_of_tables = false;
    std::vector<TomlNode> nodes;  // one for a table, one per [[entry]] otherwise
  };
  std::vector<std::pair<std::string, std::string>> values;  // key, rendered value
  std::vector<Child> children;
};

// Shortest decimal that reads back as the same double (std::to_chars), always with a '.' or exponent
// so that TOML reads a float; inf and nan in TOML spelling.
std::string format_double(double x);
// A TOML basic string with ", \ and control characters escaped.
std::string quote(std::string_view s);
// The document: root values first, then each sub-table under its dotted header.
std::string render(const TomlNode& root);

class TomlWriter {
 public:
  explicit TomlWriter(TomlNode& node) : node_(node) {}

  void field(std::string_view key, double x) { put(key, format_double(x)); }
  void field(std::string_view key, int x) { put(key, std::to_string(x)); }
  void field(std::string_view key, long x) { put(key, std::to_string(x)); }
  void field(std::string_view key, unsigned long x) { put(key, std::to_string(x)); }
  void field(std::string_view key, bool x) { put(key, x ? "true" : "false"); }
  void field(std::string_view key, const std::string& x) { put(key, quote(x)); }
  void field(std::string_view key, const std::vector<std::string>& x);
  void field(std::string_view key, const Vec3<double>& x);
  void field(std::string_view key, const std::array<double, 5>& x);
  void field(std::string_view key, const control::RuleTable& rules);
  template <class E>
  requires std::is_enum_v<E>
  void field(std::string_view key, E x) { put(key, quote(name_of(x))); }
  template <class X>
  void required(std::string_view key, const X& x) {
    field(key, x);
  }

  template <class Fn>
  void table(std::string_view key, Fn&& fn) {
    TomlNode& child = add_child(key, false).nodes.emplace_back();
    TomlWriter sub(child);
    fn(sub);
  }
  template <class T, class Fn>
  void array_of_tables(std::string_view key, const std::vector<T>& items, Fn&& fn) {
    if (items.empty()) {  // no [[key]] header can say "empty": write the empty array itself
      put(key, "[]");
      return;
    }
    TomlNode::Child& child = add_child(key, true);
    for (const T& item : items) {
      TomlWriter sub(child.nodes.emplace_back());
      fn(sub, item);
    }
  }

 private:
  void put(std::string_view key, std::string value) { node_.values.emplace_back(std::string(key), std::move(value)); }
  TomlNode::Child& add_child(std::string_view key, bool array_of_tables) {
    return node_.children.emplace_back(TomlNode::Child{std::string(key), array_of_tables, {}});
  }
  TomlNode& node_;
};

}  // namespace afsmc::study::detail
