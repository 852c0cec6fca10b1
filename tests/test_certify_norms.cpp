// The interval-matrix bounds of certify/norms.hpp hold for every member: ‖A‖₂ ≤ spectral_norm_upper,
// lambda_min_lower ≤ λ_min((A + Aᵀ)/2) ≤ lambda_min_upper for random members of random interval matrices;
// they are tight where they should be (diagonal: exact), and a midpoint-only bound would fail.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "certify/norms.hpp"

using namespace afsmc;
using namespace afsmc::certify;

namespace {

double norm2(const Mat3<double>& a) { return Eigen::JacobiSVD<Mat3<double>>(a).singularValues()(0); }
double lambda_min_sym(const Mat3<double>& a) {
  return Eigen::SelfAdjointEigenSolver<Mat3<double>>(0.5 * (a + a.transpose())).eigenvalues()(0);
}

}  // namespace

TEST_CASE("interval-matrix norm and eigenvalue bounds hold for random members (rapidcheck)", "[certify][norms]") {
  rc::prop("members of [C - R, C + R] obey the bounds", [] {
    Mat3<Interval> a;
    Mat3<double> lo, hi;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double c = *rc::gen::inRange(-1000, 1001) / 100.0, r = *rc::gen::inRange(0, 300) / 100.0;
        lo(i, j) = c - r;
        hi(i, j) = c + r;
        a(i, j) = Interval(lo(i, j), hi(i, j));
      }
    const double up = spectral_norm_upper(a), lmin_lo = lambda_min_lower(a), lmin_up = lambda_min_upper(a);
    RC_ASSERT(lmin_lo <= lmin_up);
    for (int k = 0; k < 8; ++k) {
      Mat3<double> m;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const int u = *rc::gen::inRange(0, 1001);
          m(i, j) = (k & 1) ? (u % 2 ? lo(i, j) : hi(i, j)) : lo(i, j) + u / 1000.0 * (hi(i, j) - lo(i, j));
        }
      RC_ASSERT(norm2(m) <= up * (1 + 1e-12));
      RC_ASSERT(lambda_min_sym(m) >= lmin_lo - 1e-12 * (1 + std::abs(lmin_lo)));
      RC_ASSERT(lambda_min_sym(m) <= lmin_up + 1e-12 * (1 + std::abs(lmin_up)));
    }
  });
}

TEST_CASE("the bounds are exact for diagonal matrices and need the magnitudes, not the midpoint", "[certify][norms]") {
  Mat3<Interval> d = Mat3<Interval>::Constant(Interval(0.0));
  d(0, 0) = Interval(2.0, 3.0);
  d(1, 1) = Interval(-5.0, 1.0);
  d(2, 2) = Interval(0.5);
  CHECK(spectral_norm_upper(d) == Approx(5.0).epsilon(1e-14));
  CHECK(spectral_norm_upper(d) >= 5.0);
  CHECK(lambda_min_lower(d) == Approx(-5.0).epsilon(1e-14));
  CHECK(lambda_min_lower(d) <= -5.0);
  // The midpoint of [-5, 1] is -2: a bound from the midpoint matrix (norm 2.5) would miss the member -5.
  Mat3<double> mid = Mat3<double>::Zero();
  mid(0, 0) = 2.5;
  mid(1, 1) = -2.0;
  mid(2, 2) = 0.5;
  CHECK(norm2(mid) < 5.0);
  // Off-diagonal coupling: Gershgorin's radius is what keeps the lower bound sound.
  Mat3<Interval> g = Mat3<Interval>::Identity();
  g(0, 1) = g(1, 0) = Interval(0.9, 1.1);
  Mat3<double> worst = Mat3<double>::Identity();
  worst(0, 1) = worst(1, 0) = 1.1;
  CHECK(lambda_min_lower(g) <= lambda_min_sym(worst));
  CHECK(lambda_min_sym(worst) < 0.0);
  CHECK(lambda_min_upper(g) >= lambda_min_sym(worst));
}
