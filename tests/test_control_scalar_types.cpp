// The control law's structure and the fuzzy λ's bounds on every scalar type they are instantiated on (double,
// AutoDiff, Interval): τ_derived − τ_printed = 2 M λ∘ė, the law at zero error is eq. (1)'s inverse dynamics
// along the reference, λ lies among its singletons and its partials within the slope bounds. On AutoDiff an
// identity's gradient is zero too; on Interval each holds as an inclusion over small boxes, whose enclosures
// contain the double evaluation at sampled points.
#include <catch2/catch.hpp>

#include <algorithm>

#include "control/compute_control.hpp"
#include "test_common_scalar_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::control;

namespace {

// A controller of `kind` with every term of the law present: friction in the nominal model, a boundary layer
// wide against the boxes (sw(s) stays informative on an interval s).
ControllerConfig law_config(ControllerKind kind, Law law, Switching sw, Membership membership) {
  ControllerConfig c;
  c.kind = kind;
  c.law = law;
  c.switching.kind = sw;
  c.switching.phi = Vec3<double>(5.0, 5.0, 5.0);
  c.fuzzy.membership = membership;
  c.nominal.c3 = 0.1;
  c.nominal.viscous = Vec3<double>(2.0, 3.0, 1.5);
  return c;
}

// A seeded state and reference: q in the workspace, errors within the fuzzy universes and a little beyond.
struct LawDraw {
  Vec3<double> q, qd;
  Reference<double> ref;
};
LawDraw draw_law_state(Rng& rng) {
  LawDraw x;
  for (int i = 0; i < 3; ++i) {
    x.q[i] = rng.uniform(i == 0 ? -3.0 : 0.1, i == 0 ? 3.0 : 2.0);
    x.qd[i] = rng.uniform(-2.0, 2.0);
    x.ref.q[i] = x.q[i] + rng.uniform(-1.2, 1.2);
    x.ref.qd[i] = x.qd[i] + rng.uniform(-2.5, 2.5);
    x.ref.qdd[i] = rng.uniform(-3.0, 3.0);
  }
  return x;
}

template <class T>
Reference<T> constant_reference(const Reference<double>& r) {
  Reference<T> out;
  out.q = r.q.cast<T>();
  out.qd = r.qd.cast<T>();
  out.qdd = r.qdd.cast<T>();
  return out;
}

}  // namespace

TEMPLATE_TEST_CASE("on every scalar: the derived law exceeds the printed one by 2 M(q) lambda∘ė", "[control][scalar]",
                   double, AutoDiff, Interval) {
  using T = TestType;
  Rng rng(derive_seed(20261224, 11));
  for (const ControllerKind kind : {ControllerKind::Afsmc, ControllerKind::Smc})
    for (const Membership membership : {Membership::Triangular, Membership::Gaussian}) {
      const ControllerConfig derived = law_config(kind, Law::Derived, Switching::Sat, membership);
      ControllerConfig printed = derived;
      printed.law = Law::Printed;
      const model::Model<double> nd = nominal_model(derived);
      const model::Model<T> nominal = nd.cast<T>();
      for (int n = 0; n < 25; ++n) {
        const LawDraw x = draw_law_state(rng);
        const Vec3<T> q = test::typed_input<T>(x.q, 0), qd = test::typed_input<T>(x.qd, 3);
        const Reference<T> ref = constant_reference<T>(x.ref);
        const ControlOutput<T> ud = compute_control(derived, nominal, q, qd, ref);
        const ControlOutput<T> up = compute_control(printed, nominal, q, qd, ref);
        const Vec3<T> two_m_lambda_ed = T(2.0) * mat_vec(nominal.M(q), Vec3<T>(ud.lambda.cwiseProduct(ud.ed)));
        for (int i = 0; i < 3; ++i) {
          const T rest = T(ud.tau[i] - up.tau[i] - two_m_lambda_ed[i]);
          INFO(to_string(kind) << " " << to_string(membership) << " state " << n << ", joint " << i
                               << ": τ_derived − τ_printed − 2 M λ∘ė = " << test::describe(rest));
          CHECK(test::is_zero(rest, 1e-9));
        }
        // Both laws stand for the double law at the points the inputs cover.
        const auto qs = test::covered_points<T>(x.q, rng), qds = test::covered_points<T>(x.qd, rng);
        for (std::size_t k = 0; k < qs.size(); ++k) {
          const Vec3<double> td = compute_control(derived, nd, qs[k], qds[k], x.ref).tau;
          const Vec3<double> tp = compute_control(printed, nd, qs[k], qds[k], x.ref).tau;
          for (int i = 0; i < 3; ++i) {
            INFO(to_string(kind) << " " << to_string(membership) << " state " << n << ", point " << k << ", joint " << i
                                 << ": τ_derived " << test::describe(ud.tau[i]) << " for " << td[i]);
            CHECK(test::stands_for(ud.tau[i], td[i], 1e-12));
            CHECK(test::stands_for(up.tau[i], tp[i], 1e-12));
          }
        }
      }
    }
}

TEMPLATE_TEST_CASE("on every scalar: at zero tracking error every law is the nominal inverse dynamics of the reference",
                   "[control][scalar]", double, AutoDiff, Interval) {
  using T = TestType;
  Rng rng(derive_seed(20261224, 12));
  for (const ControllerKind kind : {ControllerKind::Afsmc, ControllerKind::Smc, ControllerKind::Ctc})
    for (const Law law : {Law::Printed, Law::Derived})
      for (const Switching sw : {Switching::Sign, Switching::Sat, Switching::Tanh}) {
        const ControllerConfig c = law_config(kind, law, sw, Membership::Gaussian);
        const model::Model<double> nd = nominal_model(c);
        const model::Model<T> nominal = nd.cast<T>();
        for (int n = 0; n < 8; ++n) {
          const LawDraw x = draw_law_state(rng);
          const Vec3<T> q = test::typed_input<T>(x.q, 0), qd = test::typed_input<T>(x.qd, 3);
          // The reference is the state itself (the same variables, the same boxes): e = ė = 0.
          Reference<T> ref;
          ref.q = q;
          ref.qd = qd;
          ref.qdd = x.ref.qdd.cast<T>();
          const Vec3<T> tau = compute_control(c, nominal, q, qd, ref).tau;
          const Vec3<T> id = nominal.inverse_dynamics(q, qd, ref.qdd);
          for (int i = 0; i < 3; ++i) {
            const T rest = T(tau[i] - id[i]);
            INFO(to_string(kind) << " " << to_string(law) << " " << to_string(sw) << " state " << n << ", joint " << i
                                 << ": τ − (M q̈_d + h + F + G) = " << test::describe(rest));
            CHECK(test::is_zero(rest, 1e-9));
          }
        }
      }
}

TEMPLATE_TEST_CASE("on every scalar: fuzzy lambda lies among its singletons and its partials within the slope bounds",
                   "[control][fuzzy][scalar]", double, AutoDiff, Interval) {
  using T = TestType;
  Rng rng(derive_seed(20261224, 13));
  FuzzyConfig gaussian;
  gaussian.membership = Membership::Gaussian;
  for (const FuzzyConfig& c : {FuzzyConfig{}, gaussian}) {
    const double lo = *std::min_element(c.output.begin(), c.output.end());
    const double hi = *std::max_element(c.output.begin(), c.output.end());
    Vec3<double> bound_e, bound_ed;
    for (int j = 0; j < 3; ++j) {
      bound_e[j] = fuzzy_slope_bound_e(c, j);
      bound_ed[j] = fuzzy_slope_bound_ed(c, j);
    }
    for (int n = 0; n < 60; ++n) {
      Vec3<double> e, ed;
      for (int j = 0; j < 3; ++j) {
        e[j] = rng.uniform(-1.3, 1.3) * c.e_universe[j];
        ed[j] = rng.uniform(-1.3, 1.3) * c.ed_universe[j];
      }
      const Vec3<T> E = test::typed_input<T>(e, 0), ED = test::typed_input<T>(ed, 3);
      const Vec3<T> lambda = fuzzy_lambda(c, E, ED);
      const LambdaPartials<T> p = fuzzy_lambda_partials(c, E, ED);
      for (int j = 0; j < 3; ++j) {
        INFO(to_string(c.membership) << " draw " << n << ", joint " << j << ": λ = " << test::describe(lambda[j])
                                     << ", ∂λ/∂e = " << test::describe(p.de[j])
                                     << ", ∂λ/∂ė = " << test::describe(p.ded[j]));
        if constexpr (is_interval_v<T>) {
          CHECK(lambda[j].lower() >= lo);
          CHECK(lambda[j].upper() <= hi);
        } else {
          CHECK(value_of(lambda[j]) >= lo);
          CHECK(value_of(lambda[j]) <= hi);
          CHECK(std::abs(value_of(p.de[j])) <= bound_e[j] * (1 + 1e-9));
          CHECK(std::abs(value_of(p.ded[j])) <= bound_ed[j] * (1 + 1e-9));
        }
        if constexpr (is_autodiff_v<T>) {  // the partials are the gradient of λ itself
          CHECK(p.de[j].value() == Approx(lambda[j].derivatives()[j]).margin(1e-9));
          CHECK(p.ded[j].value() == Approx(lambda[j].derivatives()[3 + j]).margin(1e-9));
        }
      }
      const auto es = test::covered_points<T>(e, rng), eds = test::covered_points<T>(ed, rng);
      for (std::size_t k = 0; k < es.size(); ++k) {
        const Vec3<double> lk = fuzzy_lambda(c, es[k], eds[k]);
        const LambdaPartials<double> pk = fuzzy_lambda_partials(c, es[k], eds[k]);
        for (int j = 0; j < 3; ++j) {
          INFO(to_string(c.membership) << " draw " << n << ", point " << k << ", joint " << j);
          CHECK(test::stands_for(lambda[j], lk[j], 1e-14));
          CHECK(test::stands_for(p.de[j], pk.de[j], 1e-12));
          CHECK(test::stands_for(p.ded[j], pk.ded[j], 1e-12));
        }
      }
    }
  }
}
