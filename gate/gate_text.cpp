// The gate's verdict rendered (gate_text.hpp).
#include "gate/gate_text.hpp"

#include <algorithm>
#include <map>

#include "common/evidence_text.hpp"
#include "common/text_format.hpp"
#include "gate/certificates_text.hpp"
#include "gate/scope.hpp"

namespace afsmc::gate {

namespace {

std::string verdict_word(Verdict v, bool allow_inconclusive) {
  if (v == Verdict::Inconclusive && allow_inconclusive) return "INCONCLUSIVE (allowed)";
  return to_string(v);
}

}  // namespace

std::string junit_xml(const GateOutcome& g, const campaign::Results& r) {
  std::vector<std::string> suites;
  for (const auto& c : g.cases)
    if (std::find(suites.begin(), suites.end(), c.suite) == suites.end()) suites.push_back(c.suite);
  int failures = 0, errors = 0, skipped = 0;
  for (const auto& c : g.cases) {
    if (c.verdict == Verdict::Fail) ++failures;
    else if (c.verdict == Verdict::Inconclusive) (g.allow_inconclusive ? skipped : errors) += 1;
  }
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"afsmc gate: " + xml_escape(r.study_name) + "\" tests=\"" + std::to_string(g.cases.size()) +
       "\" failures=\"" + std::to_string(failures) + "\" errors=\"" + std::to_string(errors) + "\" skipped=\"" +
       std::to_string(skipped) + "\">\n";
  for (const auto& s : suites) {
    int n = 0, f = 0, e = 0, k = 0;
    for (const auto& c : g.cases) {
      if (c.suite != s) continue;
      ++n;
      if (c.verdict == Verdict::Fail) ++f;
      else if (c.verdict == Verdict::Inconclusive) (g.allow_inconclusive ? k : e) += 1;
    }
    x += "  <testsuite name=\"" + xml_escape(s) + "\" tests=\"" + std::to_string(n) + "\" failures=\"" +
         std::to_string(f) + "\" errors=\"" + std::to_string(e) + "\" skipped=\"" + std::to_string(k) + "\">\n";
    for (const auto& c : g.cases) {
      if (c.suite != s) continue;
      x += "    <testcase classname=\"afsmc." + xml_escape(s) + "\" name=\"" + xml_escape(c.name) + "\">\n";
      x += "      <properties><property name=\"strength\" value=\"" + xml_escape(c.strength) +
           "\"/><property name=\"scope\" value=\"" + xml_escape(c.scope) + "\"/></properties>\n";
      const std::string msg = xml_escape("[" + c.strength + "; " + c.scope + "] " + c.figure);
      if (c.verdict == Verdict::Fail) {
        x += "      <failure type=\"FAIL\" message=\"" + msg + "\">" + xml_escape(c.details) + "</failure>\n";
      } else if (c.verdict == Verdict::Inconclusive) {
        if (g.allow_inconclusive) x += "      <skipped message=\"INCONCLUSIVE (allowed): " + msg + "\"/>\n";
        else x += "      <error type=\"INCONCLUSIVE\" message=\"" + msg + "\">" + xml_escape(c.details) + "</error>\n";
      }
      x += "      <system-out>" + xml_escape("strength: " + c.strength + "\nscope: " + c.scope + "\n" + c.details) +
           "</system-out>\n";
      x += "    </testcase>\n";
    }
    x += "  </testsuite>\n";
  }
  x += "</testsuites>\n";
  return x;
}

std::string gate_summary_markdown(const GateOutcome& g, const campaign::Results& r) {
  std::string m;
  const bool certified = argument_strength(r) == Strength::Certified;
  // A failing gate names what fails first: "FAIL (stability argument certified)" alone reads as if the
  // certificates had decided it when a required one is INCONCLUSIVE.
  std::string failing;
  int shown = 0, more = 0;
  for (const auto& c : g.cases) {
    const bool bad = c.verdict == Verdict::Fail || (c.verdict == Verdict::Inconclusive && !g.allow_inconclusive);
    if (!bad) continue;
    if (shown < 3) failing += std::string(shown++ ? ", " : "") + c.name + " " + to_string(c.verdict);
    else ++more;
  }
  if (more > 0) failing += " and " + std::to_string(more) + " more";
  m += "## afsmc gate: " + std::string(g.pass() ? "PASS" : "FAIL") + " (" +
       (failing.empty() ? "" : "not passing: " + failing + "; ") +
       (certified ? "stability argument certified" : "searched, not certified") + ")\n\n";
  m += "Over the region " + md_escape(region_line(r.study)) + ". The stability argument's verdict rests on " +
       (certified ? "sound interval enclosures (its conditions certified, its identities checked pointwise)"
                  : "local search and sampling: no counterexample found, not a proof") +
       "; the paper's own statements are judged in the stability report, not here. " + certificates_sentence(r) +
       "\n\n";
  m += "Study " + md_code(r.study_name) + " (configuration hash " + md_code(r.repro.config_hash) + "): controller " +
       md_code(r.controller) + ", law " + md_code(r.law) + ", switching " + md_code(r.switching) + ", plant " +
       md_code(r.plant_variant) + ", nominal model " + md_code(r.nominal_variant) +
       (r.repro.quick ? ". Quick mode." : ".") + "\n\n";
  m += std::to_string(g.cases.size()) + " cases: " + std::to_string(g.passed) + " PASS, " + std::to_string(g.failed) +
       " FAIL, " + std::to_string(g.inconclusive) + " INCONCLUSIVE" +
       (g.inconclusive ? (g.allow_inconclusive ? " (allowed)" : " (not allowed)") : "") +
       (g.has_baseline ? "; compared with a baseline" : "; no baseline") + ".\n\n";
  auto row = [&](const GateCase& c) {
    return "| " + md_escape(c.suite) + " | " + md_code(c.name) + " | **" +
           verdict_word(c.verdict, g.allow_inconclusive) + "** | " + md_escape(c.strength) + " | " +
           md_escape(c.scope) + " | " + md_escape(c.figure) + " |\n";
  };
  const std::string head =
      "| suite | case | verdict | strength | scope | key figure |\n| --- | --- | --- | --- | --- | --- |\n";
  std::string bad;
  for (const auto& c : g.cases)
    if (c.verdict != Verdict::Pass) bad += row(c);
  if (!bad.empty()) m += "### Not passing\n\n" + head + bad + "\n";
  m += "<details><summary>All " + std::to_string(g.cases.size()) + " cases</summary>\n\n" + head;
  for (const auto& c : g.cases) m += row(c);
  m += "\n</details>\n";
  return m;
}

}  // namespace afsmc::gate
