// The branch-and-bound engine and the certificates: verdicts on toy problems with known answers, the known
// supremum μ = Iz + m3 (q3_max + c3)² inside a bracket that shrinks with the budget, results independent of
// the thread count, fail-closed stops (budget, time cap, unevaluable boxes), and false statements never
// certified (the printed M over the workspace yields a certified violation box).
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "campaign/study_systems.hpp"
#include "certify/certify.hpp"
#include "certify/problems.hpp"
#include "certify/region_enclosure.hpp"
#include "common/errors.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::certify;

namespace {

study::Study workspace() { return study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/workspace.toml"); }

// f(x) = x0² + x1 over [−1, 1] × [−0.5, 0.5] (sup 1.5 at the corners x0 = ±1, x1 = 0.5).
Problem toy() {
  Problem p;
  p.name = "x0^2 + x1";
  p.box = Box{{-1.0, -0.5}, {1.0, 0.5}};
  p.enclose = [](const Box& b) {
    BoxEnclosure e;
    e.ok = true;
    e.value = boost::numeric::square(b.side(0)) + b.side(1);
    e.gradient = {Interval(2.0) * b.side(0), Interval(1.0)};
    e.smear = {2.0 * std::max(std::abs(b.lo[0]), std::abs(b.hi[0])) * b.width(0), b.width(1)};
    return e;
  };
  p.point = [](const std::vector<double>& x) { return PointValue{true, true, x[0] * x[0] + x[1]}; };
  return p;
}

// g(x) = x − x² over [0, 1] (sup ¼ at ½), enclosed naively as X − X²: wider than the range, so proving
// sup g < ¼ + 1e-5 needs boxes of width ~1e-5 around ½ (some hundreds of boxes).
Problem dependent_toy() {
  Problem p;
  p.name = "x - x^2";
  p.box = Box{{0.0}, {1.0}};
  p.enclose = [](const Box& b) {
    BoxEnclosure e;
    e.ok = true;
    e.value = b.side(0) - boost::numeric::square(b.side(0));
    return e;
  };
  p.point = [](const std::vector<double>& x) { return PointValue{true, true, x[0] - x[0] * x[0]}; };
  return p;
}

Budget budget(std::size_t boxes, int threads = 1) {
  Budget b;
  b.max_boxes = boxes;
  b.threads = threads;
  return b;
}

}  // namespace

TEST_CASE("toy problem: certified below its supremum's bound, counterexample and violation box above",
          "[certify][bnb]") {
  const Problem p = toy();
  const Result ok = prove_below(p, 1.5001, budget(100000));
  CHECK(ok.outcome == Outcome::Certified);
  CHECK(ok.upper < 1.5001);
  CHECK(ok.upper >= 1.5);
  CHECK(ok.proven_fraction == 1.0);
  const Result bad = prove_below(p, 1.2, budget(100000));
  CHECK((bad.outcome == Outcome::Counterexample || bad.outcome == Outcome::ViolationBox));
  REQUIRE(bad.violation_box.has_value());  // f > 1.2 on a neighbourhood of the corner: a box proves it
  const Box& v = *bad.violation_box;
  for (double a : {v.lo[0], v.hi[0]})
    for (double c : {v.lo[1], v.hi[1]}) CHECK(a * a + c >= 1.2);
  const Result sup = bracket_sup(p, 1e-3, budget(100000));
  CHECK(sup.outcome == Outcome::Certified);
  CHECK(sup.attained <= 1.5);
  CHECK(sup.upper >= 1.5);
  CHECK(relative_width(sup.attained, sup.upper) <= 1e-3);
}

TEST_CASE("a floor attained elsewhere saves boxes and never lowers the proven bound", "[certify][bnb]") {
  // x0² + x1 has its supremum 1.5 at corners, which box centres only approach: without monotonicity the
  // run must refine towards them to attain it, while a floor of 1.5 closes the (exact) root enclosure.
  Budget plain = budget(100000);
  plain.monotonicity = false;
  const Result own = bracket_sup(toy(), 1e-4, plain);
  const Result floored = bracket_sup(toy(), 1e-4, plain, 1.5);
  CHECK(floored.boxes < own.boxes);
  CHECK(floored.upper >= 1.5);
  CHECK(own.upper >= 1.5);
  const Problem d = dependent_toy();  // sup 0.25
  // A floor above the supremum (a wrong search) stops refinement early but the bound stays proven.
  const Result bogus = bracket_sup(d, 1e-4, budget(100000), 0.3);
  CHECK(bogus.upper >= 0.25);
  CHECK(bogus.attained <= 0.25);
}

TEST_CASE("budget, time cap and unevaluable boxes end INCONCLUSIVE, never certified", "[certify][bnb]") {
  const Problem p = toy();
  const Problem d = dependent_toy();
  const Result tight = prove_below(d, 0.25 + 1e-5, budget(50));
  CHECK(tight.outcome == Outcome::Inconclusive);
  CHECK(tight.budget_exhausted);
  CHECK(tight.proven_fraction < 1.0);
  CHECK(tight.proven_fraction > 0.5);
  CHECK(tight.upper >= 0.25);
  const Result enough = prove_below(d, 0.25 + 1e-5, budget(5000));
  CHECK(enough.outcome == Outcome::Certified);
  Budget capped = budget(100000000);
  capped.max_seconds = 1e-9;
  const Result timed = prove_below(p, 1.5 + 1e-12, capped);
  CHECK(timed.outcome == Outcome::Inconclusive);
  CHECK(timed.time_capped);
  Problem broken = toy();
  broken.enclose = [](const Box&) { return BoxEnclosure{}; };  // nothing finite
  const Result none = prove_below(broken, 10.0, budget(200));
  CHECK(none.outcome == Outcome::Inconclusive);
  CHECK(std::isinf(none.upper));
  Problem nan = toy();
  nan.enclose = [](const Box&) {
    BoxEnclosure e;
    e.ok = true;
    e.value = Interval(std::numeric_limits<double>::quiet_NaN());
    return e;
  };
  CHECK(prove_below(nan, 10.0, budget(200)).outcome == Outcome::Inconclusive);
  CHECK(bracket_sup(nan, 0.1, budget(200)).outcome != Outcome::Certified);
}

TEST_CASE("mu = Iz + m3 (q3_max + c3)^2 lies in its bracket, which shrinks with the budget", "[certify][bnb]") {
  study::Study s = study::default_study();
  s.plant.params.c3 = 0.25;  // the offset enters the known supremum
  const proofs::ProofSystem sys = campaign::proof_system(s);
  const auto& pp = s.plant.params;
  const double mu = pp.Iz + pp.m3 * (s.region.q_hi[2] + pp.c3) * (s.region.q_hi[2] + pp.c3);
  const Problem p = mass_norm_problem(sys);
  const Result small = bracket_sup(p, 1e-12, budget(3));
  const Result large = bracket_sup(p, 1e-12, budget(300));
  for (const Result* r : {&small, &large}) {
    CHECK(r->attained <= mu);
    CHECK(r->upper >= mu);
  }
  CHECK(large.upper - large.attained < small.upper - small.attained);
  CHECK(relative_width(large.attained, large.upper) < 0.01);
}

TEST_CASE("results do not depend on the thread count", "[certify][bnb]") {
  const proofs::ProofSystem sys = campaign::proof_system(study::default_study());
  const Problem p = lambda_rate_problem(sys, 1);
  const Result one = bracket_sup(p, 0.01, budget(200, 1));
  const Result three = bracket_sup(p, 0.01, budget(200, 3));
  CHECK(one.boxes == three.boxes);
  CHECK(one.upper == three.upper);
  CHECK(one.attained == three.attained);
  CHECK(one.best_point == three.best_point);
  CHECK(one.open_boxes == three.open_boxes);
}

TEST_CASE("the printed M over the workspace is never certified positive definite: a certified violation box",
          "[certify][bnb]") {
  study::Study s = workspace();
  s.plant.variant = model::Variant::Printed;
  const proofs::ProofSystem sys = campaign::proof_system(s);
  CertifyConfig c;
  c.max_boxes = 2000;
  c.threads = 1;
  const std::vector<Evidence> ev = certify_obligations(sys, c, SearchedConstants{}, {}, {"C.O5.lambda_min"});
  REQUIRE(ev.size() == 1);
  const Evidence& pd = ev.front();
  REQUIRE(pd.id == "C.O5.lambda_min");
  CHECK(pd.verdict == Verdict::Fail);
  CHECK(pd.strength == Strength::Certified);
  REQUIRE(pd.counterexample.count("violation_box_lo"));
  // Independent check: λ_min of the symmetric part at the box's corners in θ1, q3 (M depends on them only).
  const auto lo = pd.counterexample.at("violation_box_lo"), hi = pd.counterexample.at("violation_box_hi");
  for (double th : {lo[0], hi[0]})
    for (double q3 : {lo[2], hi[2]}) {
      const Mat3<double> m = sys.plant.M(Vec3<double>(th, lo[1], q3));
      Eigen::SelfAdjointEigenSolver<Mat3<double>> es(0.5 * (m + m.transpose()));
      CHECK(es.eigenvalues()(0) <= 0.0);
    }
}

TEST_CASE("dV/dt < 0 over configs/workspace.toml is never certified", "[certify][bnb]") {
  const proofs::ProofSystem sys = campaign::proof_system(workspace());
  Budget b = budget(3000, 2);
  const Result r = prove_below(decrease_problem(sys), 0.0, b);
  CHECK(r.outcome != Outcome::Certified);
  // The workspace is far outside what K covers: the branch-and-bound finds a point with dV/dt >= 0.
  CHECK((r.outcome == Outcome::Counterexample || r.outcome == Outcome::ViolationBox));
  CHECK(r.attained >= 0.0);
}

TEST_CASE("the default study's mass-matrix certificates close, PASS iff certified, bad budgets are input errors",
          "[certify]") {
  const proofs::ProofSystem sys = campaign::proof_system(study::default_study());
  CertifyConfig c;
  c.max_boxes = 400;
  c.threads = 1;
  SearchedConstants searched;
  searched.mu = 315.7569;  // a searched value above the proven bound would invert the bracket
  const std::vector<std::string> matrix{"C.O5.lambda_min", "C.O5.mu", "C.O9.beta1"};
  const std::vector<Evidence> ev = certify_obligations(sys, c, searched, {}, matrix);
  REQUIRE(ev.size() == 3);
  CHECK(ev[0].id == "C.O5.lambda_min");
  CHECK(ev[0].verdict == Verdict::Pass);
  CHECK(ev[0].strength == Strength::Certified);
  CHECK(ev[1].id == "C.O5.mu");
  CHECK(ev[1].verdict == Verdict::Pass);
  CHECK(ev[1].figures.at("relative_width") <= 0.01);
  CHECK(ev[2].id == "C.O9.beta1");
  CHECK(ev[2].verdict == Verdict::Pass);
  for (const Evidence& e : ev) {
    INFO(e.id);
    if (e.verdict != Verdict::Pass) CHECK(e.strength != Strength::Certified);
    if (e.verdict == Verdict::Pass) CHECK(e.strength == Strength::Certified);
  }
  SearchedConstants wrong = searched;
  wrong.mu = 400.0;  // attained above the proven bound: the bracket is inverted, never PASS
  const std::vector<Evidence> inv = certify_obligations(sys, c, wrong, {}, {"C.O5.mu"});
  CHECK(inv.at(0).verdict == Verdict::Inconclusive);
  CertifyConfig bad = c;
  bad.max_boxes = 0;
  CHECK_THROWS_AS(certify_obligations(sys, bad, searched, {}, matrix), InputError);
  CHECK_THROWS_AS(certify_obligations(sys, c, searched, {}, {"C.O5.nonsense"}), InputError);
  try {
    study::parse_study("[certify]\nconstant_tolerance = 0.0\n", "bad.toml");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("certify.constant_tolerance") != std::string::npos);
  }
}
