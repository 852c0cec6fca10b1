#pragma once
// Strict parsing of command-line values, each an InputError naming the option on anything else:
// "a,b,c" vectors of exactly three finite numbers, and integers within a stated range.
#include <cstdint>
#include <optional>
#include <string>

#include "common/scalar.hpp"

namespace afsmc::cli {

Vec3<double> parse_vec3(const std::string& text, const std::string& option);

// A decimal integer in [lo, hi]: no sign other than a leading '-', no spaces, no empty value, nothing
// clamped (CLI11 saturates an out-of-range value and takes "" for the default).
std::int64_t parse_integer(const std::string& text, const std::string& option, std::int64_t lo, std::int64_t hi);

// The whole text as a finite decimal number, or nothing (empty, trailing characters, inf, nan, overflow).
std::optional<double> finite_number(const std::string& text);

// finite_number() within [lo, hi], else InputError naming the option.
double parse_real(const std::string& text, const std::string& option, double lo, double hi);

// A seed: 0 .. 2^63-1, the range a TOML file can hold, so that every seed printed can be configured.
std::uint64_t parse_seed(const std::string& text, const std::string& option);

// parse_integer() of an option that was given, or nothing.
std::optional<std::int64_t> parse_optional_integer(const std::optional<std::string>& text, const std::string& option,
                                                   std::int64_t lo, std::int64_t hi);

}  // namespace afsmc::cli
