#include "reports/certificates_text.hpp"

#include <algorithm>
#include <cmath>

#include "reports/evidence_text.hpp"
#include "reports/gate.hpp"
#include "reports/groups.hpp"
#include "reports/text_format.hpp"

namespace afsmc::reports {
namespace {

std::string id_list(const std::vector<const Evidence*>& ev) {
  std::string s;
  for (const Evidence* e : ev) s.append(s.empty() ? "" : ", ").append(e->id);
  return s;
}

}  // namespace

bool is_certified_pass(const Evidence& e) { return e.verdict == Verdict::Pass && e.strength == Strength::Certified; }

std::string certificate_scope(const std::string& id) {
  if (id == "R.reaching") return "the study's region, outside the boundary layer";
  if (id.rfind("R.", 0) == 0) return "the certified set B (its covering box) and its trajectory class";
  return "the study's region (conditions: its sliding domain D)";
}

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

}  // namespace afsmc::reports
