#include "gate/certificates_text.hpp"

#include <algorithm>
#include <cmath>

#include "campaign/groups.hpp"
#include "common/evidence_text.hpp"
#include "common/text_format.hpp"

namespace afsmc::gate {
namespace {

std::string id_list(const std::vector<const Evidence*>& ev) {
  std::string s;
  for (const Evidence* e : ev) s.append(s.empty() ? "" : ", ").append(e->id);
  return s;
}

}  // namespace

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

std::string certificates_sentence(const campaign::Results& r) {
  const campaign::CertificateStatus st = campaign::certificate_status(r);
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

}  // namespace afsmc::gate
