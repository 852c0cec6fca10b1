#pragma once
// The range checks every validator uses: each throws InputError(field, reason) with the value it got, so
// that a configuration error names its key and says why, in the same words wherever it is found.
#include <cmath>
#include <string>

#include "common/errors.hpp"
#include "common/scalar.hpp"
#include "common/text.hpp"

namespace afsmc::checks {

// "path[i]".
inline std::string at(const std::string& path, int i) {
  std::string s = path;
  s.append("[").append(std::to_string(i)).append("]");
  return s;
}
inline void require(bool ok, const std::string& field, const std::string& reason) {
  if (!ok) throw InputError(field, reason);
}
inline void finite(double x, const std::string& field) {
  require(std::isfinite(x), field, "must be a finite number (got " + format_number(x) + ")");
}
inline void positive(double x, const std::string& field) {
  finite(x, field);
  require(x > 0, field, "must be > 0 (got " + format_number(x) + ")");
}
inline void non_negative(double x, const std::string& field) {
  finite(x, field);
  require(x >= 0, field, "must be >= 0 (got " + format_number(x) + ")");
}
inline void at_least(long x, long lo, const std::string& field) {
  require(x >= lo, field, "must be >= " + std::to_string(lo) + " (got " + std::to_string(x) + ")");
}
// A relative deviation ×(1 ± d): d = 1 would allow a zero mass.
inline void fraction(double x, const std::string& field) {
  finite(x, field);
  require(x >= 0 && x < 1, field, "must be in [0, 1) (got " + format_number(x) + ")");
}
inline void finite(const Vec3<double>& v, const std::string& field) {
  for (int i = 0; i < 3; ++i) finite(v[i], at(field, i));
}
inline void positive(const Vec3<double>& v, const std::string& field) {
  for (int i = 0; i < 3; ++i) positive(v[i], at(field, i));
}
inline void non_negative(const Vec3<double>& v, const std::string& field) {
  for (int i = 0; i < 3; ++i) non_negative(v[i], at(field, i));
}

}  // namespace afsmc::checks
