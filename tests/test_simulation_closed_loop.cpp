// The closed-loop simulator: CVODE against a fine RK4 reference, the zero-order hold, energy
// conservation of the free lagrangian plant, and the failure statuses (printed plant's indefinite M,
// divergence, continuous mode with sign switching), each shown to distinguish the case it names.
#include <catch2/catch.hpp>

#include <cmath>

#include "common/errors.hpp"
#include "common/rng.hpp"
#include "control/compute_control.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/metrics.hpp"
#include "simulation/run_scenario.hpp"
#include "test_simulation_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::sim;

namespace {

model::Model<double> lagrangian(model::Parameters<double> p = {}) { return {model::Variant::Lagrangian, p}; }

control::Reference<double> hold(const Vec3<double>& q) {
  control::Reference<double> r;
  r.q = q;
  return r;
}

// A controller that applies τ = G(q) + extra(t, q, q̇) of the given plant and reports e, s as zero.
ControllerFn feedforward(const model::Model<double>& m,
                         std::function<Vec3<double>(double, const Vec3<double>&, const Vec3<double>&)> extra) {
  return [m, extra](double t, const Vec3<double>& q, const Vec3<double>& qd, const control::Reference<double>& ref) {
    control::ControlOutput<double> out;
    out.tau = m.G(q) + extra(t, q, qd);
    out.e = ref.q - q;
    out.ed = ref.qd - qd;
    out.lambda = Vec3<double>::Constant(1.0);
    out.s = out.ed + out.e;
    return out;
  };
}

double max_state_difference(const SimulationResult& a, const SimulationResult& b) {
  REQUIRE(a.series.size() == b.series.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < a.series.size(); ++k) {
    worst = std::max(worst, (a.series[k].q - b.series[k].q).cwiseAbs().maxCoeff());
    worst = std::max(worst, (a.series[k].qd - b.series[k].qd).cwiseAbs().maxCoeff());
  }
  return worst;
}

bool all_finite(const SimulationResult& r) {
  for (const Sample& s : r.series) {
    if (!s.q.allFinite() || !s.qd.allFinite() || !s.tau.allFinite() || !s.s.allFinite() || !std::isfinite(s.V))
      return false;
  }
  return true;
}

Scenario constant_scenario(double duration) {
  Scenario s;
  s.duration = duration;
  return s;
}

}  // namespace

TEST_CASE("closed loop: CVODE agrees with RK4 at h = 1e-5, with an error proportional to rtol", "[sim][closed_loop]") {
  const control::ControllerConfig cc;  // default AFSMC, derived law, sat switching
  ClosedLoopSystem loop = make_closed_loop(lagrangian(), cc, constant_scenario(1.0), IntegratorConfig{});
  loop.integrator.method = Method::Rk4;
  loop.integrator.rk4_substeps = 100;  // h = 1e-5, converged: RK4 at 1e-4 and 2.5e-6 agree with it to 2e-13
  const SimulationResult rk = simulate_closed_loop(loop);
  REQUIRE(rk.ok());
  loop.integrator.method = Method::Cvode;
  const SimulationResult cv_default = simulate_closed_loop(loop);  // rtol 1e-8, atol 1e-10
  loop.integrator.rtol = 1e-10;
  loop.integrator.atol = 1e-12;
  const SimulationResult cv_tight = simulate_closed_loop(loop);
  REQUIRE(cv_default.ok());
  REQUIRE(cv_tight.ok());
  const double d_default = max_state_difference(cv_default, rk), d_tight = max_state_difference(cv_tight, rk);
  WARN("closed loop, 1 s, default AFSMC at 1 kHz: max |CVODE − RK4(1e-5)| over q, q̇ at the samples = "
       << d_default << " (rtol 1e-8), " << d_tight << " (rtol 1e-10)");
  CHECK(d_default < 1e-4);
  CHECK(d_tight < 1e-6);
  CHECK(d_default / d_tight > 20.0);  // the error is the integrator's: it follows the tolerance
  // The same comparison sees a 0.1 % change of one plant mass: it can fail.
  model::Parameters<double> p;
  p.m3 *= 1.001;
  ClosedLoopSystem other = make_closed_loop(lagrangian(p), cc, constant_scenario(1.0), IntegratorConfig{});
  CHECK(max_state_difference(cv_default, simulate_closed_loop(other)) > 1e-4);  // the default bound above
}

TEST_CASE("sampled-data holds the torque between samples (ZOH), continuous mode does not", "[sim][closed_loop]") {
  // τ = G + [0, c·t, 0]: joint 2 feels q̈2 = c t_k / m under ZOH, c t / m continuously (m = m2 + m3).
  const model::Model<double> plant = lagrangian();
  const double c = 5.0, m = plant.parameters().m2 + plant.parameters().m3, ts = 0.01;
  ClosedLoopSystem loop(plant);
  loop.controller =
      feedforward(plant, [c](double t, const Vec3<double>&, const Vec3<double>&) { return Vec3<double>(0, c * t, 0); });
  loop.reference = [](double) { return hold(Vec3<double>::Zero()); };
  loop.duration = 1.0;
  loop.integrator.sample_time = ts;
  loop.integrator.rtol = 1e-11;
  loop.integrator.atol = 1e-13;
  const SimulationResult zoh = simulate_closed_loop(loop);
  REQUIRE(zoh.ok());
  // Exact ZOH solution at t_n = n·ts: v_n = Σ_{k<n} a_k ts, x_n = Σ_{k<n} (v_k ts + ½ a_k ts²), a_k = c k ts / m.
  double v = 0.0, x = 0.0, worst_zoh = 0.0, worst_cont = 0.0;
  for (std::size_t n = 0; n < zoh.series.size(); ++n) {
    const double t = static_cast<double>(n) * ts;
    worst_zoh = std::max(worst_zoh, std::abs(zoh.series[n].q[1] - x));
    worst_cont = std::max(worst_cont, std::abs(zoh.series[n].q[1] - c * t * t * t / (6.0 * m)));
    const double a = c * t / m;
    x += v * ts + 0.5 * a * ts * ts;
    v += a * ts;
  }
  CHECK(worst_zoh < 1e-9);
  CHECK(worst_cont > 1e-5);  // the held torque is visibly not the continuous ramp
  loop.integrator.mode = Mode::Continuous;
  const SimulationResult cont = simulate_closed_loop(loop);
  REQUIRE(cont.ok());
  CHECK_FALSE(cont.torque_held);
  CHECK(std::abs(cont.series.back().q[1] - c / (6.0 * m)) < 1e-9);
}

TEST_CASE("uncontrolled frictionless lagrangian plant conserves energy and angular momentum", "[sim][energy]") {
  const model::Model<double> plant = lagrangian();
  auto energy_drift = [&](const model::Model<double>& p, bool float_on_g, Mode mode, double* momentum_drift) {
    ClosedLoopSystem loop(p);
    // τ = 0: it falls, T + U is conserved. τ = G: it floats, T alone is (U changes as q2 drifts).
    loop.controller =
        float_on_g
            ? feedforward(p, [](double, const Vec3<double>&, const Vec3<double>&) { return Vec3<double>::Zero(); })
            : feedforward(p,
                          [&p](double, const Vec3<double>& q, const Vec3<double>&) { return Vec3<double>(-p.G(q)); });
    loop.reference = [](double) { return hold(Vec3<double>::Zero()); };
    loop.q0 = Vec3<double>(0.0, 0.5, 0.4);
    loop.qd0 = Vec3<double>(1.5, 0.2, 0.3);  // spinning while the arm slides out
    loop.duration = 3.0;
    loop.integrator.mode = mode;
    loop.integrator.sample_time = 0.01;
    loop.integrator.rtol = 1e-10;
    loop.integrator.atol = 1e-12;
    const SimulationResult r = simulate_closed_loop(loop);
    REQUIRE(r.ok());
    auto U = [&](const Sample& s) { return float_on_g ? 0.0 : p.potential_energy(s.q); };
    auto E = [&](const Sample& s) { return p.kinetic_energy(s.q, s.qd) + U(s); };
    auto L = [&](const Sample& s) { return p.M(s.q)(0, 0) * s.qd[0]; };  // p_θ = (Iz + m3 r²) θ̇1
    const double e0 = E(r.series.front()), l0 = L(r.series.front());
    // Drift relative to the energy exchanged: T and U grow to ~1.5e4 J while falling 40 m.
    double scale = 0.0, worst = 0.0, worst_l = 0.0;
    for (const Sample& s : r.series) scale = std::max(scale, p.kinetic_energy(s.q, s.qd) + std::abs(U(s)));
    for (const Sample& s : r.series) {
      worst = std::max(worst, std::abs(E(s) - e0) / scale);
      worst_l = std::max(worst_l, std::abs(L(s) - l0) / std::abs(l0));
    }
    if (momentum_drift != nullptr) *momentum_drift = worst_l;
    return worst;
  };
  double dl = 0.0;
  const double falling = energy_drift(plant, false, Mode::SampledData, &dl);
  WARN("free fall, 3 s, rtol 1e-10, restarts every 10 ms: drift of T + U relative to max(T + |U|) = "
       << falling << ", relative drift of p_θ = " << dl);
  CHECK(falling < 1e-7);
  CHECK(dl < 1e-6);
  const double floating = energy_drift(plant, true, Mode::Continuous, &dl);
  WARN("floating (τ = G), 3 s, continuous mode: relative drift of T = " << floating << ", of p_θ = " << dl);
  CHECK(floating < 1e-7);
  CHECK(dl < 1e-7);
  // With viscous friction the same check fails, as it must.
  model::Parameters<double> lossy;
  lossy.viscous = Vec3<double>(0.5, 0.5, 0.5);
  CHECK(energy_drift(lagrangian(lossy), false, Mode::SampledData, nullptr) > 1e-3);
}

TEST_CASE("the paper-printed configuration ends with an indefinite plant M, not garbage", "[sim][printed]") {
  const control::ControllerConfig cc = test::printed_controller();
  const model::Model<double> printed = test::printed_plant();
  const SimulationResult r = run_scenario(printed, cc, constant_scenario(5.0), IntegratorConfig{});
  INFO(r.message);
  CHECK(r.status == RunStatus::MassMatrixIndefinite);
  CHECK(r.message.find("mass_matrix_indefinite at t = ") == 0);
  CHECK(r.end_time < 5.0);
  CHECK(r.flag_name == "CV_ROOT_RETURN");
  CHECK_FALSE(r.series.empty());
  CHECK(r.end_time > r.series.back().t);  // located inside the last sample interval
  CHECK(std::abs(model::check_mass_matrix(printed.M(r.end_q)).min_eig_sym) < 1e-6);  // on the boundary
  CHECK(r.series.back().t <= r.end_time);
  CHECK(all_finite(r));
  // Every kept sample is a state where the printed M is still positive definite.
  for (const Sample& s : r.series) CHECK(model::check_mass_matrix(printed.M(s.q)).status == model::MassStatus::Ok);
  const Metrics m = compute_metrics(r, boundary_layer(cc));
  CHECK_FALSE(m.complete);
  // The same controller on the lagrangian plant runs to the end: the status tells the two apart.
  CHECK(run_scenario(lagrangian(), cc, constant_scenario(0.5), IntegratorConfig{}).status == RunStatus::Ok);
}

// The same run on RK4 (the study's integrator; its closed loop calls PlantOde directly, rk4.hpp's PlantSystem):
// the root is located inside the last sample interval, not left to the next sample's check.
TEST_CASE("the paper-printed configuration on RK4 ends at the located definiteness root", "[sim][printed]") {
  const control::ControllerConfig cc = test::printed_controller();
  const model::Model<double> printed = test::printed_plant();
  IntegratorConfig rk4;
  rk4.method = Method::Rk4;
  const SimulationResult r = run_scenario(printed, cc, constant_scenario(5.0), rk4);
  INFO(r.message);
  CHECK(r.status == RunStatus::MassMatrixIndefinite);
  CHECK(r.flag_name == "RK4_ROOT");
  REQUIRE_FALSE(r.series.empty());
  CHECK(r.end_time > r.series.back().t);
  CHECK(r.end_time < r.series.back().t + rk4.sample_time);
  CHECK(std::abs(model::check_mass_matrix(printed.M(r.end_q)).min_eig_sym) < 1e-6);  // on the boundary
  for (const Sample& s : r.series) CHECK(model::check_mass_matrix(printed.M(s.q)).status == model::MassStatus::Ok);
}

TEST_CASE("the definiteness margin has the sign of λ_min((M + Mᵀ)/2) on the printed M", "[sim][printed]") {
  const model::Model<double> printed(model::Variant::Printed, model::Parameters<double>{});
  Rng rng(3);
  int positive = 0, negative = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3<double> q(rng.uniform(-3.2, 3.2), rng.uniform(0.0, 2.0), rng.uniform(-0.2, 3.5));
    const Mat3<double> M = printed.M(q);
    const double lmin = model::check_mass_matrix(M).min_eig_sym;
    if (std::abs(lmin) < 1e-9) continue;  // too close to call for either
    const double g = definiteness_margin(M);
    CHECK((g > 0.0) == (lmin > 0.0));
    (lmin > 0.0 ? positive : negative)++;
  }
  CHECK(positive > 1000);  // both signs occur in the box: the comparison is not vacuous
  CHECK(negative > 1000);
  CHECK(definiteness_margin(Mat3<double>::Identity()) == 1.0);
  CHECK(definiteness_margin(Mat3<double>::Constant(std::nan(""))) < 0.0);
}

TEST_CASE("an indefinite M at the start is refused at the first sample", "[sim][printed]") {
  const model::Model<double> printed(model::Variant::Printed, model::Parameters<double>{});
  const Vec3<double> q0(0.1, 0.2, 0.3);  // A11 < 0 here
  REQUIRE(model::check_mass_matrix(printed.M(q0)).status != model::MassStatus::Ok);
  ClosedLoopSystem loop(printed);
  loop.controller =
      feedforward(printed, [](double, const Vec3<double>&, const Vec3<double>&) { return Vec3<double>::Zero(); });
  loop.reference = [](double) { return hold(Vec3<double>::Zero()); };
  loop.q0 = q0;
  const SimulationResult r = simulate_closed_loop(loop);
  CHECK(r.status == RunStatus::MassMatrixIndefinite);
  CHECK(r.series.empty());
  CHECK(r.end_time == 0.0);
}

TEST_CASE("the divergence bound ends a run that blows up", "[sim][diverged]") {
  const model::Model<double> plant = lagrangian();
  ClosedLoopSystem loop(plant);
  // Positive position feedback on joint 3: q3 grows like e^{t·sqrt(k/m3)}.
  loop.controller = feedforward(
      plant, [](double, const Vec3<double>& q, const Vec3<double>&) { return Vec3<double>(0, 0, 200.0 * q[2]); });
  loop.reference = [](double) { return hold(Vec3<double>::Zero()); };
  loop.q0 = Vec3<double>(0.0, 0.0, 0.01);
  loop.duration = 3.0;
  loop.integrator.divergence_bound = 10.0;
  const SimulationResult r = simulate_closed_loop(loop);
  INFO(r.message);
  CHECK(r.status == RunStatus::Diverged);
  CHECK(r.end_time < 3.0);
  CHECK(r.message.find("joint 3") != std::string::npos);
  CHECK(std::abs(r.series.back().q[2]) <= 10.0);
  CHECK(all_finite(r));
  // Over a shorter run the same system stays inside the bound: the check is not always on.
  loop.duration = 0.5;
  CHECK(simulate_closed_loop(loop).status == RunStatus::Ok);
}

TEST_CASE("a right-hand side that keeps refusing becomes the run's status, with CVODE's flag", "[sim][closed_loop]") {
  const model::Model<double> plant = lagrangian();
  ClosedLoopSystem loop(plant);
  loop.controller =
      feedforward(plant, [](double, const Vec3<double>&, const Vec3<double>&) { return Vec3<double>::Zero(); });
  loop.reference = [](double) { return hold(Vec3<double>::Zero()); };
  // A disturbance that turns NaN inside the interval (0.050, 0.051): only the right-hand side sees it.
  loop.disturbance = [](double t, const Vec3<double>&, const Vec3<double>&) {
    return t > 0.0505 ? Vec3<double>::Constant(std::nan("")) : Vec3<double>::Zero();
  };
  loop.duration = 0.1;
  const SimulationResult r = simulate_closed_loop(loop);
  INFO(r.message);
  CHECK(r.status == RunStatus::NonFinite);
  CHECK(r.message.find("torque or disturbance not finite") != std::string::npos);
  CHECK(
      (r.flag_name == "CV_REPTD_RHSFUNC_ERR" || r.flag_name == "CV_RHSFUNC_FAIL" || r.flag_name == "CV_CONV_FAILURE"));
  CHECK(r.series.size() == 51);  // samples 0 .. 0.050 kept
  CHECK(r.end_time >= 0.050);
  CHECK(r.end_time <= 0.0505 + 1e-9);
  CHECK(all_finite(r));
  // Without the NaN the same loop runs to the end.
  loop.disturbance = nullptr;
  CHECK(simulate_closed_loop(loop).ok());
}

TEST_CASE("continuous mode refuses sign switching with an InputError naming integrator.mode", "[sim][input]") {
  control::ControllerConfig cc;
  cc.switching.kind = control::Switching::Sign;
  IntegratorConfig ic;
  ic.mode = Mode::Continuous;
  try {
    run_scenario(lagrangian(), cc, constant_scenario(0.1), ic);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.field() == "integrator.mode");
    CHECK(std::string(e.what()).find("sign") != std::string::npos);
  }
  // Sampled-data with sign, and continuous with sat, are both accepted.
  ic.mode = Mode::SampledData;
  CHECK(run_scenario(lagrangian(), cc, constant_scenario(0.1), ic).ok());
  cc.switching.kind = control::Switching::Sat;
  ic.mode = Mode::Continuous;
  CHECK(run_scenario(lagrangian(), cc, constant_scenario(0.1), ic).ok());
}

TEST_CASE("bad integrator settings are InputErrors naming the field", "[sim][input]") {
  const control::ControllerConfig cc;
  auto field_of = [&](IntegratorConfig ic, Scenario sc) {
    try {
      run_scenario(lagrangian(), cc, sc, ic);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("none");
  };
  IntegratorConfig ic;
  ic.sample_time = 0.0;
  CHECK(field_of(ic, constant_scenario(1.0)) == "integrator.sample_time");
  ic = IntegratorConfig{};
  ic.rtol = std::nan("");
  CHECK(field_of(ic, constant_scenario(1.0)) == "integrator.rtol");
  ic = IntegratorConfig{};
  ic.divergence_bound = -1.0;
  CHECK(field_of(ic, constant_scenario(1.0)) == "integrator.divergence_bound");
  CHECK(field_of(IntegratorConfig{}, constant_scenario(-1.0)) == "scenario.duration");
  CHECK(field_of(IntegratorConfig{}, constant_scenario(0.01)) == "none");
}

TEST_CASE("the series carries V = ½ sᵀ M_plant s and the reference at every sample", "[sim][closed_loop]") {
  const control::ControllerConfig cc;
  const model::Model<double> plant = lagrangian();
  const SimulationResult r = run_scenario(plant, cc, constant_scenario(0.2), IntegratorConfig{});
  REQUIRE(r.ok());
  REQUIRE(r.series.size() == 201);
  CHECK(r.series.front().t == 0.0);
  CHECK(r.series.back().t == 0.2);
  for (const Sample& s : r.series) {
    CHECK(s.V == Approx(0.5 * s.s.dot(plant.M(s.q) * s.s)));
    CHECK(s.e.isApprox(s.q_des - s.q));
  }
  CHECK(r.series.front().q_des.isApprox(Scenario{}.trajectory.target));
}

TEST_CASE("integrator.method = rk4: the study's scenario runs on RK4 at Ts / rk4_substeps and agrees with CVODE",
          "[sim]") {
  control::ControllerConfig k;
  Scenario sc;
  sc.duration = 1.0;
  IntegratorConfig cv;
  IntegratorConfig rk = cv;
  rk.method = Method::Rk4;
  rk.rk4_substeps = 4;
  const SimulationResult a = run_scenario(lagrangian(), k, sc, cv), b = run_scenario(lagrangian(), k, sc, rk);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  REQUIRE(a.series.size() == b.series.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.series.size(); ++i)
    worst = std::max(worst, (a.series[i].q - b.series[i].q).cwiseAbs().maxCoeff());
  INFO("max |q_cvode - q_rk4| = " << worst);
  CHECK(worst < 1e-4);  // CVODE's own error at rtol 1e-8 is 1.65e-5 on 5 s (simulation/README.md)
  CHECK(worst > 0.0);   // two integrators, not one run twice
}
