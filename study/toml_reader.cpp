#include "study/toml_reader.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>

namespace afsmc::study::detail {

std::string position_of(const toml::node& node) {
  const toml::source_region& r = node.source();
  const std::string file = r.path ? *r.path : std::string("<input>");
  return file + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
}

std::string display_key(std::string_view key) {
  const bool bare = !key.empty() && key.size() <= 64 &&
                    key.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") ==
                        std::string_view::npos;
  return bare ? std::string(key) : quote_input(key);
}

const char* type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a floating-point number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

void TomlReader::fail(const std::string& path, const toml::node& at, const std::string& reason) {
  throw InputError(path, reason + " (at " + position_of(at) + ")");
}

const toml::node* TomlReader::lookup(std::string_view key) {
  known_.emplace_back(key);
  const toml::node* n = table_.get(key);
  if (n) where_[path_of(key)] = position_of(*n);
  return n;
}

void TomlReader::finish() const {
  for (const auto& [key, node] : table_) {
    if (std::find(known_.begin(), known_.end(), key.str()) != known_.end()) continue;
    std::string allowed;
    for (const std::string& k : known_) allowed += (allowed.empty() ? "" : ", ") + k;
    const std::string where = path_.empty() ? "at the top level" : "in [" + path_ + "]";
    // The key's own position: the value may be a sub-table defined elsewhere.
    throw InputError(path_of(display_key(key.str())),
                     "unknown key " + where + " (allowed: " + allowed + ") (at " +
                         (key.source().path ? *key.source().path : std::string("<input>")) + ":" +
                         std::to_string(key.source().begin.line) + ":" + std::to_string(key.source().begin.column) +
                         ")");
  }
}

std::string TomlReader::string_value(const toml::node& n, const std::string& path) const {
  const auto* s = n.as_string();
  if (!s) fail(path, n, std::string("expected a string, got ") + type_name(n));
  return s->get();
}

double TomlReader::number_value(const toml::node& n, const std::string& path) const {
  if (const auto* f = n.as_floating_point()) return f->get();
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());  // "m3 = 24" means 24.0
  fail(path, n, std::string("expected a number, got ") + type_name(n));
}

void TomlReader::field(std::string_view key, double& x) {
  if (const toml::node* n = lookup(key)) x = number_value(*n, path_of(key));
}

namespace {
std::int64_t integer_value(const toml::node& n, const std::string& path, std::int64_t lo, std::int64_t hi,
                           const char* what) {
  const auto* i = n.as_integer();
  if (!i) TomlReader::fail(path, n, std::string("expected an integer, got ") + type_name(n));
  const std::int64_t v = i->get();
  if (v < lo || v > hi)
    TomlReader::fail(path, n,
                     "out of range for " + std::string(what) + " (got " + std::to_string(v) + ", allowed " +
                         std::to_string(lo) + " .. " + std::to_string(hi) + ")");
  return v;
}
}  // namespace

void TomlReader::field(std::string_view key, int& x) {
  if (const toml::node* n = lookup(key))
    x = static_cast<int>(integer_value(*n, path_of(key), INT_MIN, INT_MAX, "an int"));
}
void TomlReader::field(std::string_view key, long& x) {
  if (const toml::node* n = lookup(key)) x = integer_value(*n, path_of(key), LONG_MIN, LONG_MAX, "a long");
}
void TomlReader::field(std::string_view key, unsigned long& x) {
  // TOML integers are signed 64-bit: a seed is 0 .. 2^63-1.
  if (const toml::node* n = lookup(key))
    x = static_cast<unsigned long>(integer_value(*n, path_of(key), 0, INT64_MAX, "an unsigned integer (seed)"));
}

void TomlReader::field(std::string_view key, bool& x) {
  const toml::node* n = lookup(key);
  if (!n) return;
  const auto* b = n->as_boolean();
  if (!b) fail(path_of(key), *n, std::string("expected a boolean (true or false), got ") + type_name(*n));
  x = b->get();
}

void TomlReader::field(std::string_view key, std::string& x) {
  if (const toml::node* n = lookup(key)) x = string_value(*n, path_of(key));
}

void TomlReader::field(std::string_view key, std::vector<std::string>& x) {
  const toml::node* n = lookup(key);
  if (!n) return;
  const std::string path = path_of(key);
  const toml::array* a = n->as_array();
  if (!a) fail(path, *n, std::string("expected an array of strings, got ") + type_name(*n));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string element = path + "[" + std::to_string(i) + "]";
    where_[element] = position_of((*a)[i]);
    out.push_back(string_value((*a)[i], element));
  }
  x = std::move(out);
}

template <std::size_t N>
void TomlReader::number_array(std::string_view key, double* out) {
  const toml::node* n = lookup(key);
  if (!n) return;
  const std::string path = path_of(key);
  const toml::array* a = n->as_array();
  if (!a) fail(path, *n, "expected an array of " + std::to_string(N) + " numbers, got " + type_name(*n));
  if (a->size() != N)
    fail(path, *n,
         "expected an array of " + std::to_string(N) + " numbers, got " + std::to_string(a->size()) +
             (a->size() == 1 ? " element" : " elements"));
  double tmp[N];
  for (std::size_t i = 0; i < N; ++i) {
    const std::string element = path + "[" + std::to_string(i) + "]";
    where_[element] = position_of((*a)[i]);
    tmp[i] = number_value((*a)[i], element);
  }
  std::copy(tmp, tmp + N, out);
}

void TomlReader::field(std::string_view key, Vec3<double>& x) { number_array<3>(key, x.data()); }
void TomlReader::field(std::string_view key, std::array<double, 5>& x) { number_array<5>(key, x.data()); }

void TomlReader::field(std::string_view key, control::RuleTable& rules) {
  const toml::node* n = lookup(key);
  if (!n) return;
  const std::string path = path_of(key);
  const char* shape = "expected 5 rows (e = NL, NS, ZE, PS, PL) of 5 output sets (columns ė = NL .. PL)";
  const toml::array* rows = n->as_array();
  if (!rows || rows->size() != 5) fail(path, *n, shape);
  control::RuleTable out{};
  for (std::size_t r = 0; r < 5; ++r) {
    const std::string row_path = path + "[" + std::to_string(r) + "]";
    const toml::array* row = (*rows)[r].as_array();
    if (!row || row->size() != 5) fail(row_path, (*rows)[r], shape);
    for (std::size_t c = 0; c < 5; ++c) {
      const std::string cell = row_path + "[" + std::to_string(c) + "]";
      where_[cell] = position_of((*row)[c]);
      const std::string name = string_value((*row)[c], cell);
      const auto it =
          std::find_if(kOutputSetNames.begin(), kOutputSetNames.end(), [&](const char* s) { return name == s; });
      if (it == kOutputSetNames.end())
        fail(cell, (*row)[c], "unknown output set " + quote_input(name) + " (allowed: S, MS, M, ML or L)");
      out[r][c] = static_cast<int>(it - kOutputSetNames.begin());
    }
  }
  rules = out;
}

}  // namespace afsmc::study::detail
