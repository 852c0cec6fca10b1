// Counterexamples the property suite has found, pinned as plain tests of the property's
// evaluation at the exact shrunk case (as `afsmc check` printed it, 17 digits), so they stay found.
#include "test_properties_support.hpp"

#include "control/validate.hpp"
#include "properties/fuzzy_properties.hpp"
#include "properties/law_properties.hpp"
#include "properties/loop_properties.hpp"
#include "properties/model_properties.hpp"
#include "properties/numerics_properties.hpp"

using namespace afsmc;
using namespace afsmc::properties;

namespace {

LawCase law_point(Vec3<double> q, Vec3<double> qd, Vec3<double> e, Vec3<double> ed, Vec3<double> qdd_des,
                  Vec3<double> fext = Vec3<double>::Zero()) {
  LawCase c;
  c.x.q = q;
  c.x.qd = qd;
  c.x.e = e;
  c.x.ed = ed;
  c.x.qdd_des = qdd_des;
  c.x.fext = fext;
  c.x.dev.fill(0.0);
  return c;
}

LoopCase sinusoid_case(Vec3<double> e, Vec3<double> ed, Vec3<double> target, Vec3<double> amplitude,
                       Vec3<double> frequency) {
  LoopCase x;
  x.e0.e = e;
  x.e0.ed = ed;
  x.trajectory.kind = control::TrajectoryKind::Sinusoidal;
  x.trajectory.target = target;
  x.trajectory.amplitude = amplitude;
  x.trajectory.frequency = frequency;
  return x;
}

// The shrunk cases of P.loop.lyapunov_decrease below: a sinusoidal reference and a disturbance of these
// amplitudes, e(0)_1 = e1; each test sets the disturbance's kind.
LoopCase lyapunov_case(double e1) {
  LoopCase x = sinusoid_case({e1, 0.17270946502685547, 0.12376594543457031},
                             {0.69060325622558594, -0.092943191528320312, -0.0080108642578125},
                             {-1.1671786303329468, 0.06450653076171875, 2.2196903228759766},
                             {0.095476627349853516, 0.045609474182128906, 0.027853537386457287},
                             {0.60282516479492188, 0.4913330078125, 1.3486366271972656});
  x.disturbance.amplitude = {1.7647933959960938, 2.8789043426513672, 3.3497524261474609};
  return x;
}

}  // namespace

TEST_CASE("regression P.law.K_adequate (workspace, K = [30, 60, 40], seed 42): V-dot > 0 outside the layer",
          "[prop][regression]") {
  const LawCase x = law_point({0, 0, 0.61751747131347656}, {0, 0, 1.3895950317382812}, {-0.29923439025878906, 0, 0},
                              {-0.010774612426757812, 0, -0.48170661926269531},
                              {1.097747802734375, -0.6529693603515625, -0.912261962890625});
  const Observation o = eval_law_k_adequate(test::workspace_suite(), x);
  CHECK(o.outcome == Outcome::Violated);
  CHECK(o.value > 0.0);
  CHECK(o.value == Approx(2.89182e-05).epsilon(1e-3));
}

TEST_CASE(
    "regression P.loop.lyapunov_decrease (workspace, K = [30, 60, 40], seed 42): V rises outside the layer under a "
    "sinusoidal disturbance",
    "[prop][regression]") {
  LoopCase x = lyapunov_case(0.18737983703613281);
  x.disturbance.kind = control::DisturbanceKind::Sinusoidal;
  x.disturbance.frequency = {1.4140224456787109, 1.5869331359863281, 0.063524246215820312};
  const Observation o = eval_loop_lyapunov(test::workspace_suite(), x);
  CHECK(o.outcome == Outcome::Violated);
  CHECK(o.value > 1e-6);
  // Not the integrator: at rtol 1e-12 the same increase (RK4 at 1e-4 agrees: 1.286e-6 at t = 0.756 s).
  study::Study tight = test::on_workspace(study::default_study());
  tight.integrator.rtol = 1e-12;
  tight.integrator.atol = 1e-14;
  const Observation t = eval_loop_lyapunov(suite_config(tight), x);
  CHECK(t.outcome == Outcome::Violated);
  CHECK(t.value == Approx(o.value).epsilon(0.05));
}

TEST_CASE(
    "regression P.loop.lyapunov_decrease: a 1.2e-8 rise that is CVODE's error at rtol 1e-8 is not a counterexample",
    "[prop][regression]") {
  // At rtol 1e-12 and with RK4, V decreases over the same interval: the rise is integration error.
  LoopCase x = lyapunov_case(0.18062305450439453);
  x.disturbance.kind = control::DisturbanceKind::Step;
  x.disturbance.step_time = 0.150109;
  SuiteConfig on_cvode = test::workspace_suite();  // the rise is CVODE's: the suite's loops run RK4
  on_cvode.loop_integrator = on_cvode.integrator;
  on_cvode.loop_integrator.method = sim::Method::Cvode;  // whatever the study's default method is
  const Observation o = eval_loop_lyapunov(on_cvode, x);
  CHECK(o.outcome == Outcome::Holds);
  CHECK(o.value > 1e-12);  // a rise a tolerance of 1e-12 would take for a counterexample
  CHECK(o.value < 1e-7);
}

TEST_CASE(
    "regression P.loop.afsmc_vs_ctc (workspace, K = [30, 60, 40], seed 42): computed torque tracks a small step better",
    "[prop][regression]") {
  LoopCase x;
  x.e0.e = {0, 0, 0.037045478820800781};
  x.e0.ed = {-0.08058929443359375, -0.020351409912109375, 0.03191375732421875};
  x.trajectory.target = {0.20204786912918091, 0.099660873413085938, 0.20200061798095703};
  const Observation o = eval_loop_versus(test::workspace_suite(), x, control::ControllerKind::Ctc);
  CHECK(o.outcome == Outcome::Violated);
  // And the AFSMC is not worse than the conventional SMC there.
  CHECK(eval_loop_versus(test::workspace_suite(), x, control::ControllerKind::Smc).outcome == Outcome::Holds);
}

TEST_CASE(
    "regression P.loop.afsmc_vs_smc (found by a random seed at 0.5 s): the AFSMC's IAE exceeds the SMC's by > 1 %",
    "[prop][regression]") {
  // Rare: seed 42 with 500 cases at 1 s does not find one; this case fails at every horizon.
  LoopCase x;
  x.e0.e = {-0.13743782043457031, -0.018832206726074219, 0.054827690124511719};
  x.e0.ed = {0.38135147094726562, -0.18489646911621094, -0.47264671325683594};
  x.trajectory.target = {-0.94857456848144528, 0.37869071960449219, 0.084551334381103516};
  SuiteConfig c = test::workspace_suite();
  c.horizon = 0.5;
  CHECK(eval_loop_versus(c, x, control::ControllerKind::Smc).outcome == Outcome::Violated);
  c.horizon = 1.0;  // and over the suite's horizon: IAE 0.032022 against 0.031701
  const Observation o = eval_loop_versus(c, x, control::ControllerKind::Smc);
  CHECK(o.outcome == Outcome::Violated);
  CHECK(o.value == Approx(4.379e-06).epsilon(0.01));
}

TEST_CASE("regression P.numerics.cvode_vs_rk4 (default, seed 42): 1e-5 drift after 0.34 s at rtol 1e-8, within 1e-4",
          "[prop][regression]") {
  NumericsCase n;
  n.horizon = 0.33849910736083982;
  n.loop = sinusoid_case(Vec3<double>::Zero(), Vec3<double>::Zero(),
                         {0.14947911098480224, 1.2956581115722656, 2.4941391944885254},
                         {0.011155605316162109, 0.038514675397606647, 0.061123847961425781},
                         {1.2241477966308594, 1.1468906402587891, 0.0078125});
  const Observation o = eval_numerics_cvode_vs_rk4(test::default_suite(), n);
  CHECK(o.outcome == Outcome::Holds);
  CHECK(o.value > 5e-6);  // measured 1.0047e-5: a tolerance of 1e3 rtol = 1e-5 would refuse it
  CHECK(o.value < 1e-4);
}

TEST_CASE("regression P.model.symmetry and positive_definite (printed, seed 42)", "[prop][regression]") {
  const SuiteConfig c = test::printed_suite();
  ModelCase a;
  a.x.q = {5.9921073913574217e-06, 0, 0};
  const Observation sym = eval_model_symmetry(c, a);
  CHECK(sym.outcome == Outcome::Violated);
  CHECK(sym.value == Approx(8.62531e-06).epsilon(1e-3));  // A13 = (m1 + m2) sin cos q3 vs A31 = m1 sin cos
  ModelCase b;
  b.x.q = {0, 0, 0.019793510437011719};
  const Observation pd = eval_model_positive_definite(c, b);
  CHECK(pd.outcome == Outcome::Violated);
  CHECK(pd.value < 0.0);  // A11 = -4 m2 q3 + I3 < 0 already at q3 = 0.0198 with theta1 = 0
}

TEST_CASE("regression P.law.identity8 and decrease_where_eq10 (printed, seed 42)", "[prop][regression]") {
  const SuiteConfig c = test::printed_workspace_suite();  // found over the workspace with K = [30, 60, 40]
  const LawCase id = law_point({0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 1.9073486328125e-06}, {0, 0, 0});
  CHECK(eval_law_identity8(c, id).outcome == Outcome::Violated);
  const LawCase dec = law_point({0.036443997154235838, 0, 0.015317440032958984}, {0, 0, 0},
                                {0.003543853759765625, 0, 0.016374588012695312},
                                {-0.028299331665039062, 0.036664962768554688, -0.017915725708007812},
                                {-0.05100250244140625, -0.0350341796875, -0.052143096923828125});
  const Observation o = eval_law_decrease_where_eq10(c, dec);
  CHECK(o.outcome == Outcome::Violated);
  CHECK(o.value > 0.0);
}

TEST_CASE("regression P.loop.bounded (printed, seed 42): the run stops at t = 0, M indefinite at the target",
          "[prop][regression]") {
  LoopCase x;
  x.trajectory.target = {0, 0, 0.019793510437011719};
  const Observation o = eval_loop_bounded(test::printed_suite(), x);
  CHECK(o.outcome == Outcome::Violated);
  CHECK(o.detail.find("mass_matrix_indefinite") != std::string::npos);
}

TEST_CASE("regression P.fuzzy.weight_sum: at gaussian_width 0.001 the weights vanish, validation refuses it",
          "[prop][regression]") {
  control::FuzzyConfig f;
  f.membership = control::Membership::Gaussian;
  f.gaussian_width = 0.001;
  FuzzyCase x;
  x.e = 0.25;  // halfway between the centres ZE and PS of the normalised axis (universe 1)
  const Observation o = eval_fuzzy_weight_sum(f, x);
  CHECK(o.outcome == Outcome::Violated);
  CHECK(o.value == 0.0);
  // Fixed by validation: such a width is now refused with the key named.
  CHECK_THROWS_WITH(control::validate(f, "controller.fuzzy"), Catch::Contains("controller.fuzzy.gaussian_width"));
  f.gaussian_width = 0.02;
  CHECK_NOTHROW(control::validate(f, "controller.fuzzy"));
  CHECK(eval_fuzzy_weight_sum(f, x).outcome == Outcome::Holds);
}
