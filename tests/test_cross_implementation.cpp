// One dynamics, one law, one V across the layers (as Pinocchio tests rnea against crba·a + nle): the
// simulator's right-hand side is Model::forward_dynamics, the proofs' closed loop applies the torque and
// the V̇ the simulator produces along a run, and every layer gives the controller its NOMINAL model and the
// motion to the PLANT. Each comparison is also run with plant and nominal swapped, and must then fail.
#include <catch2/catch.hpp>

#include <cmath>

#include "common/rng.hpp"
#include "control/compute_control.hpp"
#include "control/trajectory.hpp"
#include "proofs/closed_loop.hpp"
#include "properties/law_properties.hpp"
#include "properties/loop_properties.hpp"
#include "properties/suite_config.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/plant_ode.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"

using namespace afsmc;

namespace {

// The default study with a nominal model 20-30 % off the plant and smooth switching (continuous mode).
study::Study mismatched_study() {
  study::Study s = study::default_study();
  s.controller.switching.kind = control::Switching::Tanh;
  s.controller.nominal.m2 *= 1.25;
  s.controller.nominal.m3 *= 0.7;
  s.controller.nominal.Iz *= 1.3;
  return s;
}

// The same study with the plant's and the nominal model's parameters exchanged.
study::Study swapped(study::Study s) {
  std::swap(s.plant.params, s.controller.nominal);
  return s;
}

double rel_diff(const Vec3<double>& a, const Vec3<double>& b) { return (a - b).norm() / std::max(1.0, b.norm()); }

Vec3<double> draw(Rng& rng, double lo, double hi) {
  return {rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi)};
}

}  // namespace

TEST_CASE(
    "the simulator's right-hand side is Model::forward_dynamics, and its Jacobian that of the same acceleration") {
  const study::Study s = mismatched_study();
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  sim::ClosedLoopSystem loop(plant);
  loop.integrator.mode = sim::Mode::SampledData;
  const Vec3<double> f_ext(0.3, -1.0, 0.2);
  loop.disturbance = [f_ext](double, const Vec3<double>&, const Vec3<double>&) { return f_ext; };
  sim::PlantOde ode(loop);
  Rng rng(5);
  for (int k = 0; k < 200; ++k) {
    const Vec3<double> q(rng.uniform(-3, 3), rng.uniform(0, 2), rng.uniform(0, 3.5)), qd = draw(rng, -3, 3);
    ode.held_tau = draw(rng, -100, 100);
    const double y[6] = {q[0], q[1], q[2], qd[0], qd[1], qd[2]};
    double ydot[6];
    REQUIRE(ode.rhs(0.0, y, ydot) == 0);
    const model::Acceleration<double> a = plant.forward_dynamics(q, qd, ode.held_tau, f_ext);
    REQUIRE(a.ok());
    for (int i = 0; i < 3; ++i) {
      CHECK(ydot[i] == qd[i]);
      CHECK(ydot[3 + i] == a.qdd[i]);  // the same code: equal to the bit
    }
    // The AutoDiff Jacobian against central differences of the right-hand side.
    double jac[36];
    REQUIRE(ode.jacobian(0.0, y, jac) == 0);
    for (int j = 0; j < 6; ++j) {
      double yp[6], ym[6], fp[6], fm[6];
      std::copy(y, y + 6, yp);
      std::copy(y, y + 6, ym);
      const double h = 1e-6 * std::max(1.0, std::abs(y[j]));
      yp[j] += h;
      ym[j] -= h;
      REQUIRE(ode.rhs(0.0, yp, fp) == 0);
      REQUIRE(ode.rhs(0.0, ym, fm) == 0);
      for (int i = 0; i < 6; ++i) CHECK(jac[i + 6 * j] == Approx((fp[i] - fm[i]) / (2 * h)).margin(1e-5).epsilon(1e-5));
    }
  }
  // Where the model refuses M, so does the simulator (the same singularity test).
  model::Parameters<double> degenerate = s.plant.params;
  degenerate.Iz = 0.0;  // M11 = Iz + m3 q3² = 0 at q3 = 0
  sim::ClosedLoopSystem singular_loop(model::Model<double>(model::Variant::Lagrangian, degenerate));
  sim::PlantOde singular_ode(singular_loop);
  const double y0[6] = {0.1, 1.0, 0.0, 0.0, 0.0, 0.0};
  double ydot0[6];
  CHECK(singular_ode.rhs(0.0, y0, ydot0) != 0);
  CHECK(singular_ode.last_refusal().status == sim::RunStatus::MassMatrixSingular);
  CHECK(singular_loop.plant.forward_dynamics(Vec3<double>(0.1, 1.0, 0.0), Vec3<double>::Zero(), Vec3<double>::Zero())
            .mass.status == model::MassStatus::Singular);
}

TEST_CASE("the proofs' closed loop applies the simulator's torque and its V-dot along a run, nominal != plant") {
  const study::Study s = mismatched_study();
  const sim::Scenario& sc = s.scenarios.at(1);  // the uncertain trajectory: q̈_d ≠ 0, a disturbance
  sim::IntegratorConfig integ = s.integrator;
  integ.mode = sim::Mode::Continuous;
  integ.rtol = 1e-11;
  integ.atol = 1e-13;
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  sim::Scenario short_run = sc;
  short_run.duration = 0.4;
  const sim::SimulationResult run = sim::run_scenario(plant, s.controller, short_run, integ);
  REQUIRE(run.ok());
  REQUIRE(run.series.size() > 100);
  const control::Trajectory reference(sc.trajectory);

  // The proofs' view of a sample: the plant, the controller (its nominal), x from the simulated state.
  auto proof_system = [&](const study::Study& st) {
    return proofs::ProofSystem{model::Model<double>(st.plant.variant, st.plant.params), st.controller, st.region,
                               st.proof};
  };
  auto point_of = [&](const sim::Sample& smp) {
    proofs::RegionPoint<double> x;
    x.q = smp.q;
    x.qd = smp.qd;
    x.e = smp.q_des - smp.q;
    x.ed = smp.qd_des - smp.qd;
    x.qdd_des = reference.at(smp.t).qdd;
    x.fext = smp.f_ext;
    x.dev.fill(0.0);
    return x;
  };
  const proofs::ProofSystem same = proof_system(s), swap = proof_system(swapped(s));
  double worst_tau = 0.0, worst_vdot = 0.0, swapped_tau = 0.0, swapped_vdot = 0.0;
  const double h = run.series[1].t - run.series[0].t;
  for (std::size_t k = 1; k + 1 < run.series.size(); k += 7) {
    const sim::Sample& smp = run.series[k];
    const double vdot_sim = (run.series[k + 1].V - run.series[k - 1].V) / (2 * h);  // central difference
    const proofs::ClosedLoopPoint<double> c = proofs::closed_loop(same, point_of(smp));
    const proofs::ClosedLoopPoint<double> w = proofs::closed_loop(swap, point_of(smp));
    REQUIRE((c.ok && w.ok));
    const double scale = std::max(1.0, std::abs(vdot_sim));
    worst_tau = std::max(worst_tau, rel_diff(c.u.tau, smp.tau));
    worst_vdot = std::max(worst_vdot, std::abs(c.Vdot - vdot_sim) / scale);
    CHECK(c.V == Approx(smp.V).epsilon(1e-9).margin(1e-15));
    swapped_tau = std::max(swapped_tau, rel_diff(w.u.tau, smp.tau));
    swapped_vdot = std::max(swapped_vdot, std::abs(w.Vdot - vdot_sim) / scale);
  }
  // Torque: the same law on the same nominal, up to the rounding of q_d = q + e. V̇: dual numbers against a
  // central difference over 2 ms of a run integrated to 1e-11 (its truncation error bounds the tolerance).
  CHECK(worst_tau < 1e-12);
  CHECK(worst_vdot < 1e-3);
  // Swapped (law on the plant, motion of the nominal): far outside both tolerances.
  CHECK(swapped_tau > 1e-3);
  CHECK(swapped_vdot > 1e-2);
}

TEST_CASE("proofs: the torque is the law on the nominal model, the acceleration the (deviated) plant's") {
  const study::Study s = mismatched_study();
  const proofs::ProofSystem sys{model::Model<double>(s.plant.variant, s.plant.params), s.controller, s.region, s.proof};
  const model::Model<double> nominal = control::nominal_model(s.controller);
  Rng rng(9);
  for (int k = 0; k < 50; ++k) {
    proofs::RegionPoint<double> x;
    x.q = Vec3<double>(rng.uniform(-1, 1), rng.uniform(0.2, 1.5), rng.uniform(0.2, 3));
    x.qd = draw(rng, -0.5, 0.5);
    x.e = draw(rng, -0.02, 0.02);
    x.ed = draw(rng, -0.1, 0.1);
    x.qdd_des = draw(rng, -1, 1);
    x.fext = draw(rng, -2, 2);
    for (double& d : x.dev) d = rng.uniform(-0.2, 0.2);
    const proofs::ClosedLoopPoint<double> c = proofs::closed_loop(sys, x);
    REQUIRE(c.ok);
    const control::Reference<double> ref = proofs::reference_at(x);
    const Vec3<double> tau_nominal = control::compute_control(s.controller, nominal, x.q, x.qd, ref).tau;
    const model::Model<double> plant = proofs::deviated_plant(sys.plant, x.dev);
    const Vec3<double> tau_plant = control::compute_control(s.controller, plant, x.q, x.qd, ref).tau;
    CHECK(c.u.tau == tau_nominal);
    CHECK(rel_diff(tau_plant, tau_nominal) > 1e-3);  // the swap would be seen
    const Vec3<double> qdd_plant = plant.forward_dynamics(x.q, x.qd, c.u.tau, x.fext).qdd;
    const Vec3<double> qdd_nominal = nominal.forward_dynamics(x.q, x.qd, c.u.tau, x.fext).qdd;
    CHECK(c.qdd == qdd_plant);
    CHECK(rel_diff(qdd_nominal, qdd_plant) > 1e-3);
  }
}

TEST_CASE("simulation: the torque held over a sample is the law on the nominal, the motion the plant's") {
  const study::Study s = mismatched_study();
  sim::Scenario sc = s.scenarios.at(0);
  sc.duration = 0.01;
  sim::IntegratorConfig integ = s.integrator;
  integ.method = sim::Method::Rk4;
  integ.rk4_substeps = 4;
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  const model::Model<double> nominal = control::nominal_model(s.controller);
  const sim::SimulationResult run = sim::run_scenario(plant, s.controller, sc, integ);
  REQUIRE(run.ok());
  REQUIRE(run.series.size() >= 3);
  const control::Trajectory reference(sc.trajectory);
  // One RK4 step of q̈ = model.forward_dynamics(q, q̇, τ_held) over Ts / substeps, repeated.
  auto advance = [&](const model::Model<double>& m, const sim::Sample& from, double ts) {
    Vec3<double> q = from.q, qd = from.qd;
    const double h = ts / integ.rk4_substeps;
    for (int n = 0; n < integ.rk4_substeps; ++n) {
      auto f = [&](const Vec3<double>& a, const Vec3<double>& b) { return m.forward_dynamics(a, b, from.tau).qdd; };
      const Vec3<double> k1v = qd, k1a = f(q, qd);
      const Vec3<double> k2v = qd + 0.5 * h * k1a, k2a = f(q + 0.5 * h * k1v, k2v);
      const Vec3<double> k3v = qd + 0.5 * h * k2a, k3a = f(q + 0.5 * h * k2v, k3v);
      const Vec3<double> k4v = qd + h * k3a, k4a = f(q + h * k3v, k4v);
      q += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      qd += h / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
    }
    return std::make_pair(q, qd);
  };
  for (std::size_t k = 0; k + 1 < run.series.size(); ++k) {
    const sim::Sample& smp = run.series[k];
    const control::Reference<double> ref = reference.at(smp.t);
    CHECK(smp.tau == control::compute_control(s.controller, nominal, smp.q, smp.qd, ref).tau);
    CHECK(rel_diff(control::compute_control(s.controller, plant, smp.q, smp.qd, ref).tau, smp.tau) > 1e-3);
    const double ts = run.series[k + 1].t - smp.t;
    const auto [q_plant, qd_plant] = advance(plant, smp, ts);
    const auto [q_nominal, qd_nominal] = advance(nominal, smp, ts);
    CHECK(rel_diff(qd_plant, run.series[k + 1].qd) < 1e-12);
    CHECK(rel_diff(q_plant, run.series[k + 1].q) < 1e-12);
    CHECK(rel_diff(qd_nominal, run.series[k + 1].qd) > 1e-6);  // a nominal-driven motion would be seen
  }
}

TEST_CASE("properties: the suite's laws and loops give the controller its nominal model, the plant the motion") {
  const study::Study s = mismatched_study();
  const properties::SuiteConfig c = properties::suite_config(s);
  // The law layer: with the configured nominal the proof system keeps it; exact_nominal gives the plant.
  const proofs::ProofSystem configured = properties::proof_system(c, false), exact = properties::proof_system(c, true);
  CHECK(configured.controller.nominal == s.controller.nominal);
  CHECK(exact.controller.nominal == s.plant.params);
  CHECK(configured.plant.parameters() == s.plant.params);
  // The loop layer: the loop of a case simulates the deviated plant under the controller's own nominal.
  properties::LoopCase x;
  x.dev.delta = {0.1, -0.1, 0.05, 0.2};
  const sim::ClosedLoopSystem loop = properties::loop_of(c, s.controller, x, 0.05);
  CHECK(loop.plant.parameters() == model::deviate(s.plant.params, x.dev.delta));
  const Vec3<double> q(0.2, 1.0, 1.5), qd(0.1, -0.1, 0.05);
  const control::Reference<double> ref = loop.reference(0.0);
  const Vec3<double> tau = loop.controller(0.0, q, qd, ref).tau;
  CHECK(tau == control::compute_control(s.controller, control::nominal_model(s.controller), q, qd, ref).tau);
  CHECK(rel_diff(control::compute_control(s.controller, loop.plant, q, qd, ref).tau, tau) > 1e-3);
}
