#include "reports/sensitivity_text.hpp"

#include <cmath>

#include "campaign/groups.hpp"
#include "common/text_format.hpp"
#include "reports/markdown_blocks.hpp"
#include "reports/report_sections.hpp"

namespace afsmc::reports {
namespace {

// The note that starts with `prefix`, without it ("" when absent).
std::string note(const Evidence& e, const std::string& prefix) {
  for (const auto& n : e.notes)
    if (n.rfind(prefix, 0) == 0) return n.substr(prefix.size());
  return "";
}

double figure(const Evidence& e, const std::string& key) {
  const auto it = e.figures.find(key);
  return it == e.figures.end() ? std::nan("") : it->second;
}

std::string gate_word(const Evidence& e) {
  if (!(figure(e, "rejected") > 0)) return "PASS (accepted)";
  return figure(e, "rejected_by_fail") > 0 ? "FAIL (rejected)" : "INCONCLUSIVE (rejected: fails closed)";
}

std::string fault_name(const Evidence& e) {
  const std::string id = e.id.rfind("sensitivity.", 0) == 0 ? e.id.substr(12) : e.id;
  return md_code(id);
}

}  // namespace

std::string sensitivity_body(const campaign::EvidenceGroup& g) {
  std::vector<std::vector<std::string>> rows;
  std::string limits;
  const Evidence* rate = nullptr;
  int limit_no = 0;
  for (const Evidence& e : g.items) {
    if (e.id == "sensitivity.kill_rate") {
      rate = &e;
      continue;
    }
    std::string expected;
    if (figure(e, "control") > 0) expected = "accepted";
    else if (figure(e, "harmless") > 0) expected = "accepted (harmless)";
    else if (figure(e, "breaking") > 0) expected = "rejected";
    else {
      expected = "documented limit (" + std::to_string(++limit_no) + ")";
      limits += std::to_string(limit_no) + ". " + fault_name(e) + ": " + md_escape(note(e, "limit: ")) + "\n";
    }
    rows.push_back({fault_name(e), md_escape(note(e, "change: ")), md_escape(e.claim), "**" + gate_word(e) + "**",
                    md_escape(note(e, "rejected by: ")), expected, md::verdict_md(e.verdict)});
  }
  std::string s;
  if (rate) {
    const auto n = [&](const char* k) { return fmt_num(figure(*rate, k)); };
    s += "**Harmful faults: " + n("breaking_killed") + " of " + n("breaking") + " rejected** (target >= 95 %; all " +
         n("faults") + " faults: " + n("killed") + " rejected, " + n("killed_by_fail") + " by a FAIL, " +
         n("killed_by_inconclusive") + " by an INCONCLUSIVE, where the gate fails closed). ";
    if (figure(*rate, "harmless") > 0)
      s += "**Harmless changes: " + n("harmless_rejected") + " of " + n("harmless") +
           " rejected** (false alarms; target 0). ";
    s += "Campaign verdict " + md::verdict_md(rate->verdict) + " (" + to_string(rate->strength) + ", seed " +
         (rate->seed ? std::to_string(*rate->seed) : std::string("none")) +
         "): PASS when every breaking fault is rejected by its expected stage and the unmodified study and every "
         "harmless change are accepted. The harmless set was fixed by stated ranges before the gate it measures was "
         "changed (sensitivity/harmless.hpp), not case by case.\n\n";
  }
  s += md::table({"fault", "change", "claim", "gate (quick, no baseline)", "rejected by (first case not passing)",
                  "expected", "check"},
                 rows);
  if (!limits.empty())
    s +=
        "Documented limits: faults the gate without a baseline is not required to reject, and why.\n\n" + limits + "\n";
  return s;
}

std::string sensitivity_markdown(const campaign::EvidenceGroup& g, const std::string& study_name,
                                 const std::string& config_hash, const std::string& command) {
  std::string s = "# Sensitivity of the gate: study " + md_escape(study_name) + "\n\n";
  s += "Made with " + md_code(command) + " on the configuration with hash " + md_code(config_hash) +
       ". Each fault is a configuration change to the study, run through the gate without a baseline in quick mode "
       "(no certificates), its stages from the cheapest to the dearest (model, scenarios, properties, Monte Carlo, "
       "obligations) and stopped at the first case that does not pass: that case already fails the gate, so the "
       "verdict is the full quick gate's. Same configuration and seed, same bytes.\n\n";
  return s + sensitivity_body(g);
}

namespace sections {

std::string sensitivity_section(const campaign::Results& r) {
  std::string s = md::heading(2, "How much this gate would catch");
  if (const campaign::EvidenceGroup* g = r.group(campaign::groups::kSensitivity)) return s + sensitivity_body(*g);
  return s +
         "Not part of this report: the campaign runs the gate once per seeded controller fault (K too small, phi too "
         "large, lambda singletons too small, the printed law, a transposed or perturbed rule table, the nominal "
         "masses off, sign switching, slower sampling) and once per harmless change (gains up to 2x, the boundary "
         "layer x 0.8 to 1.5, singletons narrowed, membership widths and universes, the sample time within "
         "R.sampled's certified margin), and takes minutes. " +
         md_code("afsmc sensitivity --out DIR") +
         " writes the table of change, gate verdict and the check that rejected it, with both rates (harmful faults "
         "rejected, harmless changes rejected), to " +
         md_code("DIR/sensitivity.md") + " (README: \"The sensitivity campaign\").\n\n";
}

}  // namespace sections
}  // namespace afsmc::reports
