#include "model/parameters.hpp"

#include <cmath>
#include <string>

#include "common/errors.hpp"
#include "common/text.hpp"

namespace afsmc::model {

namespace {
void require(bool ok, const std::string& field, const std::string& reason) {
  if (!ok) throw InputError(field, reason);
}
void positive(double x, const std::string& field) {
  require(std::isfinite(x), field, "must be a finite number");
  require(x > 0, field, "must be > 0 (got " + format_number(x) + ")");
}
}  // namespace

void validate(const Parameters<double>& p, const std::string& path) {
  positive(p.m1, path + ".m1");
  positive(p.m2, path + ".m2");
  positive(p.m3, path + ".m3");
  positive(p.Iz, path + ".Iz");
  require(std::isfinite(p.g), path + ".g", "must be a finite number");
  require(p.g >= 0, path + ".g", "must be >= 0");
  require(std::isfinite(p.c3), path + ".c3", "must be a finite number");
  for (int i = 0; i < 3; ++i) {
    require(std::isfinite(p.viscous[i]) && p.viscous[i] >= 0, path + ".viscous[" + std::to_string(i) + "]",
            "must be finite and >= 0");
    require(std::isfinite(p.coulomb[i]) && p.coulomb[i] >= 0, path + ".coulomb[" + std::to_string(i) + "]",
            "must be finite and >= 0");
  }
  positive(p.coulomb_smoothing, path + ".coulomb_smoothing");
}

}  // namespace afsmc::model
