#include "certify/norms.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "certify/grad_interval.hpp"
#include "common/special_values.hpp"

namespace afsmc::certify {

double magnitude(const Interval& x) {
  if (!bounded(x)) return kInf;
  return std::max(std::abs(x.lower()), std::abs(x.upper()));
}

double spectral_norm_upper(const Mat3<Interval>& a) {
  Mat3<double> b;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      b(i, j) = magnitude(a(i, j));
      if (!std::isfinite(b(i, j))) return kInf;
    }
  // Frobenius.
  Interval fro(0.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) fro += boost::numeric::square(Interval(b(i, j)));
  double best = boost::numeric::sqrt(fro).upper();
  // √(‖B‖₁ ‖B‖∞).
  Interval n1(0.0), ninf(0.0);
  for (int j = 0; j < 3; ++j) {
    Interval col(0.0), row(0.0);
    for (int i = 0; i < 3; ++i) {
      col += Interval(b(i, j));
      row += Interval(b(j, i));
    }
    n1 = boost::numeric::max(n1, col);
    ninf = boost::numeric::max(ninf, row);
  }
  best = std::min(best, boost::numeric::sqrt(n1 * ninf).upper());
  // Collatz–Wielandt on C = BᵀB with x from a power iteration (x > 0 kept by a floor).
  Mat3<double> cd = b.transpose() * b;
  Vec3<double> x = Vec3<double>::Ones();
  for (int it = 0; it < 50; ++it) {
    Vec3<double> y = cd * x;
    const double m = y.maxCoeff();
    if (!(m > 0)) break;
    x = (y / m).cwiseMax(1e-30);
  }
  Mat3<Interval> c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Interval s(0.0);
      for (int k = 0; k < 3; ++k) s += Interval(b(k, i)) * Interval(b(k, j));
      c(i, j) = s;
    }
  double rho = 0.0;
  for (int i = 0; i < 3; ++i) {
    Interval cx(0.0);
    for (int j = 0; j < 3; ++j) cx += c(i, j) * Interval(x[j]);
    rho = std::max(rho, (cx / Interval(x[i])).upper());
  }
  if (std::isfinite(rho)) best = std::min(best, boost::numeric::sqrt(Interval(rho)).upper());
  return best;
}

Mat3<Interval> symmetric_part(const Mat3<Interval>& a) {
  Mat3<Interval> s;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s(i, j) = i == j ? a(i, i) : Interval((a(i, j) + a(j, i)) / 2.0);
  return s;
}

double lambda_min_lower(const Mat3<Interval>& a) {
  const Mat3<Interval> s = symmetric_part(a);
  double best = kInf;
  for (int i = 0; i < 3; ++i) {
    if (!bounded(s(i, i))) return -kInf;
    Interval r(s(i, i).lower());
    for (int j = 0; j < 3; ++j)
      if (j != i) r -= Interval(magnitude(s(i, j)));
    best = std::min(best, r.lower());
  }
  return std::isnan(best) ? -kInf : best;
}

double lambda_min_upper(const Mat3<Interval>& a) {
  const Mat3<Interval> s = symmetric_part(a);
  double best = kInf;
  for (int i = 0; i < 3; ++i) best = std::min(best, s(i, i).upper());
  Mat3<double> mid;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) mid(i, j) = bounded(s(i, j)) ? boost::numeric::median(s(i, j)) : 0.0;
  Eigen::SelfAdjointEigenSolver<Mat3<double>> es(mid);
  if (es.info() == Eigen::Success) {
    const Vec3<double> u = es.eigenvectors().col(0);
    Interval num(0.0), den(0.0);
    for (int i = 0; i < 3; ++i) {
      den += boost::numeric::square(Interval(u[i]));
      for (int j = 0; j < 3; ++j) num += Interval(u[i]) * s(i, j) * Interval(u[j]);
    }
    const double q = (num / den).upper();
    if (std::isfinite(q)) best = std::min(best, q);
  }
  return std::isnan(best) ? kInf : best;
}

}  // namespace afsmc::certify
