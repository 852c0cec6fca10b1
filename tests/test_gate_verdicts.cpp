// The gate on hand-made results: one case per obligation and property group, exit codes for PASS, FAIL,
// INCONCLUSIVE (with and without --allow-inconclusive) and baseline regressions, bad baseline files as
// bad input, and well-formed JUnit XML.
#include <catch2/catch.hpp>

#include <set>

#include "common/errors.hpp"
#include "gate/baseline.hpp"
#include "gate/gate.hpp"
#include "gate/gate_text.hpp"
#include "test_report_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::campaign;
using namespace afsmc::gate;

namespace {

// A small XML well-formedness check: balanced, properly nested tags, quoted attributes, '&' only in
// entities, no '<' in text. Returns "" when well formed, else what is wrong.
std::string xml_problem(const std::string& x) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  if (x.rfind("<?xml", 0) == 0) i = x.find("?>") + 2;
  while (i < x.size()) {
    if (x[i] == '<') {
      const auto end = x.find('>', i);
      if (end == std::string::npos) return "unterminated tag";
      std::string tag = x.substr(i + 1, end - i - 1);
      // attribute values must be quoted and contain no raw '<' or '&' outside entities
      int quotes = 0;
      for (char c : tag) quotes += c == '"';
      if (quotes % 2) return "unbalanced quotes in <" + tag + ">";
      if (tag.find('<') != std::string::npos) return "'<' inside a tag";
      if (!tag.empty() && tag[0] == '/') {
        const std::string name = tag.substr(1);
        if (stack.empty() || stack.back() != name) return "mismatched </" + name + ">";
        stack.pop_back();
      } else if (!tag.empty() && tag.back() == '/') {
        // self-closing
      } else {
        stack.push_back(tag.substr(0, tag.find(' ')));
      }
      i = end + 1;
    } else {
      if (x[i] == '&') {
        const auto semi = x.find(';', i);
        const std::string ent = x.substr(i, semi - i + 1);
        static const std::set<std::string> ok{"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"};
        if (!ok.count(ent)) return "bad entity " + ent;
      }
      if (x[i] == '>') return "raw '>' in text";
      ++i;
    }
  }
  return stack.empty() ? "" : "unclosed <" + stack.back() + ">";
}

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t p = text.find(part); p != std::string::npos; p = text.find(part, p + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("the well-formedness checker itself rejects broken XML", "[gate]") {
  CHECK(xml_problem("<a><b/></a>").empty());
  CHECK_FALSE(xml_problem("<a><b></a>").empty());
  CHECK_FALSE(xml_problem("<a>x & y</a>").empty());
  CHECK_FALSE(xml_problem("<a t=\"x>y</a>").empty());
}

TEST_CASE("one gate case per obligation and per property group", "[gate]") {
  const auto r = test::results();
  const auto cases = gate_cases(r);
  std::vector<std::string> obligations, properties;
  for (const auto& c : cases) {
    if (c.suite == "obligations") obligations.push_back(c.name);
    if (c.suite == "properties") properties.push_back(c.name);
  }
  CHECK(obligations == std::vector<std::string>{"O5", "O6", "O7", "O8", "O9", "O10"});
  CHECK(properties == std::vector<std::string>{"P.model", "P.fuzzy", "P.law"});
  // Not gated: the printed reference model FAILs but is no case.
  for (const auto& c : cases) CHECK(c.name.find("reference") == std::string::npos);
}

TEST_CASE("gate exit codes: PASS 0, FAIL 1, INCONCLUSIVE 1 unless allowed", "[gate]") {
  CHECK(judge_gate(test::results(Verdict::Pass), {}).exit_code() == 0);
  const auto failed = judge_gate(test::results(Verdict::Fail), {});
  CHECK(failed.exit_code() == 1);
  CHECK(failed.failed == 1);
  // O10.adequacy INCONCLUSIVE with no certificate that could decide it.
  const auto inconclusive = test::without_certificate(test::results(Verdict::Inconclusive), "C.O10.adequacy");
  CHECK(judge_gate(inconclusive, {}).exit_code() == 1);
  GateOptions allow;
  allow.allow_inconclusive = true;
  CHECK(judge_gate(inconclusive, allow).exit_code() == 0);
  CHECK(judge_gate(test::results(Verdict::Fail), allow).exit_code() ==
        1);  // allowing INCONCLUSIVE is not allowing FAIL
}

TEST_CASE("a gating group without evidence is INCONCLUSIVE, never a pass", "[gate]") {
  auto r = test::results();
  r.group("properties")->items.clear();
  const auto g = judge_gate(r, {});
  CHECK(g.inconclusive == 1);
  CHECK(g.exit_code() == 1);
  r.groups.clear();
  CHECK(overall_gating(r) == Verdict::Inconclusive);
}

TEST_CASE("baseline: equal metrics pass, a regression beyond tolerance fails", "[gate]") {
  auto r = test::results();
  const Baseline b = make_baseline(r);
  REQUIRE_FALSE(b.metrics.empty());
  GateOptions o;
  o.baseline = &b;
  CHECK(judge_gate(r, o).exit_code() == 0);

  auto worse = r;
  worse.runs[0].metrics.joint[0].iae *= 1.05;  // within the 10 % tolerance
  CHECK(judge_gate(worse, o).exit_code() == 0);
  worse.runs[0].metrics.joint[0].iae = r.runs[0].metrics.joint[0].iae * 1.5;
  const auto g = judge_gate(worse, o);
  CHECK(g.exit_code() == 1);
  CHECK(g.failed == 1);
  auto better = r;
  better.runs[0].metrics.joint[2].peak_torque = 1.0;
  CHECK(judge_gate(better, o).exit_code() == 0);

  auto unsettled = r;  // settling time that becomes undefined is a regression
  unsettled.runs[0].metrics.joint[1].settling_time = std::nan("");
  CHECK(judge_gate(unsettled, o).exit_code() == 1);
  auto renamed = r;  // a metric the run no longer measures cannot be compared: INCONCLUSIVE
  renamed.runs[0].scenario = "other";
  const auto gr = judge_gate(renamed, o);
  CHECK(gr.inconclusive > 0);
  CHECK(gr.exit_code() == 1);
}

TEST_CASE("baseline JSON round trip and strict parsing (bad file = bad input)", "[gate]") {
  const auto r = test::results();
  const Baseline b = make_baseline(r);
  const Baseline back = parse_baseline(baseline_to_json(b), "b.json");
  REQUIRE(back.metrics.size() == b.metrics.size());
  for (std::size_t i = 0; i < b.metrics.size(); ++i) {
    CHECK(back.metrics[i].name == b.metrics[i].name);
    CHECK((back.metrics[i].value == b.metrics[i].value ||
           (std::isnan(back.metrics[i].value) && std::isnan(b.metrics[i].value))));
  }
  CHECK_THROWS_AS(parse_baseline("not json", "b.json"), InputError);
  CHECK_THROWS_AS(parse_baseline("{}", "b.json"), InputError);
  CHECK_THROWS_AS(parse_baseline(R"({"format":"other","format_version":1,"study":"x","metrics":[]})", "b.json"),
                  InputError);
  CHECK_THROWS_AS(parse_baseline(R"({"format":"afsmc-baseline","format_version":1,"study":"x")"
                                 R"(,"metrics":[{"name":"a","value":1,"rel_tol":-1,"abs_tol":0}]})",
                                 "b.json"),
                  InputError);
  CHECK_THROWS_AS(parse_baseline(R"({"format":"afsmc-baseline","format_version":1,"study":"x")"
                                 R"(,"metrics":[{"name":"a","value":"big","rel_tol":0,"abs_tol":0}]})",
                                 "b.json"),
                  InputError);
  CHECK_THROWS_AS(parse_baseline(R"({"format":"afsmc-baseline","format_version":1,"study":"x")"
                                 R"(,"metrics":[{"name":"a","value":1,"rel_tol":0,"abs_tol":0},)"
                                 R"({"name":"a","value":1,"rel_tol":0,"abs_tol":0}]})",
                                 "b.json"),
                  InputError);
  try {
    parse_baseline(R"({"format":"afsmc-baseline","format_version":1,"study":"x")"
                   R"(,"metrics":[{"name":"a","rel_tol":0,"abs_tol":0}]})",
                   "b.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.field() == "b.json:$.metrics[0].value");
  }
  CHECK_THROWS_AS(load_baseline("/nonexistent/baseline.json"), InputError);
}

TEST_CASE("JUnit XML is well formed, escapes, and has one test case per obligation", "[gate]") {
  auto r = test::results(Verdict::Fail);
  r.group("obligations")->items.back().notes.push_back("worst at <q> & \"qd\" 'x' \x01");
  r.study_name = "a&b";
  const auto g = judge_gate(r, {});
  const std::string x = junit_xml(g, r);
  INFO(x);
  CHECK(xml_problem(x).empty());
  CHECK(count_of(x, "<testcase classname=\"afsmc.obligations\"") == 6);
  CHECK(count_of(x, "<testcase ") == g.cases.size());
  CHECK(count_of(x, "<failure ") == 1);
  CHECK(x.find("name=\"afsmc gate: a&amp;b\"") != std::string::npos);
  CHECK(x.find("&lt;q&gt; &amp; &quot;qd&quot; &apos;x&apos;") != std::string::npos);

  GateOptions allow;
  allow.allow_inconclusive = true;
  const auto undecided = test::without_certificate(test::results(Verdict::Inconclusive), "C.O10.adequacy");
  const auto gi = judge_gate(undecided, allow);
  const std::string xi = junit_xml(gi, r);
  CHECK(xml_problem(xi).empty());
  CHECK(count_of(xi, "<skipped ") == 1);
  CHECK(count_of(junit_xml(judge_gate(undecided, {}), r), "<error ") == 1);
}

TEST_CASE("a certified PASS of the same condition decides a search that ended INCONCLUSIVE, and says so", "[gate]") {
  // The fixture's O10.adequacy search is INCONCLUSIVE; C.O10.adequacy PASSed certified.
  const auto r = test::results(Verdict::Inconclusive);
  auto o10 = [](const GateOutcome& g) {
    for (const auto& c : g.cases)
      if (c.name == "O10") return c;
    FAIL("no O10 case");
    return GateCase{};
  };
  const GateOutcome decided = judge_gate(r, {});
  CHECK(decided.exit_code() == 0);
  CHECK(o10(decided).verdict == Verdict::Pass);
  CHECK(o10(decided).figure.find("decided PASS by the certified C.O10.adequacy") != std::string::npos);
  CHECK(o10(decided).strength.find("decided by certificate (C.O10.adequacy)") != std::string::npos);

  // Not decided: the certificate missing, not certified, or not PASS.
  CHECK(o10(judge_gate(test::without_certificate(r, "C.O10.adequacy"), {})).verdict == Verdict::Inconclusive);
  auto open = r;
  for (auto& e : open.group("certificates")->items)
    if (e.id == "C.O10.adequacy") e.strength = Strength::Searched;
  CHECK(o10(judge_gate(open, {})).verdict == Verdict::Inconclusive);
  // A search that found a violation is never overruled.
  CHECK(o10(judge_gate(test::results(Verdict::Fail), {})).verdict == Verdict::Fail);

  // Quick mode (no certificates): stricter, and the case says which certificate would decide it.
  auto quick = r;
  quick.repro.quick = true;
  quick.groups.erase(std::remove_if(quick.groups.begin(), quick.groups.end(),
                                    [](const EvidenceGroup& g) { return g.key == "certificates"; }),
                     quick.groups.end());
  const GateCase q = o10(judge_gate(quick, {}));
  CHECK(q.verdict == Verdict::Inconclusive);
  CHECK(q.figure.find("the full gate would decide this case by C.O10.adequacy") != std::string::npos);
}

TEST_CASE("the gate summary lists what did not pass", "[gate]") {
  const auto r = test::results(Verdict::Fail);
  const std::string m = gate_summary_markdown(judge_gate(r, {}), r);
  CHECK(m.rfind("## afsmc gate: FAIL", 0) == 0);
  // The headline names the failing case before what the argument rests on.
  const std::string headline = m.substr(0, m.find('\n'));
  INFO(headline);
  CHECK(headline.find("not passing: ") != std::string::npos);
  CHECK(headline.find(" FAIL;") != std::string::npos);
  CHECK(m.find("### Not passing") != std::string::npos);
  CHECK(m.find("`O10`") != std::string::npos);
  const auto ok = test::results(Verdict::Pass);
  const std::string p = gate_summary_markdown(judge_gate(ok, {}), ok);
  CHECK(p.rfind("## afsmc gate: PASS", 0) == 0);
  CHECK(p.substr(0, p.find('\n')).find("not passing") == std::string::npos);
  CHECK(p.find("### Not passing") == std::string::npos);
}
