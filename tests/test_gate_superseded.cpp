// The printed eq. (9) on a region with a force (gate/certificates_text.hpp): its gate cases (obligation O9,
// certificate C.O9.bound) are superseded only when the corrected argument is certified: (9') and the decrease
// composed from (9'), (10'). Anything less leaves them failing.
#include <catch2/catch.hpp>

#include "gate/gate.hpp"
#include "study/load.hpp"
#include "test_report_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::campaign;
using namespace afsmc::gate;

namespace {

Evidence evidence(const std::string& id, Verdict v, Strength s) {
  Evidence e = test::judged(id, "eq. (9)", v, s);
  e.worst = 1.0;
  return e;
}

Results robust_results(Verdict robust_bound, bool composed_robust, Verdict beta1 = Verdict::Pass) {
  Results r;
  r.study = study::default_study();
  r.study.region.fext_max = Vec3<double>(5.0, 10.0, 5.0);
  r.study.gate.require_certified = {"C.O9.bound", "C.O10.decrease"};
  r.groups.push_back(
      {"obligations",
       "obligations",
       true,
       {evidence("O9.bound", Verdict::Fail, Strength::Searched), evidence("O9.beta1", beta1, Strength::Searched)}});
  Evidence decrease = evidence("C.O10.decrease", Verdict::Pass, Strength::Certified);
  if (composed_robust) decrease.figures["composition.robust"] = 1.0;
  r.groups.push_back({"certificates",
                      "certificates",
                      false,
                      {evidence("C.O9.bound", Verdict::Fail, Strength::Certified),
                       evidence("C.O9.bound.robust", robust_bound, Strength::Certified), decrease}});
  return r;
}

const GateCase& superseded_case(const GateOutcome& g, const std::string& name) {
  for (const auto& c : g.cases)
    if (c.name == name) return c;
  FAIL("no case " << name);
  return g.cases.front();
}

}  // namespace

TEST_CASE("The certified corrected argument supersedes the printed eq. (9) at the gate, and says so", "[gate]") {
  const Results r = robust_results(Verdict::Pass, true);
  const GateOutcome g = judge_gate(r, GateOptions{});
  CHECK(g.pass());
  CHECK(gate_verdict(r) == Verdict::Pass);
  CHECK(superseded_case(g, "O9").figure.find("superseded") == 0);
  CHECK(superseded_case(g, "C.O9.bound").figure.find("superseded") == 0);
}

TEST_CASE("Without the certified corrected argument the printed eq. (9) still fails the gate", "[gate]") {
  SECTION("(9') not certified") { CHECK_FALSE(judge_gate(robust_results(Verdict::Inconclusive, true), {}).pass()); }
  SECTION("the decrease not composed from (9'), (10')") {
    CHECK_FALSE(judge_gate(robust_results(Verdict::Pass, false), {}).pass());
  }
  SECTION("another failing part of O9 is not the printed bound's") {
    const GateOutcome g = judge_gate(robust_results(Verdict::Pass, true, Verdict::Fail), {});
    CHECK(superseded_case(g, "O9").verdict == Verdict::Fail);
    CHECK_FALSE(g.pass());
  }
}
