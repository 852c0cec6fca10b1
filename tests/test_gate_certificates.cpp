// The gate on certificates: a required certificate passes only when PASS and certified (INCONCLUSIVE fails
// it even with --allow-inconclusive, a missing one fails), a certified violation fails whether required or
// not, an undecided certificate nobody requires makes no case, and --quick (no certificates) is said. A step
// of collect() that throws fails closed.
#include <catch2/catch.hpp>

#include <algorithm>

#include "campaign/guarded_group.hpp"
#include "certify/certificate_registry.hpp"
#include "common/errors.hpp"
#include "gate/certificates_text.hpp"
#include "gate/gate.hpp"
#include "gate/gate_text.hpp"
#include "test_report_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::campaign;
using namespace afsmc::gate;

namespace {

Evidence* cert(Results& r, const std::string& id) {
  for (auto& e : r.group("certificates")->items)
    if (e.id == id) return &e;
  return nullptr;
}

const GateCase* find_case(const GateOutcome& g, const std::string& name) {
  const auto it = std::find_if(g.cases.begin(), g.cases.end(), [&](const GateCase& c) { return c.name == name; });
  return it == g.cases.end() ? nullptr : &*it;
}

}  // namespace

TEST_CASE("required certificates: certified passes, anything else fails, allowed INCONCLUSIVE or not", "[gate]") {
  Results r = test::results();
  GateOptions allow;
  allow.allow_inconclusive = true;
  const GateOutcome ok = judge_gate(r, {});
  CHECK(ok.pass());
  REQUIRE(find_case(ok, "C.O9.beta2"));
  CHECK(find_case(ok, "C.O9.beta2")->verdict == Verdict::Pass);
  CHECK(find_case(ok, "C.O9.beta2")->strength == "certified");
  CHECK_FALSE(find_case(ok, "C.O10.decrease"));  // undecided, not required: no case

  SECTION("a PASS that is only searched does not meet the requirement") {
    cert(r, "C.O9.beta2")->strength = Strength::Searched;
    const GateOutcome g = judge_gate(r, allow);
    CHECK_FALSE(g.pass());
    CHECK(find_case(g, "C.O9.beta2")->verdict == Verdict::Fail);
  }
  SECTION("an INCONCLUSIVE required certificate fails even with --allow-inconclusive") {
    r.study.gate.require_certified.push_back("C.O10.decrease");  // not closed in the fixture
    const GateOutcome g = judge_gate(r, allow);
    CHECK_FALSE(g.pass());
    REQUIRE(find_case(g, "C.O10.decrease"));
    CHECK(find_case(g, "C.O10.decrease")->verdict == Verdict::Fail);
    CHECK_THAT(find_case(g, "C.O10.decrease")->figure, Catch::Contains("50 % of the volume closed by enclosures"));
  }
  SECTION("a required certificate that did not run fails") {
    r.group("certificates")->items.erase(r.group("certificates")->items.begin());  // C.O5.lambda_min
    const GateOutcome g = judge_gate(r, allow);
    CHECK_FALSE(g.pass());
    REQUIRE(find_case(g, "C.O5.lambda_min"));
    CHECK_THAT(find_case(g, "C.O5.lambda_min")->figure, Catch::Contains("not run"));
  }
  SECTION("a certified violation fails the gate whether required or not") {
    Evidence* e = cert(r, "C.O9.bound");
    e->verdict = Verdict::Fail;
    e->strength = Strength::Certified;
    e->counterexample["violation_box_lo"] = {0.0};
    const GateOutcome g = judge_gate(r, {});
    CHECK_FALSE(g.pass());
    CHECK(find_case(g, "C.O9.bound")->verdict == Verdict::Fail);
    CHECK_THAT(find_case(g, "C.O9.bound")->figure, Catch::Contains("certified violation box"));
  }
  SECTION("nothing required: every certificate may stay open") {
    r.study.gate.require_certified.clear();
    for (auto& e : r.group("certificates")->items) e.verdict = Verdict::Inconclusive;
    CHECK(judge_gate(r, {}).pass());
  }
}

TEST_CASE("quick mode runs no certificates: no case, and the summary says so", "[gate]") {
  Results r = test::results();
  r.groups.erase(
      std::remove_if(r.groups.begin(), r.groups.end(), [](const EvidenceGroup& g) { return g.key == "certificates"; }),
      r.groups.end());
  r.repro.quick = true;
  const GateOutcome g = judge_gate(r, {});
  CHECK(g.pass());
  CHECK(std::none_of(g.cases.begin(), g.cases.end(), [](const GateCase& c) { return c.suite == "certificates"; }));
  CHECK_THAT(gate_summary_markdown(g, r), Catch::Contains("not run (--quick"));
  // Without --quick the same results fail: the required certificates are missing.
  r.repro.quick = false;
  CHECK_FALSE(judge_gate(r, {}).pass());
}

TEST_CASE("the certificates sentence names what is certified and what is not", "[gate]") {
  const Results r = test::results();
  const std::string s = certificates_sentence(r);
  CHECK_THAT(s,
             Catch::Contains(
                 "certified C.O5.lambda_min, C.O5.mu, C.O9.beta1, C.O9.beta2, C.O9.bound, C.O10.adequacy, R.reaching"));
  CHECK_THAT(s, Catch::Contains(
                    "not certified: C.O10.decrease INCONCLUSIVE (searched): 50 % of the volume closed by enclosures"));
}

TEST_CASE("require_certified ids are checked: unknown and duplicate ids are bad input naming the entry", "[gate]") {
  CHECK_NOTHROW(certify::validate_certificate_ids({"C.O5.mu", "C.O10.decrease"}, "gate.require_certified"));
  try {
    certify::validate_certificate_ids({"C.O5.mu", "C.O5.nu"}, "gate.require_certified");
    FAIL("accepted an unknown id");
  } catch (const InputError& e) {
    CHECK(e.field() == "gate.require_certified[1]");
  }
  try {
    certify::validate_certificate_ids({"C.O5.mu", "C.O5.mu"}, "--require-certified");
    FAIL("accepted a duplicate id");
  } catch (const InputError& e) {
    CHECK(e.field() == "--require-certified[1]");
  }
}

TEST_CASE("a step that throws becomes INCONCLUSIVE evidence and fails the gate, bad input still throws",
          "[gate][fault]") {
  const EvidenceGroup g =
      guarded_group("obligations", "Proof obligations", true, []() -> EvidenceGroup { throw std::bad_alloc(); });
  REQUIRE(g.items.size() == 1);
  CHECK(g.items[0].verdict == Verdict::Inconclusive);
  CHECK(g.items[0].id == "obligations.error");
  CHECK_THAT(g.items[0].notes.at(0), Catch::Contains("the step threw"));
  Results r = test::results();
  *r.group("obligations") = g;
  CHECK(judge_gate(r, {}).exit_code() == 1);
  CHECK_THROWS_AS(
      guarded_group("obligations", "t", true, []() -> EvidenceGroup { throw InputError("proof.starts", "bad"); }),
      InputError);
  CHECK(guarded_group("x", "t", true, [] { return EvidenceGroup{"x", "t", true, {}}; }).items.empty());
}
