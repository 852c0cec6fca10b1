#pragma once
// NaN ("not computed", "not applicable") and infinity ("unbounded") by name, for every file that writes them.
#include <limits>

namespace afsmc {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace afsmc
