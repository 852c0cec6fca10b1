// The sliding mode law (eq. 3) printed and derived, the switching functions, the baselines and the
// dispatch, against hand-computed numbers (python/by hand, arithmetic in the comments).
#include <catch2/catch.hpp>

#include <cmath>

#include "control/compute_control.hpp"

using namespace afsmc;
using namespace afsmc::control;

namespace {

// The state of the hand computations, with the Lagrangian nominal model and Table 1 parameters:
//   q = (0.2, 0.3, 0.5), q̇ = (0.4, −0.1, 0.2); q_d = (0.5, 0.1, 0.7), q̇_d = (0.1, 0.2, −0.3), q̈_d = (1, −2, 0.5)
//   e = (0.3, −0.2, 0.2), ė = (−0.3, 0.3, −0.5); with λ = 8: s = (2.1, −1.3, 1.1)
//   M = diag(1 + m3·0.5², m2 + m3, m3) = diag(6.93379575, 36.367405, 23.735183)
//   h = (2 m3 q3 q̇3 θ̇1, 0, −m3 q3 θ̇1²) = (1.89881464, 0, −1.89881464), G = (0, 36.367405·9.8, 0), F = 0
struct State {
  Vec3<double> q{0.2, 0.3, 0.5}, qd{0.4, -0.1, 0.2};
  Reference<double> ref;
  State() {
    ref.q = Vec3<double>(0.5, 0.1, 0.7);
    ref.qd = Vec3<double>(0.1, 0.2, -0.3);
    ref.qdd = Vec3<double>(1.0, -2.0, 0.5);
  }
};

ControllerConfig smc_config(Law law, Switching sw) {
  ControllerConfig c;
  c.kind = ControllerKind::Smc;
  c.law = law;
  c.switching.kind = sw;
  c.switching.K = Vec3<double>(30.0, 60.0, 40.0);
  c.switching.phi = Vec3<double>(5.0, 5.0, 0.5);  // s/φ = (0.42, −0.26, 2.2): inside, inside, saturated
  c.lambda = Vec3<double>(8.0, 8.0, 8.0);
  return c;
}

void check_tau(const Vec3<double>& tau, double t0, double t1, double t2) {
  CHECK(tau[0] == Approx(t0).epsilon(1e-10));
  CHECK(tau[1] == Approx(t1).epsilon(1e-10));
  CHECK(tau[2] == Approx(t2).epsilon(1e-10));
}

}  // namespace

TEST_CASE("switching functions: sign, sat and tanh at hand-picked points") {
  CHECK(switching_function(Switching::Sign, 0.3, 0.1) == 1.0);
  CHECK(switching_function(Switching::Sign, -1e-9, 0.1) == -1.0);
  CHECK(switching_function(Switching::Sign, 0.0, 0.1) == 0.0);
  CHECK(switching_function(Switching::Sat, 0.03, 0.1) == Approx(0.3));
  CHECK(switching_function(Switching::Sat, -0.3, 0.1) == -1.0);
  CHECK(switching_function(Switching::Sat, 5.0, 0.1) == 1.0);
  CHECK(switching_function(Switching::Tanh, 0.05, 0.1) == Approx(std::tanh(0.5)));
  CHECK(switching_function(Switching::Tanh, -0.05, 0.1) == Approx(-0.46211715726));
  // Inside the layer sat differs from sign: the boundary layer is real.
  CHECK(switching_function(Switching::Sat, 0.03, 0.1) != switching_function(Switching::Sign, 0.03, 0.1));
  SwitchingConfig sw;
  sw.kind = Switching::Sign;
  sw.K = Vec3<double>(1.0, 2.0, 3.0);
  const Vec3<double> k = switching_term(sw, Vec3<double>(0.5, -0.5, 0.0));
  CHECK(k == Vec3<double>(1.0, -2.0, 0.0));
}

TEST_CASE("sliding surface s = ė + λe") {
  const State x;
  const ControlOutput<double> out =
      compute_control(smc_config(Law::Derived, Switching::Sign), nominal_model(ControllerConfig{}), x.q, x.qd, x.ref);
  CHECK(out.e[0] == Approx(0.3));
  CHECK(out.ed[2] == Approx(-0.5));
  CHECK(out.s[0] == Approx(2.1));
  CHECK(out.s[1] == Approx(-1.3));
  CHECK(out.s[2] == Approx(1.1));
  CHECK(out.lambda == Vec3<double>(8.0, 8.0, 8.0));
}

TEST_CASE("printed law eq. (3) verbatim: values for each switching function") {
  // τ_i = M_i (q̈_d,i − λ ė_i) + h_i + G_i + K_i sw(s_i); M(q̈_d − λė) =
  // (6.93379575·3.4, 36.367405·(−4.4), 23.735183·4.5)
  const State x;
  const auto nominal = nominal_model(ControllerConfig{});
  // sign: + K∘(1, −1, 1) = (30, −60, 40)
  check_tau(compute_control(smc_config(Law::Printed, Switching::Sign), nominal, x.q, x.qd, x.ref).tau, 55.47372019,
            136.383987, 144.90950886);
  // sat: + K∘(0.42, −0.26, 1) = (12.6, −15.6, 40)
  check_tau(compute_control(smc_config(Law::Printed, Switching::Sat), nominal, x.q, x.qd, x.ref).tau, 38.07372019,
            180.783987, 144.90950886);
  // tanh: + K∘(tanh 0.42, tanh −0.26, tanh 2.2)
  check_tau(compute_control(smc_config(Law::Printed, Switching::Tanh), nominal, x.q, x.qd, x.ref).tau, 37.3816331502,
            181.126255042, 143.939234061);
}

TEST_CASE("derived law: values for each switching function") {
  // τ_i = M_i (q̈_d,i + λ ė_i) + h_i + G_i + K_i sw(s_i); q̈_d + λė = (−1.4, 0.4, −3.5)
  const State x;
  const auto nominal = nominal_model(ControllerConfig{});
  check_tau(compute_control(smc_config(Law::Derived, Switching::Sign), nominal, x.q, x.qd, x.ref).tau, 22.19150059,
            310.947531, -44.97195514);
  check_tau(compute_control(smc_config(Law::Derived, Switching::Sat), nominal, x.q, x.qd, x.ref).tau, 4.79150059,
            355.347531, -44.97195514);
  check_tau(compute_control(smc_config(Law::Derived, Switching::Tanh), nominal, x.q, x.qd, x.ref).tau, 4.09941355015,
            355.689799042, -45.9422299387);
}

TEST_CASE("derived minus printed is exactly 2 M λ ė, and nonzero where λė ≠ 0") {
  const State x;
  for (auto variant : {model::Variant::Lagrangian, model::Variant::Printed}) {
    ControllerConfig c;  // AFSMC: λ from the fuzzy tuner
    c.nominal_variant = variant;
    const auto nominal = nominal_model(c);
    c.law = Law::Printed;
    const auto printed = compute_control(c, nominal, x.q, x.qd, x.ref);
    c.law = Law::Derived;
    const auto derived = compute_control(c, nominal, x.q, x.qd, x.ref);
    const Vec3<double> expected = 2.0 * nominal.M(x.q) * derived.lambda.cwiseProduct(derived.ed);
    INFO("nominal " << model::to_string(variant));
    for (int i = 0; i < 3; ++i) CHECK(derived.tau[i] - printed.tau[i] == Approx(expected[i]).epsilon(1e-12));
    CHECK(expected.norm() > 1.0);
  }
  // With ė = 0 the two laws coincide.
  State still;
  still.ref.qd = still.qd;
  const auto nominal = nominal_model(ControllerConfig{});
  const auto p = compute_control(smc_config(Law::Printed, Switching::Tanh), nominal, still.q, still.qd, still.ref);
  const auto d = compute_control(smc_config(Law::Derived, Switching::Tanh), nominal, still.q, still.qd, still.ref);
  CHECK((p.tau - d.tau).norm() == 0.0);
}

TEST_CASE("AFSMC uses the fuzzy lambda at (e, ė) in the law") {
  const State x;
  ControllerConfig c;
  c.switching.kind = Switching::Sign;
  const auto out = compute_control(c, nominal_model(c), x.q, x.qd, x.ref);
  // Joint 0: e = 0.3, ė = −0.3 gives λ = 7.64 (test_control_fuzzy_tuner); s_0 = −0.3 + 7.64·0.3 = 1.992 > 0.
  CHECK(out.lambda[0] == Approx(7.64));
  CHECK(out.s[0] == Approx(1.992));
  // τ_0 = 6.93379575·(1 + 7.64·(−0.3)) + 1.89881464 + 30.
  CHECK(out.tau[0] == Approx(6.93379575 * (1.0 - 2.292) + 1.89881464 + 30.0).epsilon(1e-10));
  // The SMC ignores the fuzzy configuration.
  ControllerConfig smc = c;
  smc.kind = ControllerKind::Smc;
  const auto a = compute_control(smc, nominal_model(smc), x.q, x.qd, x.ref);
  smc.fuzzy.output = {1.0, 2.0, 3.0, 4.0, 5.0};
  const auto b = compute_control(smc, nominal_model(smc), x.q, x.qd, x.ref);
  CHECK((a.tau - b.tau).norm() == 0.0);
  c.fuzzy.output = {1.0, 2.0, 3.0, 4.0, 5.0};
  CHECK((compute_control(c, nominal_model(c), x.q, x.qd, x.ref).tau - out.tau).norm() > 1.0);
}

TEST_CASE("computed-torque PD: values, and s reported with λ = kp/kd") {
  const State x;
  ControllerConfig c;
  c.kind = ControllerKind::Ctc;  // kp = 100, kd = 20
  const auto out = compute_control(c, nominal_model(c), x.q, x.qd, x.ref);
  // τ = M(q̈_d + 20ė + 100e) + h + G; q̈_d + 20ė + 100e = (25, −16, 10.5)
  check_tau(out.tau, 175.24370839, -225.477911, 247.32060686);
  CHECK(out.lambda == Vec3<double>(5.0, 5.0, 5.0));
  CHECK(out.s[0] == Approx(-0.3 + 5.0 * 0.3));
  // No switching term: K does not matter.
  c.switching.K = Vec3<double>(1e3, 1e3, 1e3);
  CHECK((compute_control(c, nominal_model(c), x.q, x.qd, x.ref).tau - out.tau).norm() == 0.0);
}

TEST_CASE("the controller evaluates its nominal model, not some other") {
  const State x;
  ControllerConfig c = smc_config(Law::Derived, Switching::Sign);
  const auto nominal = nominal_model(c);
  CHECK(nominal.variant() == c.nominal_variant);
  CHECK(nominal.parameters().m3 == c.nominal.m3);
  const auto base = compute_control(c, nominal, x.q, x.qd, x.ref);
  c.nominal.m3 *= 1.5;  // a nominal model that believes the arm is heavier
  const auto heavier = compute_control(c, nominal_model(c), x.q, x.qd, x.ref);
  // Joint 1: τ_1 = (m2 + m3)(q̈_d + λė)_1 + (m2 + m3) g − 60, so the change is 0.5 m3 (0.4 + 9.8).
  CHECK(heavier.tau[1] - base.tau[1] == Approx(0.5 * 23.735183 * (0.4 + 9.8)).epsilon(1e-10));
  // The printed nominal gives a different torque at the same state.
  c.nominal = model::Parameters<double>{};
  c.nominal_variant = model::Variant::Printed;
  const auto printed_nominal = compute_control(c, nominal_model(c), x.q, x.qd, x.ref);
  const auto pm = nominal_model(c);
  const Vec3<double> v = x.ref.qdd + 8.0 * (x.ref.qd - x.qd);
  const Vec3<double> expected = pm.M(x.q) * v + pm.h(x.q, x.qd) + pm.G(x.q) + Vec3<double>(30.0, -60.0, 40.0);
  for (int i = 0; i < 3; ++i) CHECK(printed_nominal.tau[i] == Approx(expected[i]).epsilon(1e-12));
  CHECK((printed_nominal.tau - base.tau).norm() > 1.0);
}

TEST_CASE("friction of the nominal model enters the law") {
  const State x;
  ControllerConfig c = smc_config(Law::Derived, Switching::Sign);
  const auto base = compute_control(c, nominal_model(c), x.q, x.qd, x.ref);
  c.nominal.viscous = Vec3<double>(2.0, 3.0, 4.0);
  const auto viscous = compute_control(c, nominal_model(c), x.q, x.qd, x.ref);
  for (int i = 0; i < 3; ++i) CHECK(viscous.tau[i] - base.tau[i] == Approx(c.nominal.viscous[i] * x.qd[i]));
}

TEST_CASE("the law on AutoDiff: gradient in q and q̇ matches finite differences") {
  const State x;
  for (auto kind : {ControllerKind::Afsmc, ControllerKind::Smc, ControllerKind::Ctc}) {
    for (auto law : {Law::Printed, Law::Derived}) {
      ControllerConfig c;
      c.kind = kind;
      c.law = law;
      c.switching.kind = Switching::Tanh;
      c.switching.phi = Vec3<double>(5.0, 5.0, 5.0);
      c.fuzzy.membership = Membership::Gaussian;
      const auto nd = nominal_model(c);
      const auto na = nd.cast<AutoDiff>();
      Vec3<AutoDiff> qa, qda;
      Reference<AutoDiff> ra;
      for (int i = 0; i < 3; ++i) {
        qa[i] = make_variable(x.q[i], i);
        qda[i] = make_variable(x.qd[i], 3 + i);
        ra.q[i] = AutoDiff(x.ref.q[i]);
        ra.qd[i] = AutoDiff(x.ref.qd[i]);
        ra.qdd[i] = AutoDiff(x.ref.qdd[i]);
      }
      const auto out = compute_control(c, na, qa, qda, ra);
      for (int k = 0; k < 6; ++k) {
        const double h = 1e-6;
        Vec3<double> qp = x.q, qm = x.q, qdp = x.qd, qdm = x.qd;
        if (k < 3) {
          qp[k] += h;
          qm[k] -= h;
        } else {
          qdp[k - 3] += h;
          qdm[k - 3] -= h;
        }
        const Vec3<double> fd =
            (compute_control(c, nd, qp, qdp, x.ref).tau - compute_control(c, nd, qm, qdm, x.ref).tau) / (2 * h);
        for (int i = 0; i < 3; ++i) {
          INFO(to_string(kind) << " " << to_string(law) << " dtau" << i << "/dx" << k);
          CHECK(out.tau[i].derivatives()[k] == Approx(fd[i]).epsilon(1e-6).margin(1e-5));
        }
      }
    }
  }
}

TEST_CASE("the law on Dual<double>: value equals the double law, derivative equals the directional one") {
  const State x;
  ControllerConfig c;
  c.switching.kind = Switching::Tanh;
  c.switching.phi = Vec3<double>(5.0, 5.0, 5.0);
  const auto nd = nominal_model(c);
  const Vec3<double> dir(0.3, -0.7, 0.2);
  const Vec3<Dual<double>> qdual = make_dual(x.q, dir);
  const Vec3<Dual<double>> qddual = make_dual(x.qd, Vec3<double>(0.0, 0.0, 0.0));
  Reference<Dual<double>> rd;
  rd.q = make_dual(x.ref.q, Vec3<double>(0.0, 0.0, 0.0));
  rd.qd = make_dual(x.ref.qd, Vec3<double>(0.0, 0.0, 0.0));
  rd.qdd = make_dual(x.ref.qdd, Vec3<double>(0.0, 0.0, 0.0));
  const auto out = compute_control(c, nd.cast<Dual<double>>(), qdual, qddual, rd);
  const auto ref = compute_control(c, nd, x.q, x.qd, x.ref);
  const double h = 1e-6;
  const Vec3<double> fd = (compute_control(c, nd, Vec3<double>(x.q + h * dir), x.qd, x.ref).tau -
                           compute_control(c, nd, Vec3<double>(x.q - h * dir), x.qd, x.ref).tau) /
                          (2 * h);
  for (int i = 0; i < 3; ++i) {
    CHECK(out.tau[i].v == Approx(ref.tau[i]).epsilon(1e-14));
    CHECK(out.tau[i].d == Approx(fd[i]).epsilon(1e-6).margin(1e-6));
  }
}
