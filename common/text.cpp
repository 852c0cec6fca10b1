#include "common/text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace afsmc {

std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

namespace {

// Appends `c` escaped when it is not plain printable ASCII; `quote` also escapes '"' and '\'.
void append_escaped(std::string& out, unsigned char c, bool quote) {
  static const char* hex = "0123456789abcdef";
  if (quote && (c == '"' || c == '\\')) {
    out += '\\';
    out += static_cast<char>(c);
  } else if (c == '\n') {
    out += "\\n";
  } else if (c == '\t') {
    out += "\\t";
  } else if (c == '\r') {
    out += "\\r";
  } else if (c < 0x20 || c == 0x7f || (quote && c >= 0x80)) {
    out += "\\x";
    out += hex[c >> 4];
    out += hex[c & 15];
  } else {
    out += static_cast<char>(c);
  }
}

}  // namespace

std::string quote_input(std::string_view text, std::size_t max_bytes) {
  std::string out = "\"";
  const std::size_t n = std::min(text.size(), max_bytes);
  for (std::size_t i = 0; i < n; ++i) append_escaped(out, static_cast<unsigned char>(text[i]), true);
  out += '"';
  if (n < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

std::string name_list(const std::vector<std::string>& names, std::size_t max_names) {
  std::string out;
  for (std::size_t k = 0; k < names.size() && k < max_names; ++k) {
    const std::string& n = names[k];
    const bool plain =
        !n.empty() && n.size() <= 64 &&
        n.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_") == std::string::npos;
    out += (k ? ", " : "") + (plain ? n : quote_input(n));
  }
  if (names.size() > max_names) out += ", ... (" + std::to_string(names.size()) + " in all)";
  return out;
}

std::string printable_message(std::string_view text, std::size_t max_bytes) {
  std::string out;
  std::size_t n = std::min(text.size(), max_bytes);
  while (n > 0 && n < text.size() && (static_cast<unsigned char>(text[n]) & 0xc0) == 0x80)
    --n;  // whole UTF-8 characters
  // Non-ASCII bytes are kept: messages carry UTF-8 of their own (q̇, ≥); only control bytes are escaped.
  for (std::size_t i = 0; i < n; ++i) append_escaped(out, static_cast<unsigned char>(text[i]), false);
  if (n < text.size()) out += "... (message cut at " + std::to_string(max_bytes) + " bytes)";
  return out;
}

}  // namespace afsmc
