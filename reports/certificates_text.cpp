#include "reports/certificates_text.hpp"

#include <algorithm>
#include <cmath>

#include "reports/evidence_text.hpp"
#include "reports/gate.hpp"
#include "reports/groups.hpp"
#include "reports/text_format.hpp"

namespace afsmc::reports {
namespace {

bool is_certified_pass(const Evidence& e) { return e.verdict == Verdict::Pass && e.strength == Strength::Certified; }

std::string id_list(const std::vector<const Evidence*>& ev) {
  std::string s;
  for (const Evidence* e : ev) s.append(s.empty() ? "" : ", ").append(e->id);
  return s;
}

const char* kScope = "the study's region (conditions: its sliding domain D)";
// The trajectory certificates (certify/reaching.hpp): R.reaching over the region, the others over the set B.
std::string certificate_scope(const std::string& id) {
  if (id == "R.reaching") return "the study's region, outside the boundary layer";
  if (id.rfind("R.", 0) == 0) return "the certified set B (its covering box) and its trajectory class";
  return kScope;
}

}  // namespace

CertificateStatus certificate_status(const Results& r) {
  CertificateStatus st;
  const EvidenceGroup* g = r.group(groups::kCertificates);
  if (!g) {
    const EvidenceGroup* ob = r.group(groups::kObligations);
    if (r.repro.quick) st.not_run_reason = "not run (--quick: the full gate and the committed report run them)";
    else if (ob && !ob->gating) st.not_run_reason = "not applicable (no sliding surface: the obligations do not apply)";
    else st.not_run_reason = "not run";
    return st;
  }
  st.ran = true;
  for (const auto& e : g->items) (is_certified_pass(e) ? st.certified : st.other).push_back(&e);
  return st;
}

std::string certificate_outcome(const Evidence& e) {
  std::string s = std::string(to_string(e.verdict)) + " (" + to_string(e.strength) + ")";
  const double fraction = figure_or_nan(&e, "proven_fraction");
  if (e.verdict == Verdict::Inconclusive && std::isfinite(fraction))
    s += ": " + fmt_num(100.0 * fraction, 3) + " % of the volume closed by enclosures";
  else if (e.verdict == Verdict::Inconclusive && std::isfinite(figure_or_nan(&e, "relative_width")))
    s += ": bracket width " + fmt_num(100.0 * figure_or_nan(&e, "relative_width"), 3) + " % (tolerance " +
         fmt_num(100.0 * e.tolerance, 3) + " %)";
  else if (e.verdict == Verdict::Fail)
    s += e.counterexample.count("violation_box_lo") ? ": a certified violation box" : ": a counterexample point";
  return s;
}

std::string certificates_sentence(const Results& r) {
  const CertificateStatus st = certificate_status(r);
  if (!st.ran) return "Certificates (interval branch-and-bound): " + st.not_run_reason + ".";
  std::string s = "Certificates (sound interval enclosures over the whole region): ";
  s += st.certified.empty() ? "none holds" : "certified " + id_list(st.certified);
  if (!st.other.empty()) {
    s += "; not certified: ";
    for (std::size_t i = 0; i < st.other.size(); ++i)
      s.append(i ? ", " : "").append(st.other[i]->id + " " + certificate_outcome(*st.other[i]));
  }
  return s + ".";
}

const Evidence* certified_certificate(const Results& r, const std::string& id) {
  if (const EvidenceGroup* g = r.group(groups::kCertificates))
    for (const auto& e : g->items)
      if (e.id == id && is_certified_pass(e)) return &e;
  return nullptr;
}

double set_reference_speed(const Results& r) {
  const Evidence* inv = certified_certificate(r, "R.invariant");
  if (!inv) return std::nan("");
  double speed = 0.0;
  for (int i = 1; i <= 3; ++i) {
    const auto it = inv->figures.find("qd_des_max.joint" + std::to_string(i));
    if (it == inv->figures.end()) return std::nan("");
    speed = std::max(speed, it->second);
  }
  return speed;
}

bool corrected_argument_supersedes_eq9(const Results& r) {
  const EvidenceGroup* g = r.group(groups::kCertificates);
  if (!g) return false;
  bool bound = false, decrease = false;
  for (const auto& e : g->items) {
    if (e.id == "C.O9.bound.robust") bound = is_certified_pass(e);
    if (e.id == "C.O10.decrease") {
      const auto it = e.figures.find("composition.robust");
      decrease = is_certified_pass(e) && it != e.figures.end() && it->second == 1.0;
    }
  }
  return bound && decrease;
}

std::string eq9_superseded_text() {
  return "superseded: the printed (9) has no disturbance or model-error term and fails on this region (an erratum, "
         "see Errata); the corrected (9') is certified (C.O9.bound.robust) and the decrease of V from (9'), (10') "
         "(C.O10.decrease)";
}

std::vector<GateCase> certificate_cases(const Results& r) {
  std::vector<GateCase> out;
  const EvidenceGroup* g = r.group(groups::kCertificates);
  if (!g && r.repro.quick) return out;  // --quick skips them: the summary says so
  const std::vector<std::string>& required = r.study.gate.require_certified;
  auto is_required = [&](const std::string& id) {
    return std::find(required.begin(), required.end(), id) != required.end();
  };
  for (const std::string& id : required) {
    const bool present =
        g && std::any_of(g->items.begin(), g->items.end(), [&](const Evidence& e) { return e.id == id; });
    if (present) continue;
    GateCase c{groups::kCertificates,
               id,
               Verdict::Fail,
               "required by [gate] require_certified but not run",
               "certificate " + id + " is required (gate.require_certified) and produced no evidence\n",
               "certified-enclosures",
               "none",
               kScope};
    out.push_back(std::move(c));
  }
  if (!g) return out;
  for (const auto& e : g->items) {
    const bool req = is_required(e.id);
    if (!req && e.verdict == Verdict::Inconclusive) continue;
    GateCase c;
    c.suite = groups::kCertificates;
    c.name = e.id;
    c.verdict = req ? (is_certified_pass(e) ? Verdict::Pass : Verdict::Fail) : e.verdict;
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
    c.scope = certificate_scope(e.id);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace afsmc::reports
