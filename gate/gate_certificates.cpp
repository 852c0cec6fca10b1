// How the gate judges the certificates (gate_certificates.hpp).
#include "gate/gate_certificates.hpp"

#include <algorithm>

#include "campaign/groups.hpp"
#include "common/evidence_text.hpp"
#include "common/text_format.hpp"
#include "gate/certificates_text.hpp"

namespace afsmc::gate {

bool corrected_argument_supersedes_eq9(const campaign::Results& r) {
  const campaign::EvidenceGroup* g = r.group(campaign::groups::kCertificates);
  if (!g) return false;
  bool bound = false, decrease = false;
  for (const auto& e : g->items) {
    if (e.id == "C.O9.bound.robust") bound = campaign::is_certified_pass(e);
    if (e.id == "C.O10.decrease") {
      const auto it = e.figures.find("composition.robust");
      decrease = campaign::is_certified_pass(e) && it != e.figures.end() && it->second == 1.0;
    }
  }
  return bound && decrease;
}

std::string eq9_superseded_text() {
  return "superseded: the printed (9) has no disturbance or model-error term and fails on this region (an erratum, "
         "see Errata); the corrected (9') is certified (C.O9.bound.robust) and the decrease of V from (9'), (10') "
         "(C.O10.decrease)";
}

std::vector<GateCase> certificate_cases(const campaign::Results& r) {
  std::vector<GateCase> out;
  const campaign::EvidenceGroup* g = r.group(campaign::groups::kCertificates);
  if (!g && r.repro.quick) return out;  // --quick skips them: the summary says so
  const std::vector<std::string>& required = r.study.gate.require_certified;
  auto is_required = [&](const std::string& id) {
    return std::find(required.begin(), required.end(), id) != required.end();
  };
  for (const std::string& id : required) {
    const bool present =
        g && std::any_of(g->items.begin(), g->items.end(), [&](const Evidence& e) { return e.id == id; });
    if (present) continue;
    GateCase c{campaign::groups::kCertificates,
               id,
               Verdict::Fail,
               "required by [gate] require_certified but not run",
               "certificate " + id + " is required (gate.require_certified) and produced no evidence\n",
               "certified-enclosures",
               "none",
               campaign::certificate_scope("")};
    out.push_back(std::move(c));
  }
  if (!g) return out;
  for (const auto& e : g->items) {
    const bool req = is_required(e.id);
    if (!req && e.verdict == Verdict::Inconclusive) continue;
    GateCase c;
    c.suite = campaign::groups::kCertificates;
    c.name = e.id;
    c.verdict = req ? (campaign::is_certified_pass(e) ? Verdict::Pass : Verdict::Fail) : e.verdict;
    c.figure = (req ? "required certified; " : "") + certificate_outcome(e) + "; " + key_figure(e);
    if (e.id == "C.O9.bound" && c.verdict != Verdict::Pass && corrected_argument_supersedes_eq9(r)) {
      c.verdict = Verdict::Pass;
      c.figure = eq9_superseded_text() + "; the printed form: " + c.figure;
      c.details += eq9_superseded_text() + "\n";
    }
    // Why it decided nothing: the engine's last word (a budget stop, a set that does not fit the region, ...).
    if (e.verdict == Verdict::Inconclusive && !e.notes.empty()) c.figure += " (" + e.notes.back() + ")";
    c.details = evidence_details(e) + "\n";
    c.anchor = "certified-enclosures";
    c.strength = to_string(e.strength);
    c.scope = campaign::certificate_scope(e.id);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace afsmc::gate
