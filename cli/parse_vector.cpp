#include "cli/parse_vector.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <sstream>
#include <vector>

#include "common/errors.hpp"
#include "common/text.hpp"

namespace afsmc::cli {

Vec3<double> parse_vec3(const std::string& text, const std::string& option) {
  std::vector<double> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const char* begin = item.c_str();
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(begin, &end);
    while (end && *end == ' ') ++end;
    // strtod flags an underflow (1e-320, a subnormal) with ERANGE too: only an overflow is refused.
    const bool overflow = errno == ERANGE && std::abs(x) == HUGE_VAL;
    if (item.empty() || end == begin || end != begin + item.size() || overflow || !std::isfinite(x))
      throw InputError(option, quote_input(item) + " is not a finite number (expected three comma-separated numbers)");
    values.push_back(x);
  }
  if (!text.empty() && text.back() == ',') throw InputError(option, "trailing comma in " + quote_input(text));
  if (values.size() != 3)
    throw InputError(option, "expected three comma-separated numbers, got " + std::to_string(values.size()));
  return {values[0], values[1], values[2]};
}

std::int64_t parse_integer(const std::string& text, const std::string& option, std::int64_t lo, std::int64_t hi) {
  const std::string allowed = " (allowed: an integer " + std::to_string(lo) + " .. " + std::to_string(hi) + ")";
  if (text.empty()) throw InputError(option, "empty value" + allowed);
  std::int64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec == std::errc::result_out_of_range) throw InputError(option, quote_input(text) + " is out of range" + allowed);
  if (ec != std::errc() || ptr != end) throw InputError(option, quote_input(text) + " is not an integer" + allowed);
  if (v < lo || v > hi) throw InputError(option, quote_input(text) + " is out of range" + allowed);
  return v;
}

std::uint64_t parse_seed(const std::string& text, const std::string& option) {
  return static_cast<std::uint64_t>(parse_integer(text, option, 0, std::numeric_limits<std::int64_t>::max()));
}

std::optional<std::int64_t> parse_optional_integer(const std::optional<std::string>& text, const std::string& option,
                                                   std::int64_t lo, std::int64_t hi) {
  if (!text) return std::nullopt;
  return parse_integer(*text, option, lo, hi);
}

std::optional<double> finite_number(const std::string& text) {
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (text.empty() || used != text.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

double parse_real(const std::string& text, const std::string& option, double lo, double hi) {
  const std::optional<double> v = finite_number(text);
  if (!v) throw InputError(option, "must be a number, got \"" + text + "\"");
  if (!(*v >= lo && *v <= hi))
    throw InputError(option, "must be in [" + format_number(lo) + ", " + format_number(hi) + "], got " + text);
  return *v;
}

}  // namespace afsmc::cli
