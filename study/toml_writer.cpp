#include "study/toml_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace afsmc::study::detail {

std::string format_double(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);  // shortest round-trip form
  std::string s(buf, end);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";  // "100" would read back as an integer
  return s;
}

std::string quote(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char esc[8];
          std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += esc;
        } else {
          out += c;  // UTF-8 bytes pass through unchanged
        }
    }
  }
  return out + "\"";
}

void TomlWriter::field(std::string_view key, const std::vector<std::string>& x) {
  std::string s = "[";
  for (std::size_t i = 0; i < x.size(); ++i) s.append(i ? ", " : "").append(quote(x[i]));
  put(key, s + "]");
}

void TomlWriter::field(std::string_view key, const Vec3<double>& x) {
  std::string s = "[";  // appended piecewise: "[" + std::string trips GCC 12's -Wrestrict false positive
  for (int i = 0; i < 3; ++i) s.append(i ? ", " : "").append(format_double(x[i]));
  put(key, s + "]");
}

void TomlWriter::field(std::string_view key, const std::array<double, 5>& x) {
  std::string s = "[";
  for (std::size_t i = 0; i < x.size(); ++i) s.append(i ? ", " : "").append(format_double(x[i]));
  put(key, s + "]");
}

void TomlWriter::field(std::string_view key, const control::RuleTable& rules) {
  std::string s = "[\n";
  for (const auto& row : rules) {
    s += "  [";
    for (std::size_t j = 0; j < row.size(); ++j) {
      const int set = row[j];
      // An index outside the five sets cannot come from the reader; print it so the error is visible.
      s.append(j ? ", " : "").append(set >= 0 && set < 5 ? quote(kOutputSetNames[set]) : std::to_string(set));
    }
    s += "],\n";
  }
  put(key, s + "]");
}

namespace {
void emit(const TomlNode& node, const std::string& path, std::string& out) {
  for (const auto& [key, value] : node.values) out += key + " = " + value + "\n";
  for (const auto& child : node.children) {
    const std::string sub = path.empty() ? child.key : path + "." + child.key;
    for (const TomlNode& n : child.nodes) {
      out.append(child.array_of_tables ? "\n[[" : "\n[").append(sub).append(child.array_of_tables ? "]]\n" : "]\n");
      emit(n, sub, out);
    }
  }
}
}  // namespace

std::string render(const TomlNode& root) {
  std::string out;
  emit(root, "", out);
  return out;
}

}  // namespace afsmc::study::detail
