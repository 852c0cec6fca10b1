#pragma once
// Strict parsing of "a,b,c" command-line vectors: exactly three finite numbers, or InputError naming
// the option.
#include <string>

#include "common/scalar.hpp"

namespace afsmc::cli {
Vec3<double> parse_vec3(const std::string& text, const std::string& option);
}
