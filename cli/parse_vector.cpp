#include "cli/parse_vector.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "common/errors.hpp"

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
    if (item.empty() || end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(x))
      throw InputError(option, "'" + item + "' is not a finite number (expected three comma-separated numbers)");
    values.push_back(x);
  }
  if (!text.empty() && text.back() == ',') throw InputError(option, "trailing comma in '" + text + "'");
  if (values.size() != 3)
    throw InputError(option, "expected three comma-separated numbers, got " + std::to_string(values.size()));
  return {values[0], values[1], values[2]};
}

}  // namespace afsmc::cli
