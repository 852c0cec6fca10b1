// The section "Certified enclosures": the certificates of the stability argument (certify/), their brackets
// and conditions in two tables, then their evidence in full.
#include <algorithm>
#include <cmath>

#include "reports/certificates_text.hpp"
#include "reports/markdown_blocks.hpp"
#include "reports/report_sections.hpp"
#include "reports/text_format.hpp"

namespace afsmc::reports::sections {
using namespace md;

namespace {

double figure(const Evidence& e, const std::string& name) {
  const auto it = e.figures.find(name);
  return it == e.figures.end() ? std::nan("") : it->second;
}

std::string num(double x) { return std::isnan(x) ? "—" : fmt_num(x, 8); }

bool required(const Results& r, const std::string& id) {
  const auto& ids = r.study.gate.require_certified;
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

}  // namespace

std::string certificates_section(const Results& r) {
  std::string s = heading(2, "Certified enclosures");
  const CertificateStatus st = certificate_status(r);
  const auto& c = r.study.certify;
  std::string req;
  for (const auto& id : r.study.gate.require_certified) req.append(req.empty() ? "" : ", ").append(md_code(id));
  s += "Interval branch-and-bound over the region's box (certify/; method and soundness assumptions in "
       "proofs/README.md). A constant is bracketed between the largest value attained at a point (the Ipopt "
       "search or a branch-and-bound point, in double) and an upper bound proven by enclosures with outward "
       "rounding; a condition is *certified* only when every box of the region (of its sliding domain D) is "
       "closed, else it stays *searched* with the fraction of the volume proven. Budget `[certify]`: " +
       std::to_string(c.max_boxes) + " boxes per run" +
       (c.max_seconds > 0 ? ", at most " + fmt_num(c.max_seconds) + " s per run" : ", no wall-clock cap") +
       "; results do not depend on the thread count. The full gate requires " +
       (req.empty() ? std::string("no certificate") : req) + " (`[gate] require_certified`).\n\n";
  if (!st.ran) return s + "Certificates: " + st.not_run_reason + ". Every verdict of this report is then searched, "
                          "sampled or simulated.\n\n";
  const EvidenceGroup& g = *r.group("certificates");
  std::vector<std::vector<std::string>> brackets, conditions;
  for (const auto& e : g.items) {
    const std::string gate = required(r, e.id) ? "required" : "—";
    if (e.figures.count("relative_width")) {
      const bool lower = e.figures.count("proven_lower") > 0;
      brackets.push_back({md_code(e.id), md_escape(lower ? "inf λ_min((M+Mᵀ)/2)" : e.claim), num(figure(e, "searched")),
                          num(figure(e, "attained")), num(figure(e, lower ? "proven_lower" : "proven_upper")) +
                              (lower ? " (lower)" : " (upper)"),
                          fmt_num(100.0 * figure(e, "relative_width"), 3) + " %", std::to_string(e.samples),
                          md_escape(certificate_outcome(e)), gate});
    } else {
      const double f = figure(e, "proven_fraction");
      conditions.push_back({md_code(e.id), md_escape(e.claim), md_escape(certificate_outcome(e)),
                            std::isnan(f) ? "—" : fmt_num(100.0 * f, 4) + " %", num(figure(e, "proven_upper")),
                            num(figure(e, "attained")), std::to_string(e.samples), gate});
    }
  }
  if (!brackets.empty())
    s += "Constants (a bracket [attained, proven]; for λ_min [proven lower, attained]):\n\n" +
         table({"certificate", "constant", "searched (Ipopt)", "attained (branch-and-bound)", "proven bound",
                "relative width", "boxes", "result", "gate"},
               brackets);
  if (!conditions.empty())
    s += "Conditions (each a sup that must be < 0 over the domain):\n\n" +
         table({"certificate", "claim", "result", "volume proven", "proven sup", "largest value attained", "boxes",
                "gate"},
               conditions);
  return s + evidence_block(g.items);
}

}  // namespace afsmc::reports::sections
