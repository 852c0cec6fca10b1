#include "reports/traceability.hpp"

#include <algorithm>

#include "campaign/groups.hpp"
#include "gate/scope.hpp"
#include "reports/errata.hpp"

namespace afsmc::reports {

const std::vector<TraceItem>& trace_items() {
  static const std::vector<TraceItem> items{
      {PaperItem::Eq1, "M(q) q_dd + C(q, q_dot) q_dot + F(q) q + G(q) = tau - f_ext, M symmetric"},
      {PaperItem::Eq2, "the coefficients A, B, C, D of the cylindrical arm (Table 1 masses, I3, g)"},
      {PaperItem::Eq3, "tau_SMC = M(q)[q_dd_des - lambda e_dot] + C q_dot + F + G + K sign(s), s = e_dot + lambda e"},
      {PaperItem::Eq4, "lambda = sum lambda_i mu_i(e) mu_i(e_dot) / sum mu_i(e) mu_i(e_dot) (weighted average)"},
      {PaperItem::Figure2, "the 5 x 5 fuzzy rule table"},
      {PaperItem::Eq5, "V = 1/2 s^T M s"},
      {PaperItem::Eq6, "dV/dt = s^T M_dot s + 1/2 s^T M_dot s"},
      {PaperItem::Eq7, "M_dot s = M(e_dd + lambda_dot e + lambda e_dot)"},
      {PaperItem::Eq8, "dV/dt = -sum K_i |s_i| + s^T lambda_dot M e + 1/2 s^T M_dot s"},
      {PaperItem::Eq9,
       "dV/dt = -sum K_i |s_i| + beta2 |s| |M| |e| + 1/2 beta1 |s|^2, with |M_dot| <= beta1, |lambda_dot| <= beta2"},
      {PaperItem::Eq10, "sum K_i |s_i| > beta2 |s| |M| |e| + 1/2 beta1 |s|^2 ensures dV/dt < 0 for all s != 0"},
      // Section 4's and 5's outcomes rest on K, λ's sets and the baselines' gains, none of which the paper states.
      {PaperItem::Section4Constant, "constant target: errors approach zero in under 0.5 s, no overshoot",
       FaultKind::DependsOnParameters},
      {PaperItem::Section4Uncertain, "uncertain trajectory with disturbances: low error, high stability",
       FaultKind::DependsOnParameters},
      {PaperItem::Section5, "robustness to uncertainties and disturbances; better than conventional methods",
       FaultKind::DependsOnParameters},
  };
  return items;
}

namespace {

bool names(const PaperItems& items, PaperItem item) {
  return std::find(items.begin(), items.end(), item) != items.end();
}

// Which of two FAILs about the printed statement decides its row: a certified one before any other, then
// the paper's claims (judged with their stated thresholds and materiality) before a single sampled case.
bool decides_before(const campaign::EvidenceGroup& g, const Evidence& e, const Evidence& current,
                    const std::string& current_group) {
  const bool certified = e.strength == Strength::Certified, current_certified = current.strength == Strength::Certified;
  if (certified != current_certified) return certified;
  return g.key == campaign::groups::kClaims && current_group != campaign::groups::kClaims && !current_certified;
}

}  // namespace

std::vector<TraceRow> trace(const campaign::Results& r) {
  std::vector<TraceRow> rows;
  for (const auto& item : trace_items()) {
    TraceRow row{item, {}};
    for (const auto& g : r.groups) {
      // eq. (2) as printed is checked by the printed reference model, whatever its evidence's tags say;
      // and that model speaks of eq. (2) only.
      const bool printed_reference = g.key == campaign::groups::kPrintedReference;
      for (const auto& e : g.items)
        if (printed_reference ? item.id == PaperItem::Eq2 : names(e.paper_items, item.id))
          row.evidence.push_back({&g, &e});
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

RowJudgement judge_row(const TraceRow& row, const campaign::Results& r) {
  RowJudgement j;
  bool any_printed = false, printed_fail = false, printed_undecided = false;
  FaultKind kind = FaultKind::Error;
  for (const auto& [g, e] : row.evidence) {
    if (gate::judged_by_gate(r, *g, *e)) {
      j.study = j.study_checked ? combine(j.study, e->verdict) : e->verdict;
      j.study_checked = true;
      j.study_evidence.push_back(*e);
      if (!j.study_worst || (e->verdict != Verdict::Pass && j.study_worst->verdict == Verdict::Pass) ||
          (e->verdict == Verdict::Fail && j.study_worst->verdict != Verdict::Fail))
        j.study_worst = e;
      continue;
    }
    if (gate::about_the_study(*g)) continue;  // the study's region (a certificate nobody gates), not the paper's scope
    if (g->key == campaign::groups::kLagrangianReference) continue;  // the derived side, not the printed statement
    any_printed = true;
    if (e->verdict == Verdict::Fail) {
      // An erratum's own check refutes this statement as that erratum's kind, or, when the erratum is about
      // another statement, as its consequence.
      const Erratum* er = erratum_checked_by(g->key, *e);
      const FaultKind k = !er                                   ? row.item.refuted_by_own_check
                          : names(er->paper_items, row.item.id) ? er->kind
                                                                : FaultKind::Consequence;
      kind = printed_fail ? most_serious(kind, k) : k;
      if (!printed_fail || decides_before(*g, *e, *j.deciding, j.deciding_group)) {
        j.deciding = e;
        j.deciding_group = g->key;
      }
      printed_fail = true;
    }
    if (e->verdict == Verdict::Inconclusive) printed_undecided = true;
  }
  std::string confirmed, undecided;
  for (const auto& f : judge_errata(r)) {
    if (!names(f.erratum.paper_items, row.item.id)) continue;
    if (f.status == ErratumStatus::Confirmed) {
      kind = confirmed.empty() && !printed_fail ? f.erratum.kind : most_serious(kind, f.erratum.kind);
      confirmed += (confirmed.empty() ? "" : "; ") + f.erratum.place;
    }
    if (f.status == ErratumStatus::Undecided) undecided += (undecided.empty() ? "" : "; ") + f.erratum.place;
  }
  if (!confirmed.empty() || printed_fail) {
    j.statement = StatementStatus::Refuted;
    j.kind = kind;
    j.confirmed_errata = confirmed;
    if (!confirmed.empty()) j.statement_reason = "erratum confirmed: " + confirmed;
    if (printed_fail)
      j.statement_reason += std::string(j.statement_reason.empty() ? "" : "; ") + "FAIL: " + j.deciding->id;
  } else if (!undecided.empty() || printed_undecided) {
    j.statement = StatementStatus::Undecided;
    j.statement_reason =
        undecided.empty() ? "evidence about the printed statement is inconclusive" : "erratum undecided: " + undecided;
  } else if (any_printed) {
    j.statement = StatementStatus::Supported;
    j.statement_reason = "its own check passes";
  } else {
    j.statement = StatementStatus::NotRefuted;
    j.statement_reason =
        j.study_checked ? "nothing refutes it; the study's checks hold on their scope only" : "no check";
  }
  return j;
}

}  // namespace afsmc::reports
