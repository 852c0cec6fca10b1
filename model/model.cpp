#include "model/model.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "common/errors.hpp"

namespace afsmc::model {

const char* to_string(Variant v) { return v == Variant::Printed ? "printed" : "lagrangian"; }

Variant parse_variant(const std::string& name, const std::string& field) {
  if (name == "printed") return Variant::Printed;
  if (name == "lagrangian") return Variant::Lagrangian;
  throw InputError(field, "unknown model variant '" + name + "' (expected printed or lagrangian)");
}

const char* to_string(MassStatus s) {
  switch (s) {
    case MassStatus::Ok: return "ok";
    case MassStatus::NonFinite: return "mass matrix not finite";
    case MassStatus::Singular: return "mass matrix singular";
    case MassStatus::Indefinite: return "mass matrix indefinite";
  }
  return "unknown";
}

MassCheck check_mass_matrix(const Mat3<double>& M) {
  MassCheck c;
  if (!M.allFinite()) {
    c.status = MassStatus::NonFinite;
    c.min_eig_sym = std::numeric_limits<double>::quiet_NaN();
    c.det = std::numeric_limits<double>::quiet_NaN();
    return c;
  }
  const Mat3<double> sym = 0.5 * (M + M.transpose());
  Eigen::SelfAdjointEigenSolver<Mat3<double>> es;
  es.computeDirect(sym, Eigen::EigenvaluesOnly);
  c.min_eig_sym = es.eigenvalues()[0];
  c.det = M.determinant();
  const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
  if (std::abs(c.det) <= 1e-12 * scale * scale * scale) {
    c.status = MassStatus::Singular;
  } else if (!(c.min_eig_sym > 0.0)) {
    // qdᵀ M qd ≤ 0 for some qd: kinetic energy is not positive; forward dynamics is not physical.
    c.status = MassStatus::Indefinite;
  }
  return c;
}

}  // namespace afsmc::model
