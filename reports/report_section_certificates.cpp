// The section "Certified enclosures": the certificates of the stability argument (certify/), their brackets
// and conditions in two tables, then their evidence in full.
#include <algorithm>
#include <cmath>

#include "campaign/groups.hpp"
#include "common/evidence_text.hpp"
#include "common/text_format.hpp"
#include "gate/certificates_text.hpp"
#include "reports/figures.hpp"
#include "reports/markdown_blocks.hpp"
#include "reports/report_sections.hpp"

namespace afsmc::reports::sections {
using namespace md;

namespace {

std::string num(double x) { return std::isnan(x) ? "—" : fmt_num(x, 8); }

// How a condition was decided, from its evidence (certify/certify.cpp sets the flags).
std::string method_of(const Evidence& e) {
  if (figure_or_nan(&e, "composition") == 1.0) {
    if (e.id == "C.O10.decrease")
      return figure_or_nan(&e, "composition.robust") == 1.0
                 ? "composition of `C.O9.bound.robust`, `C.O10.adequacy.robust`"
                 : "composition of `C.O9.bound`, `C.O10.adequacy`";
    return e.id == "C.O9.bound.robust" ? "composition of `C.O5.mu`, `C.O9.beta1`, `C.O9.beta2`, `C.O9.force`"
                                       : "composition of `C.O5.mu`, `C.O9.beta1`, `C.O9.beta2`";
  }
  if (figure_or_nan(&e, "relaxation") == 1.0) return "relaxation in s";
  return "branch-and-bound";
}

bool required(const campaign::Results& r, const std::string& id) {
  const auto& ids = r.study.gate.require_certified;
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

const Evidence* find(const campaign::EvidenceGroup& g, const std::string& id) {
  for (const auto& e : g.items)
    if (e.id == id) return &e;
  return nullptr;
}

std::string joint_figures(const Evidence& e, const std::string& name, int digits = 4) {
  std::vector<double> v;
  for (int i = 1; i <= 3; ++i) v.push_back(figure_or_nan(&e, name + ".joint" + std::to_string(i)));
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out.append(i ? ", " : "").append(fmt_num(v[i], digits));
  return out + "]";
}

// The validated enclosures of the scenario runs (campaign/enclosures.hpp, enclose/).
std::string enclosure_part(const campaign::Results& r) {
  const campaign::EvidenceGroup* g = r.group(campaign::groups::kEnclosures);
  if (!g || g->items.empty()) return "";
  std::string s = heading(3, "Validated enclosures of the runs");
  s += "Each scenario's run of the controller under test, from its initial state with its own disturbance signal, "
       "enclosed from t = 0 to its end (enclose/): at every sample a box that holds the true state of the "
       "sampled-data loop (the plant's flow over the sample by a Taylor series with its remainder over a Picard "
       "a-priori enclosure, the controller in interval arithmetic, the set carried in Lohner's QR coordinates). "
       "The Section 4 metrics are bracketed by it, so a claim is certified true or false where the bracket "
       "decides it.\n\n";
  std::vector<std::vector<std::string>> rows;
  std::string scope;
  for (const auto& e : g->items) {
    std::string f = fmt_num(e.worst, 4);
    const std::string figs = figures_text(e);
    if (!figs.empty()) f += "; " + figs;
    rows.push_back(
        {md_code(e.id), verdict_md(e.verdict), to_string(e.strength), md_escape(e.worst_label), md_escape(f)});
    if (e.region != scope) {
      scope = e.region;
      rows.back()[3] += " (scope: " + md_escape(scope) + ")";
    }
  }
  s += table({"check", "verdict", "strength", "worst", "figures"}, rows);
  for (const auto& e : g->items)
    for (const auto& n : e.notes) s += "- " + md_code(e.id) + ": " + md_escape(n) + "\n";
  s += "\n";
  for (const auto& f : enclosure_figures(r)) s += figure_md(f);
  return s;
}

// R.reaching, R.invariant, R.settling, R.sampled (certify/reaching.hpp) and the scenarios' entry times.
std::string trajectory_part(const campaign::Results& r, const campaign::EvidenceGroup& g) {
  const Evidence* reach = find(g, "R.reaching");
  const Evidence* inv = find(g, "R.invariant");
  const Evidence* settle = find(g, "R.settling");
  const Evidence* sampled = find(g, "R.sampled");
  if (!reach && !inv && !settle) return "";
  std::string s = heading(3, "Trajectories meet the certificates");
  s += "The sliding condition s_i ṡ_i ≤ −η_i |s_i| outside the boundary layer (R.reaching), a box "
       "B = {|e_i| ≤ ε_i, |s_i| ≤ σ_i} whose faces the closed-loop field crosses inward only (R.invariant, the "
       "largest scale found by bisection), and a settling-time bound for states in B (R.settling), all for the "
       "continuous-time loop; R.sampled asks the sliding condition over B again with the margin the controller's "
       "zero-order hold needs (the change of the law over one sample), which covers the sampled-data loop the "
       "simulations run. All for references in the class the certificate states (method: certify/REACHING.md).\n\n";
  std::vector<std::vector<std::string>> rows;
  if (reach)
    rows.push_back({md_code(reach->id), md_escape(gate::certificate_outcome(*reach)),
                    md_escape("η proven ≥ " + joint_figures(*reach, "eta_proven") + ", attained " +
                              joint_figures(*reach, "eta_attained"))});
  if (inv)
    rows.push_back(
        {md_code(inv->id), md_escape(gate::certificate_outcome(*inv)),
         md_escape("scale " + fmt_num(figure_or_nan(inv, "scale"), 5) + ": ε = " + joint_figures(*inv, "epsilon") +
                   ", σ = " + joint_figures(*inv, "sigma") + ", |ė| ≤ " + joint_figures(*inv, "edot_max") +
                   ", references with |q̇_d| ≤ " + joint_figures(*inv, "qd_des_max"))});
  if (settle)
    rows.push_back(
        {md_code(settle->id), md_escape(gate::certificate_outcome(*settle)),
         md_escape("from a start in B: s reaches the boundary layer within " +
                   fmt_num(figure_or_nan(settle, "reaching_time_bound"), 4) + " s; |e_i| ≤ " +
                   joint_figures(*settle, "band") + " within " +
                   fmt_num(figure_or_nan(settle, "settling_time_bound"), 4) + " s; the paper claims " +
                   fmt_num(figure_or_nan(settle, "paper_settling_claim"), 3) + " s from its Section 4 start")});
  if (sampled) {
    const double ts = figure_or_nan(sampled, "sample_time");
    std::string f = "Ts = " + fmt_num(1e3 * ts, 4) + " ms: margin η^B − Ts ρ = " + joint_figures(*sampled, "margin") +
                    " (η^B = " + joint_figures(*sampled, "eta_set") + ")";
    if (sampled->figures.count("ts_max_checked"))
      f += "; largest Ts shown: " + fmt_num(1e3 * figure_or_nan(sampled, "ts_max_checked"), 4) +
           " ms (linear estimate " + fmt_num(1e3 * figure_or_nan(sampled, "ts_max_estimate"), 4) + " ms)";
    rows.push_back({md_code(sampled->id), md_escape(gate::certificate_outcome(*sampled)), md_escape(f)});
  }
  s += table({"certificate", "result", "figures"}, rows);
  if (const campaign::EvidenceGroup* entry = r.group(campaign::groups::kEntryTimes)) {
    std::vector<std::vector<std::string>> er;
    for (const auto& e : entry->items)
      er.push_back({md_code(e.id), verdict_md(e.verdict), to_string(e.strength),
                    std::isnan(e.worst) ? "never" : fmt_num(e.worst, 4),
                    md_escape(e.notes.empty() ? "" : e.notes.front())});
    s += "When each scenario's run (controller under test) is inside B and the box its certificate covers, for "
         "good (simulated, or certified where the run's validated enclosure meets B):\n\n" +
         table({"run", "verdict", "strength", "from t [s]", "what holds"}, er);
  }
  for (const auto& f : certified_set_figures(r)) s += figure_md(f);
  return s;
}

}  // namespace

std::string certificates_section(const campaign::Results& r) {
  std::string s = heading(2, "Certified enclosures");
  const campaign::CertificateStatus st = campaign::certificate_status(r);
  const auto& c = r.study.certify;
  std::string req;
  for (const auto& id : r.study.gate.require_certified) req.append(req.empty() ? "" : ", ").append(md_code(id));
  s += "Interval branch-and-bound over the region's box (certify/; method and soundness assumptions in "
       "proofs/README.md). A constant is bracketed between the largest value attained at a point (the Ipopt "
       "search or a branch-and-bound point, in double) and an upper bound proven by enclosures with outward "
       "rounding; a condition is *certified* only when every box of the region (of its sliding domain D) is "
       "closed, or when it follows from certified ones by an inequality (a *composition*: (9) from the proven "
       "constants by Cauchy–Schwarz where V̇ has the structure of the derived law, the decrease from (9) and (10); "
       "a short branch-and-bound of the direct problem then only attains values and cross-checks the bound), else it "
       "stays *searched* with the fraction of the volume proven. Budget `[certify]`: " +
       std::to_string(c.max_boxes) + " boxes per run" +
       (c.pieces > 1 ? ", each run's box cut into " + std::to_string(c.pieces) + " pieces run with that budget each"
                     : "") +
       (c.max_seconds > 0 ? ", at most " + fmt_num(c.max_seconds) + " s per run" : ", no wall-clock cap") +
       "; results do not depend on the thread count. The full gate requires " +
       (req.empty() ? std::string("no certificate") : req) + " (`[gate] require_certified`).\n\n";
  s += "Proof logs: `afsmc report` computed in one process (not `--quick`, `--committed` or `--from` a sharded "
       "campaign, whose runs leave no trees) writes each certificate's proof log beside this file "
       "(`certificates/<id>.json`: every leaf box with the bound proven on it) and re-checks it with the independent "
       "checker on Arb ball arithmetic (check/README.md); `proof-logs.md` cites each log by the hash of its bytes "
       "with the checker's finding, and the command exits 1 when a log does not hold.\n\n";
  if (!st.ran)
    return s + "Certificates: " + st.not_run_reason +
           ". Every verdict of this report is then searched, "
           "sampled or simulated.\n\n";
  const campaign::EvidenceGroup& g = *r.group(campaign::groups::kCertificates);
  std::vector<std::vector<std::string>> brackets, conditions;
  for (const auto& e : g.items) {
    const std::string gate = required(r, e.id) ? "required" : "—";
    if (e.figures.count("relative_width")) {
      const bool lower = e.figures.count("proven_lower") > 0;
      brackets.push_back(
          {md_code(e.id), md_escape(lower ? "inf λ_min((M+Mᵀ)/2)" : e.claim), num(figure_or_nan(&e, "searched")),
           num(figure_or_nan(&e, "attained")),
           num(figure_or_nan(&e, lower ? "proven_lower" : "proven_upper")) + (lower ? " (lower)" : " (upper)"),
           fmt_num(100.0 * figure_or_nan(&e, "relative_width"), 3) + " %", std::to_string(e.samples),
           md_escape(gate::certificate_outcome(e)), gate});
    } else {
      const double f = figure_or_nan(&e, "proven_fraction");
      conditions.push_back({md_code(e.id), md_escape(e.claim), method_of(e), md_escape(gate::certificate_outcome(e)),
                            std::isnan(f) ? "—" : fmt_num(100.0 * f, 4) + " %", num(figure_or_nan(&e, "proven_upper")),
                            num(figure_or_nan(&e, "attained")), std::to_string(e.samples), gate});
    }
  }
  if (!brackets.empty())
    s += "Constants (a bracket [attained, proven]; for λ_min [proven lower, attained]):\n\n" +
         table({"certificate", "constant", "searched (Ipopt)", "attained (branch-and-bound)", "proven bound",
                "relative width", "boxes", "result", "gate"},
               brackets);
  if (!conditions.empty())
    s += "Conditions (each a sup that must be < 0 over the domain):\n\n" +
         table({"certificate", "claim", "method", "result", "volume proven", "proven sup", "largest value attained",
                "boxes", "gate"},
               conditions);
  s += trajectory_part(r, g);
  return s + evidence_block(g.items, r.repro.config_source) + enclosure_part(r);
}

}  // namespace afsmc::reports::sections
