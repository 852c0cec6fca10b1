#include "model/model.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "common/all_finite.hpp"
#include "common/errors.hpp"

namespace afsmc::model {

const char* to_string(Variant v) { return name_in(kVariantNames, v); }

Variant parse_variant(const std::string& name, const std::string& field) {
  for (const auto& [v, n] : kVariantNames)
    if (name == n) return v;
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

namespace {
// stableNorm rescales so that it survives overflow and underflow; where the sum of squares is a normal
// double the plain norm agrees with it to an ulp at a fifth of the cost (measured: the stable one was a
// quarter of a sampled-data RK4 run, since the simulator asks at every right-hand-side evaluation).
double column_norm(const Vec3<double>& c) {
  const double sq = c.squaredNorm();
  if (sq > 1e-290 && sq < 1e290) return std::sqrt(sq);
  return c.stableNorm();  // also NaN and inf
}

// Squared column norms in [1e-90, 1e90]: their product and det M are then normal doubles (or det M is
// tiny), so is_singular needs no normalised columns. False for NaN.
bool squared_norms_moderate(double a, double b, double c) {
  constexpr double lo = 1e-90, hi = 1e90;
  return a >= lo && a <= hi && b >= lo && b <= hi && c >= lo && c <= hi;
}
}  // namespace

double singularity_ratio(const Mat3<double>& M) {
  Mat3<double> unit = M;  // columns scaled to unit length first: no overflow of the product of norms
  for (int j = 0; j < 3; ++j) {
    const double n = column_norm(M.col(j));
    if (!(n > 0.0) || !std::isfinite(n)) return 0.0;  // a zero or non-finite column
    unit.col(j) /= n;
  }
  const double r = std::abs(unit.determinant());
  return std::isfinite(r) ? r : 0.0;
}

bool is_singular(const Mat3<double>& M) {
  const double a = M.col(0).squaredNorm(), b = M.col(1).squaredNorm(), c = M.col(2).squaredNorm();
  if (squared_norms_moderate(a, b, c)) {
    const double d = M.determinant();
    return d * d <= kSingularRatio * kSingularRatio * (a * b * c);  // |d| / √(abc) ≤ r, squared
  }
  return singularity_ratio(M) <= kSingularRatio;
}

namespace {
// Decided on D^-1/2 S D^-1/2 (D = diag S), which has the inertia of S (Sylvester) and a unit diagonal:
// the closed-form eigenvalues of S itself lose the small ones once the largest entry is 1e16 times
// larger (M11 ∝ q3² of the consistent model), and a diagonal M would read as indefinite. Positive definite
// iff the pivots of its LDLᵀ factorisation are: no root of a cubic (the eigen-solve was a third of this
// per-sample test); the first pivot is 1.
bool positive_definite(const Mat3<double>& S) {
  const Vec3<double> d = S.diagonal();
  if (!(d.array() > 0.0).all()) return false;
  const Vec3<double> r = d.cwiseSqrt().cwiseInverse();
  const double u10 = S(1, 0) * r[1] * r[0], u20 = S(2, 0) * r[2] * r[0], u21 = S(2, 1) * r[2] * r[1];
  const double d2 = 1.0 - u10 * u10;
  if (!(d2 > 0.0)) return false;
  const double l21 = (u21 - u20 * u10) / d2;
  return 1.0 - u20 * u20 - l21 * l21 * d2 > 0.0;
}
}  // namespace

MassStatus mass_status(const Mat3<double>& M) {
  if (!all_finite(M)) return MassStatus::NonFinite;
  if (is_singular(M)) return MassStatus::Singular;
  // qdᵀ M qd ≤ 0 for some qd: kinetic energy is not positive; forward dynamics is not physical.
  if (!positive_definite(0.5 * (M + M.transpose()))) return MassStatus::Indefinite;
  return MassStatus::Ok;
}

MassCheck check_mass_matrix(const Mat3<double>& M) {
  MassCheck c;
  c.status = mass_status(M);
  if (c.status == MassStatus::NonFinite) {
    c.min_eig_sym = std::numeric_limits<double>::quiet_NaN();
    c.det = std::numeric_limits<double>::quiet_NaN();
    return c;
  }
  const Mat3<double> sym = 0.5 * (M + M.transpose());
  Eigen::SelfAdjointEigenSolver<Mat3<double>> es;
  es.computeDirect(sym, Eigen::EigenvaluesOnly);
  c.min_eig_sym = es.eigenvalues()[0];
  c.det = M.determinant();
  return c;
}

}  // namespace afsmc::model
