// The simulator fails closed, in-process: a sample count it cannot represent is refused, the mass
// matrix is judged on its own scale (a long diagonal M is not singular, a divergence is a divergence),
// CVODE's empty steps under an enormous right-hand side are not an ok run, and overflowing metrics make
// a run not ok. Each is shown to catch its case and to pass its good twin.
#include <catch2/catch.hpp>

#include <cmath>

#include "common/errors.hpp"
#include "model/model.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/metrics.hpp"
#include "simulation/run_scenario.hpp"

using namespace afsmc;

namespace {

model::Model<double> lagrangian_plant() { return {model::Variant::Lagrangian, model::Parameters<double>{}}; }

}  // namespace

TEST_CASE("the simulator itself refuses a sample count it cannot represent", "[reliability][sim]") {
  sim::ClosedLoopSystem loop =
      sim::make_closed_loop(lagrangian_plant(), control::ControllerConfig{}, sim::Scenario{}, sim::IntegratorConfig{});
  loop.integrator.sample_time = 1e-19;  // 5e19 samples: beyond a long
  CHECK_THROWS_AS(sim::simulate_closed_loop(loop), InputError);
  loop.integrator.sample_time = 1e-320;
  CHECK_THROWS_AS(sim::simulate_closed_loop(loop), InputError);
  loop.integrator.sample_time = 0.01;
  loop.duration = 0.05;
  CHECK(sim::simulate_closed_loop(loop).series.size() == 6);
}

TEST_CASE("the mass matrix is singular on its own scale, not against its largest entry", "[reliability][model]") {
  const model::Model<double> m = lagrangian_plant();
  // Diagonal, condition number ~1e6 at q3 = 1100 m: invertible, not read as singular.
  for (double q3 : {1100.0, 1e4, 1e100}) {
    INFO("q3 = " << q3);
    CHECK(model::check_mass_matrix(m.M(Vec3<double>(0, 0, q3))).status == model::MassStatus::Ok);
  }
  // Tiny but regular: diag(1e-9, ...) is judged against its own scale, not an absolute floor of 1.
  CHECK(model::check_mass_matrix(Mat3<double>(Eigen::Vector3d(1e-9, 2e-9, 3e-9).asDiagonal())).status ==
        model::MassStatus::Ok);
  // Still singular: rank-deficient, whatever the scale.
  Mat3<double> s;
  s << 2, 1, 3, 1, 1, 2, 3, 2, 5;  // column 3 = column 1 + column 2
  for (double scale : {1e-6, 1.0, 1e6})
    CHECK(model::check_mass_matrix(scale * s).status == model::MassStatus::Singular);
  CHECK(model::check_mass_matrix(Mat3<double>(Eigen::Vector3d(1.0, 0.0, 1.0).asDiagonal())).status ==
        model::MassStatus::Singular);
}

TEST_CASE("a run that diverges beyond q3 = 1100 m ends as diverged, not as a singular M", "[reliability][sim]") {
  const model::Model<double> plant = lagrangian_plant();
  sim::ClosedLoopSystem loop(plant);
  loop.controller = [plant](double, const Vec3<double>& q, const Vec3<double>&, const control::Reference<double>&) {
    control::ControlOutput<double> out;
    out.tau = plant.G(q);  // holds gravity only
    out.e = out.ed = out.s = Vec3<double>::Zero();
    out.lambda = Vec3<double>::Constant(1.0);
    return out;
  };
  loop.reference = [](double) { return control::Reference<double>{}; };
  // f_ext enters as τ − f_ext: pushes the arm out at 2e4/m3 ≈ 840 m/s².
  loop.disturbance = [](double, const Vec3<double>&, const Vec3<double>&) { return Vec3<double>(0, 0, -2e4); };
  loop.duration = 5.0;
  loop.integrator.divergence_bound = 5000.0;
  const sim::SimulationResult r = sim::simulate_closed_loop(loop);
  INFO(r.message);
  CHECK(r.status == sim::RunStatus::Diverged);
  CHECK(r.end_q[2] > 1100.0);
}

TEST_CASE("an enormous disturbance is never an ok CVODE run with a frozen state", "[reliability][sim]") {
  // CVODE's initial step underflowed to 0 (‖f‖ overflows its weighted norm), every test passed on the
  // empty step, and the run reported ok with q = q(0) for 5 s.
  for (double f : {1e300, 1e250, 1e200}) {
    INFO("f_ext = " << f);
    sim::Scenario sc;
    sc.duration = 0.2;
    sc.disturbance.kind = control::DisturbanceKind::Constant;
    sc.disturbance.amplitude = Vec3<double>::Constant(f);
    const sim::SimulationResult r =
        sim::run_scenario(lagrangian_plant(), control::ControllerConfig{}, sc, sim::IntegratorConfig{});
    INFO(r.message);
    CHECK_FALSE(r.ok());
  }
  sim::Scenario mild;  // the good twin: a disturbance the controller rejects
  mild.duration = 0.2;
  mild.disturbance.kind = control::DisturbanceKind::Constant;
  mild.disturbance.amplitude = Vec3<double>(1, 1, 1);
  CHECK(sim::run_scenario(lagrangian_plant(), control::ControllerConfig{}, mild, sim::IntegratorConfig{}).ok());
}

TEST_CASE("a run whose metrics overflow is not ok", "[reliability][sim]") {
  // Every sample finite, but ∫τ² overflows: status ok and exit 0 before, with null in the JSON.
  sim::SimulationResult r;
  for (int k = 0; k <= 10; ++k) {
    sim::Sample s;
    s.t = 0.01 * k;
    s.q_des = Vec3<double>::Constant(1.0);
    s.e = s.q_des - s.q;
    s.s = s.e;
    s.tau = Vec3<double>(1e200, 1.0, 1.0);
    r.series.push_back(s);
  }
  r.end_time = 0.1;
  const Vec3<double> phi = Vec3<double>::Constant(0.05);
  const sim::Metrics plain = sim::compute_metrics(r, phi);
  CHECK_FALSE(plain.complete);
  CHECK_THAT(plain.nonfinite, Catch::StartsWith("rms_torque[0] = inf") || Catch::StartsWith("control_energy[0] = inf"));
  const sim::Metrics m = sim::compute_metrics_or_fail(r, phi);
  INFO(r.message);
  CHECK(r.status == sim::RunStatus::NonFinite);
  CHECK_FALSE(m.complete);
  CHECK_THAT(r.message, Catch::Contains("metrics are not finite"));
  // The good twin: a finite torque; undefined metrics (never settled: NaN with its flag false) are fine.
  for (auto& s : r.series) s.tau[0] = 1.0;
  r.status = sim::RunStatus::Ok;
  const sim::Metrics fine = sim::compute_metrics_or_fail(r, phi);
  CHECK(r.ok());
  CHECK(fine.complete);
  CHECK(std::isnan(fine.joint[0].settling_time));
  // A huge switching gain in a real run never ends ok (CVODE's step collapses, see above).
  control::ControllerConfig cc;
  cc.switching.K = Vec3<double>::Constant(1e308);
  sim::Scenario sc;
  sc.duration = 0.05;
  sim::SimulationResult big = sim::run_scenario(lagrangian_plant(), cc, sc, sim::IntegratorConfig{});
  sim::compute_metrics_or_fail(big, sim::boundary_layer(cc));
  CHECK_FALSE(big.ok());
}
