// The extension point for control laws (control/law.hpp): the product's Slotine–Li law and the test tree's own
// law (tests/laws/slotine_li_without_coriolis.hpp, registered by one line in tests/CMakeLists.txt) are controller
// kinds of the study files, simulated, proved, certified and gated through the same code as the paper's families;
// Slotine–Li's torque against hand-computed numbers and against the textbook formula; every registered law's
// declared structure (what the structured enclosures rest on) against its torque; and the negative control's
// argument failing where it must.
#include <catch2/catch.hpp>

#include <random>

#include "campaign/study_systems.hpp"
#include "certify/certify.hpp"
#include "control/compute_control.hpp"
#include "control/laws/slotine_li.hpp"
#include "control/validate.hpp"
#include "proofs/prove.hpp"
#include "properties/properties.hpp"
#include "properties/suite_config.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"
#include "tests/laws/slotine_li_without_coriolis.hpp"

using namespace afsmc;

namespace {

const Evidence* evidence_of(const std::vector<Evidence>& all, const std::string& id) {
  for (const Evidence& e : all)
    if (e.id == id) return &e;
  return nullptr;
}

study::Study slotine_li_study(control::ControllerKind kind) {
  study::Study s = study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/slotine-li.toml");
  s.controller.kind = kind;
  return s;
}

// τ − (M(q̈_d + a) + h + F + G + τ_sw + C_c s + K_D∘s) relative to |τ|: 0 where the law's declared structure is its
// torque.
template <class L>
double structure_defect(unsigned seed) {
  std::mt19937 g(seed);
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); };
  control::ControllerConfig c;
  c.kind = control::kind_of<L>();
  const model::Model<double> nominal = control::nominal_model(c);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    Vec3<double> q(u(-3, 3), u(0, 2), u(0.1, 3.5)), qd(u(-2, 2), u(-2, 2), u(-2, 2));
    control::Reference<double> ref;
    ref.q = q + Vec3<double>(u(-1, 1), u(-1, 1), u(-1, 1));
    ref.qd = Vec3<double>(u(-2, 2), u(-2, 2), u(-2, 2));
    ref.qdd = Vec3<double>(u(-5, 5), u(-5, 5), u(-5, 5));
    const control::ControlOutput<double> out = control::compute_control(c, nominal, q, qd, ref);
    if (out.offset_sign == 0.0) return 0.0;  // declares no structure: nothing rests on one
    const Vec3<double> declared = nominal.M(q) * (ref.qdd + out.accel_offset) + nominal.h(q, qd) + nominal.F(qd) +
                                  nominal.G(q) + control::torque_beyond_command(out);
    worst = std::max(worst, (out.tau - declared).cwiseAbs().maxCoeff() / (1.0 + out.tau.cwiseAbs().maxCoeff()));
  }
  return worst;
}

template <class... Ls>
std::vector<double> structure_defects(control::LawList<Ls...>) {
  return {structure_defect<Ls>(7)...};
}

}  // namespace

TEST_CASE("law registry: the product's and the test tree's laws are controller kinds with their names") {
  const control::ControllerKind sl = control::kind_of<control::SlotineLi>();
  const control::ControllerKind nc = control::kind_of<tests::SlotineLiWithoutCoriolis>();
  CHECK(control::is_registered(sl));
  CHECK(control::is_registered(nc));
  CHECK_FALSE(control::is_registered(control::ControllerKind::Ctc));
  CHECK(std::string(control::to_string(sl)) == "slotine_li");
  CHECK(std::string(control::to_string(nc)) == "slotine_li_without_coriolis");
  CHECK(control::law_traits(control::ControllerKind::Afsmc) == nullptr);
  // Only baselines join the comparison: the negative control never reaches a report's tables.
  const std::vector<control::ControllerKind> b = control::registered_baselines();
  CHECK(std::find(b.begin(), b.end(), sl) != b.end());
  CHECK(std::find(b.begin(), b.end(), nc) == b.end());
  // A study file names them like the built-in kinds; an unknown name is an error naming the field.
  study::Study s = study::parse_study("[controller]\nkind = \"slotine_li_without_coriolis\"\n", "t.toml");
  CHECK(s.controller.kind == nc);
  CHECK_THROWS_WITH(study::parse_study("[controller]\nkind = \"slotine\"\n", "t.toml"),
                    Catch::Contains("controller.kind"));
  control::ControllerConfig bad;
  bad.kind = static_cast<control::ControllerKind>(control::kControllerKinds);
  CHECK_THROWS_WITH(control::validate(bad), Catch::Contains("controller.kind"));
}

TEST_CASE("law registry: Slotine-Li's torque by hand and against the textbook formula") {
  // The state of tests/test_control_law.cpp: e = (0.3, -0.2, 0.2), ed = (-0.3, 0.3, -0.5), lambda = 8:
  // s = (2.1, -1.3, 1.1), qd_r = (2.5, -1.4, 1.3), qdd_r = (-1.4, 0.4, -3.5); r = q3 = 0.5: C11 = m3 r q3dot =
  // 2.3735183, C13 = m3 r theta1dot = 4.7470366 = -C31, so C qd_r = (12.10494333, 0, -11.8675915); M qdd_r =
  // (-9.70731405, 14.546962, -83.0731405); G2 = 356.400569; K_D s = (1050, -130, 22) with K_D = (500, 100, 20);
  // K sat(s/phi) = (12.6, -15.6, 40) with K = (30, 60, 40), phi = (5, 5, 0.5).
  control::ControllerConfig c;
  c.kind = control::kind_of<control::SlotineLi>();
  c.lambda = Vec3<double>(8.0, 8.0, 8.0);
  c.damping = Vec3<double>(500.0, 100.0, 20.0);
  c.switching.kind = control::Switching::Sat;
  c.switching.K = Vec3<double>(30.0, 60.0, 40.0);
  c.switching.phi = Vec3<double>(5.0, 5.0, 0.5);
  const Vec3<double> q(0.2, 0.3, 0.5), qd(0.4, -0.1, 0.2);
  control::Reference<double> ref;
  ref.q = Vec3<double>(0.5, 0.1, 0.7);
  ref.qd = Vec3<double>(0.1, 0.2, -0.3);
  ref.qdd = Vec3<double>(1.0, -2.0, 0.5);
  const model::Model<double> nominal = control::nominal_model(c);
  const control::ControlOutput<double> out = control::compute_control(c, nominal, q, qd, ref);
  CHECK(out.tau[0] == Approx(1064.99762928).epsilon(1e-10));
  CHECK(out.tau[1] == Approx(225.347531).epsilon(1e-10));
  CHECK(out.tau[2] == Approx(-32.940732).epsilon(1e-10));
  // The textbook form M qdd_r + C(q, qd) qd_r + F + G + K_D s + K sw(s), written here once more.
  const Vec3<double> e = ref.q - q, ed = ref.qd - qd, s = ed + c.lambda.cwiseProduct(e);
  const Vec3<double> qd_r = ref.qd + c.lambda.cwiseProduct(e), qdd_r = ref.qdd + c.lambda.cwiseProduct(ed);
  const Vec3<double> textbook = nominal.M(q) * qdd_r + *nominal.C(q, qd) * qd_r + nominal.F(qd) + nominal.G(q) +
                                c.damping.cwiseProduct(s) + control::switching_term(c.switching, s);
  CHECK((out.tau - textbook).cwiseAbs().maxCoeff() < 1e-10);
  CHECK((out.s - s).cwiseAbs().maxCoeff() < 1e-14);
  // Its argument needs a Christoffel C: the printed eq. (2) defines none.
  c.nominal_variant = model::Variant::Printed;
  CHECK_THROWS_WITH(control::validate(c), Catch::Contains("controller.nominal.variant"));
}

TEST_CASE("law registry: every registered law's torque is the structure it declares") {
  for (double d : structure_defects(control::RegisteredLaws{})) CHECK(d < 1e-13);
}

TEST_CASE("law registry: the test tree's law is simulated and gated through the product's code") {
  const study::Study s = slotine_li_study(control::kind_of<tests::SlotineLiWithoutCoriolis>());
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  const sim::SimulationResult r = sim::run_scenario(plant, s.controller, s.scenarios.at(0), s.integrator);
  CHECK(r.ok());
  // The property suite runs its own argument's properties on it: the V-dot identity fails.
  const properties::SuiteRun run =
      properties::run_suite(properties::suite_config(s), 30, 7, {"P.law.own_vdot", "P.law.K_adequate"});
  REQUIRE(run.evidence.size() == 2);
  CHECK(run.evidence[0].id == "P.law.own_vdot");
  CHECK(run.evidence[0].verdict == Verdict::Fail);
}

TEST_CASE("law registry: Slotine-Li's own argument holds and is certified, with C dropped it fails") {
  SECTION("Slotine-Li: O5-O7, OA.vdot, OA.decrease PASS; C.OA.decrease certified") {
    const study::Study s = slotine_li_study(control::kind_of<control::SlotineLi>());
    const proofs::ProofSystem sys = campaign::proof_system(s);
    const std::vector<Evidence> ev = proofs::prove_all(sys.plant, s.controller, s.region, s.proof);
    for (const char* id : {"O5.positive_definite", "O6", "O7", "OA.vdot", "OA.decrease"}) {
      const Evidence* e = evidence_of(ev, id);
      REQUIRE(e);
      CHECK(e->verdict == Verdict::Pass);
    }
    // The paper's O8-O10 are about eq. (3): not run for a law with its own argument.
    CHECK_FALSE(evidence_of(ev, "O8.nominal"));
    CHECK_FALSE(evidence_of(ev, "O10.decrease"));
    const std::vector<Evidence> c = certify::certify_obligations(sys, s.certify, certify::searched_constants(ev));
    const Evidence* d = evidence_of(c, "C.OA.decrease");
    REQUIRE(d);
    CHECK(d->verdict == Verdict::Pass);
    CHECK(d->strength == Strength::Certified);
    CHECK(d->figures.at("proven_upper") < 0.0);
    CHECK_FALSE(evidence_of(c, "C.O10.decrease"));
  }
  SECTION("C(q, qd) qd_r dropped: the identity fails; on a faster region the decrease fails too") {
    study::Study s = slotine_li_study(control::kind_of<tests::SlotineLiWithoutCoriolis>());
    const proofs::ProofSystem sys = campaign::proof_system(s);
    const std::vector<Evidence> ev = proofs::prove_all(sys.plant, s.controller, s.region, s.proof);
    REQUIRE(evidence_of(ev, "OA.vdot"));
    CHECK(evidence_of(ev, "OA.vdot")->verdict == Verdict::Fail);
    // Without C the left-over s^T C qd is of degree 1 in s: it wins where the velocities are large.
    s.region.qd_max = Vec3<double>(2.0, 2.0, 2.0);
    const std::vector<Evidence> fast = proofs::prove_all(sys.plant, s.controller, s.region, s.proof);
    REQUIRE(evidence_of(fast, "OA.decrease"));
    CHECK(evidence_of(fast, "OA.decrease")->verdict == Verdict::Fail);
  }
}
