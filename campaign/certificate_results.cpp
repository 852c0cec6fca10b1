#include "campaign/certificate_results.hpp"

#include <algorithm>
#include <cmath>

#include "campaign/groups.hpp"

namespace afsmc::campaign {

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

}  // namespace afsmc::campaign
