#include "gate/gate.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "campaign/groups.hpp"
#include "common/evidence_text.hpp"
#include "common/text_format.hpp"
#include "gate/certificates_text.hpp"
#include "gate/gate_certificates.hpp"
#include "gate/scope.hpp"

namespace afsmc::gate {
namespace {

std::string suite_of(const std::string& group_key) {
  if (group_key.rfind("model.", 0) == 0) return "model";
  return group_key;
}

// The worst evidence of a case: the first FAIL, else the first INCONCLUSIVE, else the first.
const Evidence* worst_of(const std::vector<const Evidence*>& ev) {
  for (const Evidence* e : ev)
    if (e->verdict == Verdict::Fail) return e;
  for (const Evidence* e : ev)
    if (e->verdict == Verdict::Inconclusive) return e;
  return ev.empty() ? nullptr : ev.front();
}

void count(GateOutcome& g, Verdict v) {
  if (v == Verdict::Pass) ++g.passed;
  else if (v == Verdict::Fail) ++g.failed;
  else ++g.inconclusive;
}

std::string group_scope(const std::string& group_key) {
  if (group_key.rfind("model.", 0) == 0) return "the region's (q, q_dot) box";
  if (group_key == campaign::groups::kObligations || group_key == campaign::groups::kProperties)
    return "the study's region";
  if (group_key == campaign::groups::kScenarios) return "the scenario's run";
  if (group_key == campaign::groups::kMonteCarlo) return "the Monte Carlo runs";
  return group_key;
}

// The certificates that prove, over the same region and sliding domain, the condition an obligation's search
// checks (certify/certify.hpp): where the search ends INCONCLUSIVE, their certified PASS decides it.
std::vector<std::string> deciding_certificates(const std::string& evidence_id) {
  if (evidence_id == "O5.positive_definite") return {"C.O5.lambda_min", "C.O5.mu"};
  if (evidence_id == "O9.bound") return {"C.O9.bound"};  // with the proven constants (x 1 + certify.constant_slack)
  if (evidence_id == "O10.adequacy") return {"C.O10.adequacy"};
  if (evidence_id == "O10.decrease") return {"C.O10.decrease"};
  // dV/dt < 0 everywhere implies it where (10) holds; (10) at scale 1 is a scale that satisfies (10).
  if (evidence_id == "O10.soundness") return {"C.O10.decrease"};
  if (evidence_id == "O10.gain_scale") return {"C.O10.adequacy"};
  return {};
}

const Evidence* find_evidence(const campaign::EvidenceGroup* g, const std::string& id) {
  if (!g) return nullptr;
  for (const auto& e : g->items)
    if (e.id == id) return &e;
  return nullptr;
}

// An obligation case whose searches ended INCONCLUSIVE (and none FAILed): decided PASS when every INCONCLUSIVE
// evidence has certificates that PASSed certified; the case says which. In --quick (no certificates) it says
// which certificates the full gate would consult.
void decide_by_certificates(const campaign::Results& r, const std::vector<const Evidence*>& ev, GateCase& c) {
  if (c.verdict != Verdict::Inconclusive) return;
  const campaign::EvidenceGroup* certs = r.group(campaign::groups::kCertificates);
  std::vector<std::string> used;
  bool decided = true;
  for (const Evidence* e : ev) {
    if (e->verdict == Verdict::Pass) continue;
    const std::vector<std::string> ids = deciding_certificates(e->id);
    if (ids.empty()) decided = false;
    for (const std::string& id : ids) {
      const Evidence* cert = find_evidence(certs, id);
      if (!(cert && cert->verdict == Verdict::Pass && cert->strength == Strength::Certified)) decided = false;
      if (std::find(used.begin(), used.end(), id) == used.end()) used.push_back(id);
    }
  }
  std::string ids;
  for (const auto& id : used) ids.append(ids.empty() ? "" : ", ").append(id);
  if (!certs) {
    if (!used.empty())
      c.figure += " [searched only: the full gate would decide this case by " + ids + " where certified]";
    return;
  }
  if (!decided || used.empty()) return;
  c.verdict = Verdict::Pass;
  c.strength += "; decided by certificate (" + ids + ")";
  c.figure =
      "searched INCONCLUSIVE, decided PASS by the certified " + ids + " (same condition, same region); " + c.figure;
  c.details += "decided by certificate: the search could not decide this case; " + ids +
               " PASSed with strength certified over the same region\n";
}

// The obligation case whose only failing evidence is the printed eq. (9) (O9.bound), on a region where the
// corrected argument is certified (certificates_text.hpp): superseded, PASS, and it says so. With --quick (no
// certificates) it stays as searched and says what the full gate would consult.
void supersede_printed_eq9(const campaign::Results& r, const std::vector<const Evidence*>& ev, GateCase& c) {
  if (c.verdict == Verdict::Pass) return;
  for (const Evidence* e : ev)
    if (e->verdict != Verdict::Pass && e->id != "O9.bound") return;
  if (!r.group(campaign::groups::kCertificates)) {
    if (r.study.region.fext_max.maxCoeff() > 0 || r.study.region.parameter_deviation > 0)
      c.figure +=
          " [the printed (9) has no disturbance or model-error term; the full gate consults the corrected "
          "(9') where certified]";
    return;
  }
  if (!corrected_argument_supersedes_eq9(r)) return;
  c.verdict = Verdict::Pass;
  c.strength += "; superseded by the corrected argument (certified)";
  c.figure = eq9_superseded_text() + "; the printed (9), searched: " + c.figure;
  c.details += eq9_superseded_text() + "\n";
}

}  // namespace

std::string case_name(const std::string& group_key, const std::string& evidence_id) {
  if (group_key == campaign::groups::kObligations) return evidence_id.substr(0, evidence_id.find('.'));
  if (group_key == campaign::groups::kProperties) {
    const auto last = evidence_id.rfind('.');
    return last == std::string::npos ? evidence_id : evidence_id.substr(0, last);
  }
  if (group_key == campaign::groups::kModelPlant) return "plant " + evidence_id;
  if (group_key == campaign::groups::kModelNominal) return "nominal " + evidence_id;
  return evidence_id;
}

std::vector<GateCase> gate_cases(const campaign::Results& r) {
  std::vector<GateCase> out;
  for (const auto& g : r.groups) {
    if (!g.gating) continue;
    // Cases in order of first appearance, each with its evidence.
    std::vector<std::pair<std::string, std::vector<const Evidence*>>> cases;
    for (const auto& e : g.items) {
      const std::string name = case_name(g.key, e.id);
      auto it = std::find_if(cases.begin(), cases.end(), [&](const auto& c) { return c.first == name; });
      if (it == cases.end()) cases.push_back({name, {&e}});
      else it->second.push_back(&e);
    }
    if (cases.empty()) {
      // A gating group without evidence is a check that did not run.
      GateCase c{suite_of(g.key),
                 g.key,
                 Verdict::Inconclusive,
                 "no evidence: the check did not run",
                 "group " + g.key + " returned no evidence\n",
                 campaign::groups::section_anchor(g.key, ""),
                 "none",
                 group_scope(g.key)};
      out.push_back(std::move(c));
      continue;
    }
    for (const auto& [name, ev] : cases) {
      GateCase c;
      c.suite = suite_of(g.key);
      c.name = name;
      Verdict v = Verdict::Pass;
      for (const Evidence* e : ev) {
        v = combine(v, e->verdict);
        c.details += evidence_details(*e) + "\n";
      }
      c.verdict = v;
      std::vector<Evidence> copies;
      for (const Evidence* e : ev) copies.push_back(*e);
      c.strength = strengths_text(copies);
      c.scope = group_scope(g.key);
      const Evidence* w = worst_of(ev);
      c.figure = (ev.size() > 1 ? w->id + ": " : "") + key_figure(*w);
      c.anchor = campaign::groups::section_anchor(g.key, name);
      if (g.key == campaign::groups::kObligations) {
        decide_by_certificates(r, ev, c);
        supersede_printed_eq9(r, ev, c);
      }
      out.push_back(std::move(c));
    }
  }
  for (auto& c : certificate_cases(r)) out.push_back(std::move(c));
  return out;
}

GateOutcome judge_gate(const campaign::Results& r, const GateOptions& o) {
  GateOutcome g;
  g.allow_inconclusive = o.allow_inconclusive;
  g.cases = gate_cases(r);
  if (o.baseline) {
    g.has_baseline = true;
    for (const auto& m : compare_to_baseline(*o.baseline, r)) {
      GateCase c;
      c.suite = "baseline";
      c.name = m.name;
      c.verdict = m.verdict;
      c.figure = fmt_num(m.current, 6) + " against baseline " + fmt_num(m.baseline, 6) + " (limit " +
                 fmt_num(m.limit, 6) + "): " + m.note;
      c.strength = "simulated";
      c.scope = "the baseline's metrics";
      c.details = "metric: " + m.name + "\ncurrent: " + fmt_exact(m.current) + "\nbaseline: " + fmt_exact(m.baseline) +
                  "\nlimit: " + fmt_exact(m.limit) + "\n" + m.note + "\n";
      g.cases.push_back(std::move(c));
    }
  }
  for (const auto& c : g.cases) count(g, c.verdict);
  return g;
}

Verdict gate_verdict(const campaign::Results& r) {
  const GateOutcome g = judge_gate(r, GateOptions{});
  if (g.failed > 0) return Verdict::Fail;
  if (g.inconclusive > 0 || g.cases.empty()) return Verdict::Inconclusive;
  return Verdict::Pass;
}

void add_case(GateOutcome& g, GateCase c) {
  count(g, c.verdict);
  g.cases.push_back(std::move(c));
}

}  // namespace afsmc::gate
