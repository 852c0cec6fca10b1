// The dense Bunch–Kaufman factorisation under Ipopt (proofs/dense_ldlt.hpp): solutions with residuals at
// rounding level and the inertia of an eigen-decomposition, on symmetric indefinite matrices that need 2×2
// pivots; singular and non-finite matrices refused; and the residual check failing on a broken factor.
#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "common/rng.hpp"
#include "proofs/dense_ldlt.hpp"

using namespace afsmc;
using namespace afsmc::proofs;

namespace {

// A random symmetric n×n matrix; zero_diagonal forces 2×2 pivots (a KKT matrix's constraint block is zero).
Eigen::MatrixXd random_symmetric(Rng& rng, int n, bool zero_diagonal) {
  Eigen::MatrixXd a(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) a(i, j) = a(j, i) = i == j && zero_diagonal ? 0.0 : rng.uniform(-1.0, 1.0);
  return a;
}

std::vector<double> entries(const Eigen::MatrixXd& a) { return {a.data(), a.data() + a.size()}; }

int negative_eigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  return static_cast<int>((ev.array() < 0).count());
}

double relative_residual(const Eigen::MatrixXd& a, const LdltFactor& f, const Eigen::VectorXd& b) {
  Eigen::VectorXd x = b;
  ldlt_solve(f, x.data());
  return (a * x - b).norm() / (a.norm() * x.norm() + b.norm());
}

}  // namespace

TEST_CASE("dense LDLt solves symmetric indefinite systems and counts their negative eigenvalues") {
  Rng rng(derive_seed(4011, 0));
  int two_by_two = 0;
  for (int t = 0; t < 600; ++t) {
    const int n = 1 + t % 40;
    const Eigen::MatrixXd a = random_symmetric(rng, n, t % 3 == 0);
    LdltFactor f;
    const LdltResult r = ldlt_factor(n, entries(a), f);
    if (n == 1 && t % 3 == 0) {  // [0]: singular
      CHECK(r.status == LdltResult::Status::Singular);
      continue;
    }
    REQUIRE(r.status == LdltResult::Status::Ok);
    for (int b : f.block) two_by_two += b == 2;
    Eigen::VectorXd rhs(n);
    for (int i = 0; i < n; ++i) rhs[i] = rng.uniform(-1.0, 1.0);
    INFO("n " << n << " case " << t);
    CHECK(relative_residual(a, f, rhs) < 1e-13);
    CHECK(r.negative == negative_eigenvalues(a));
    CHECK(r.rank == n);
  }
  CHECK(two_by_two > 100);  // the 2×2 pivots were exercised
}

TEST_CASE("dense LDLt refuses a singular or non-finite matrix, and its residual check catches a broken factor") {
  Eigen::MatrixXd a(3, 3);
  a << 2, 1, 0, 1, 2, 0, 0, 0, 0;  // the third column is zero
  LdltFactor f;
  const LdltResult singular = ldlt_factor(3, entries(a), f);
  CHECK(singular.status == LdltResult::Status::Singular);
  CHECK(singular.rank == 2);
  a(2, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK(ldlt_factor(3, entries(a), f).status == LdltResult::Status::NotFinite);

  Rng rng(derive_seed(4011, 1));
  const Eigen::MatrixXd k = random_symmetric(rng, 12, true);
  REQUIRE(ldlt_factor(12, entries(k), f).status == LdltResult::Status::Ok);
  const Eigen::VectorXd rhs = Eigen::VectorXd::Ones(12);
  CHECK(relative_residual(k, f, rhs) < 1e-13);
  LdltFactor no_swaps = f;  // the interchanges dropped: the solve no longer inverts K
  for (std::size_t i = 0; i < no_swaps.swap.size(); ++i)
    no_swaps.swap[i] = static_cast<int>(i) + no_swaps.block[i] - (no_swaps.block[i] ? 1 : 0);
  CHECK(relative_residual(k, no_swaps, rhs) > 1e-3);
}
