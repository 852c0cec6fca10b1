// The model's identities on every scalar type it is instantiated on (double, AutoDiff, Interval): M symmetric
// and positive definite, Ṁ − 2C skew-symmetric, and eq. (1)'s forward dynamics undoing its inverse dynamics.
// On AutoDiff the identity's gradient is zero too; on Interval it holds as an inclusion over small boxes, whose
// enclosures contain the double evaluation at sampled points.
#include <catch2/catch.hpp>

#include "model/model.hpp"
#include "model/workspace.hpp"
#include "test_common_scalar_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::model;

namespace {

// Parameters with every term of eq. (1) present: an arm offset and friction.
Parameters<double> full_parameters() {
  Parameters<double> p;
  p.c3 = 0.1;
  p.viscous = Vec3<double>(2.0, 3.0, 1.5);
  p.coulomb = Vec3<double>(0.5, 1.0, 0.8);
  p.coulomb_smoothing = 0.5;
  return p;
}

// Seeded states in the workspace, |q̇_i| <= 2.
struct StateDraw {
  Vec3<double> q, qd;
};
StateDraw draw_state(Rng& rng) {
  StateDraw s;
  const Vec3<double> lo = workspace_q_lo(), hi = workspace_q_hi();
  for (int i = 0; i < 3; ++i) {
    s.q[i] = rng.uniform(lo[i], hi[i]);
    s.qd[i] = rng.uniform(-2.0, 2.0);
  }
  return s;
}

}  // namespace

TEMPLATE_TEST_CASE("on every scalar: M is symmetric positive definite and Mdot - 2C is skew-symmetric",
                   "[model][scalar]", double, AutoDiff, Interval) {
  using T = TestType;
  const Model<double> md(Variant::Lagrangian, full_parameters());
  const Model<T> m = md.cast<T>();
  Rng rng(derive_seed(20261224, 1));
  for (int n = 0; n < 40; ++n) {
    const StateDraw x = draw_state(rng);
    const Vec3<T> q = test::typed_input<T>(x.q, 0), qd = test::typed_input<T>(x.qd, 3);
    const Mat3<T> M = m.M(q), C = *m.C(q, qd);
    const Mat3<T> N = m.Mdot(q, qd) - T(2.0) * C;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const T asym = T(M(i, j) - M(j, i)), skew = T(N(i, j) + N(j, i));
        INFO("state " << n << ", entry " << i << j << ": M - Mᵀ = " << test::describe(asym)
                      << ", N + Nᵀ = " << test::describe(skew));
        CHECK(test::is_zero(asym, 1e-12));
        CHECK(test::is_zero(skew, 1e-9));
      }
    // Leading principal minors positive: proven over the whole box for an interval.
    const T d1 = M(0, 0), d2 = T(M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0)), d3 = M.determinant();
    for (const T& d : {d1, d2, d3}) {
      INFO("state " << n << ": minor " << test::describe(d));
      if constexpr (is_interval_v<T>) CHECK(d.lower() > 0.0);
      else CHECK(value_of(d) > 0.0);
    }
    // The evaluation stands for the double one at the points it covers.
    const auto qs = test::covered_points<T>(x.q, rng), qds = test::covered_points<T>(x.qd, rng);
    for (std::size_t k = 0; k < qs.size(); ++k) {
      const Mat3<double> Mk = md.M(qs[k]), Ck = *md.C(qs[k], qds[k]);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          INFO("state " << n << ", point " << k << ", entry " << i << j);
          CHECK(test::stands_for(M(i, j), Mk(i, j), 1e-14));
          CHECK(test::stands_for(C(i, j), Ck(i, j), 1e-14));
        }
    }
  }
}

TEMPLATE_TEST_CASE("on every scalar: forward dynamics undoes eq. (1)'s inverse dynamics", "[model][scalar]", double,
                   AutoDiff, Interval) {
  using T = TestType;
  Rng rng(derive_seed(20261224, 2));
  for (const Variant variant : {Variant::Lagrangian, Variant::Printed}) {
    const Model<double> md(variant, full_parameters());
    const Model<T> m = md.cast<T>();
    int evaluated = 0;
    for (int n = 0; n < 60; ++n) {
      const StateDraw x = draw_state(rng);
      // The printed A is indefinite on part of the workspace: forward dynamics refuses it there.
      if (check_mass_matrix(md.M(x.q)).min_eig_sym < 0.1) continue;
      ++evaluated;
      const Vec3<double> qdd(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
      const Vec3<double> f_ext(0.3, -0.7, 0.2);
      const Vec3<T> q = test::typed_input<T>(x.q, 0), qd = test::typed_input<T>(x.qd, 3);
      const Vec3<T> a = Vec3<double>(qdd).cast<T>(), f = Vec3<double>(f_ext).cast<T>();
      const Vec3<T> tau = m.inverse_dynamics(q, qd, a, f);
      const Acceleration<T> back = m.forward_dynamics(q, qd, tau, f);
      REQUIRE(back.ok());
      for (int i = 0; i < 3; ++i) {
        const T diff = T(back.qdd[i] - a[i]);
        INFO(to_string(variant) << " state " << n << ", joint " << i << ": q̈ back - q̈ = " << test::describe(diff));
        CHECK(test::is_zero(diff, 1e-9));
      }
      const auto qs = test::covered_points<T>(x.q, rng), qds = test::covered_points<T>(x.qd, rng);
      for (std::size_t k = 0; k < qs.size(); ++k) {
        const Vec3<double> tk = md.inverse_dynamics(qs[k], qds[k], qdd, f_ext);
        for (int i = 0; i < 3; ++i) {
          INFO(to_string(variant) << " state " << n << ", point " << k << ", joint " << i);
          CHECK(test::stands_for(tau[i], tk[i], 1e-13));
        }
      }
    }
    CHECK(evaluated >= 15);
  }
}
