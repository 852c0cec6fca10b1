#pragma once
// Reads a study from a parsed TOML table through the schema (schema.hpp), strictly: a key the schema
// does not list, a value of the wrong type, a vector of the wrong length or an unknown name is an
// InputError naming the full key path ("controller.fuzzy.output[2]") and the source position.
// Keys that are absent keep the value already in the struct (the caller starts from default_study()).
// Internal to study/; the public entry points are in load.hpp.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <toml++/toml.h>

#include "common/errors.hpp"
#include "common/scalar.hpp"
#include "common/text.hpp"
#include "control/controller_config.hpp"
#include "study/enum_names.hpp"

namespace afsmc::study::detail {

// key path -> "file:line:column" of its value, for the messages of checks made after reading.
using SourceMap = std::map<std::string, std::string>;

std::string position_of(const toml::node& node);  // "file:line:column"
// A key from the file as it appears in a key path: as written when it is a short bare key, else quoted
// and cut (quote_input), so that a message cannot carry control characters or grow with the input.
std::string display_key(std::string_view key);
const char* type_name(const toml::node& node);  // "a string", "an integer", ...

class TomlReader {
 public:
  TomlReader(const toml::table& table, std::string path, SourceMap& where)
      : table_(table), path_(std::move(path)), where_(where) {}

  void field(std::string_view key, double& x);
  void field(std::string_view key, int& x);
  void field(std::string_view key, long& x);
  void field(std::string_view key, unsigned long& x);
  void field(std::string_view key, bool& x);
  void field(std::string_view key, std::string& x);
  void field(std::string_view key, std::vector<std::string>& x);  // an array of strings (may be empty)
  void field(std::string_view key, Vec3<double>& x);
  void field(std::string_view key, std::array<double, 5>& x);
  void field(std::string_view key, control::RuleTable& rules);
  template <class E>
  requires std::is_enum_v<E>
  void field(std::string_view key, E& x) {
    const toml::node* n = lookup(key);
    if (!n) return;
    const std::string name = string_value(*n, path_of(key));
    for (const auto& [value, text] : enum_names(E{}))
      if (name == text) {
        x = value;
        return;
      }
    fail(path_of(key), *n, "unknown value " + quote_input(name) + " (allowed: " + allowed_names<E>() + ")");
  }
  template <class X>
  void required(std::string_view key, X& x) {
    if (!table_.contains(key)) fail(path_of(key), table_, "missing; this key is required");
    field(key, x);
  }

  template <class Fn>
  void table(std::string_view key, Fn&& fn) {
    const toml::node* n = lookup(key);
    if (!n) return;
    const toml::table* t = n->as_table();
    if (!t) fail(path_of(key), *n, std::string("expected a table, got ") + type_name(*n));
    TomlReader sub(*t, path_of(key), where_);
    fn(sub);
    sub.finish();
  }
  // A present key replaces the whole vector; each entry starts from T{}.
  template <class T, class Fn>
  void array_of_tables(std::string_view key, std::vector<T>& items, Fn&& fn) {
    const toml::node* n = lookup(key);
    if (!n) return;
    const toml::array* a = n->as_array();
    if (!a)
      fail(path_of(key), *n,
           std::string("expected an array of tables ([[") + std::string(key) + "]]), got " + type_name(*n));
    std::vector<T> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string path = path_of(key) + "[" + std::to_string(i) + "]";
      const toml::table* t = (*a)[i].as_table();
      if (!t) fail(path, (*a)[i], std::string("expected a table, got ") + type_name((*a)[i]));
      where_[path] = position_of(*t);
      TomlReader sub(*t, path, where_);
      T item{};
      fn(sub, item);
      sub.finish();
      out.push_back(std::move(item));
    }
    items = std::move(out);
  }

  // Refuses every key of this table that the schema did not ask for.
  void finish() const;

  [[noreturn]] static void fail(const std::string& path, const toml::node& at, const std::string& reason);

 private:
  std::string path_of(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  // Marks `key` as known here; returns its node (recording the position) or nullptr when absent.
  const toml::node* lookup(std::string_view key);
  std::string string_value(const toml::node& n, const std::string& path) const;
  double number_value(const toml::node& n, const std::string& path) const;
  template <std::size_t N>
  void number_array(std::string_view key, double* out);

  const toml::table& table_;
  std::string path_;
  SourceMap& where_;
  std::vector<std::string> known_;
};

}  // namespace afsmc::study::detail
