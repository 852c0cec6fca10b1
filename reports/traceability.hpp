#pragma once
// Traceability: each equation (1)-(10), Figure 2 and each claim of Sections 4-5 -> the evidence about it.
// The link is each evidence's own `paper_items` (data set where the check is defined, never read out of
// its `equation` text), so a new check shows up here without editing the report.
#include <string>
#include <vector>

#include "campaign/results.hpp"
#include "common/enum_names.hpp"
#include "reports/errata.hpp"

namespace afsmc::reports {

struct TraceItem {
  TraceItem(PaperItem i, std::string p, FaultKind k = FaultKind::Error)
      : id(i), item(to_string(i)), paper(std::move(p)), refuted_by_own_check(k) {}
  PaperItem id;
  std::string item;   // its name: "eq. (3)", "Figure 2", "Section 4, Figures 3-4"
  std::string paper;  // what the paper states there, briefly
  // What a FAIL of a check of this statement itself (not an erratum's check) makes it: an error, or for a
  // claim whose outcome rests on gains the paper never states, "depends on unstated parameters".
  FaultKind refuted_by_own_check;
};

const std::vector<TraceItem>& trace_items();

struct TraceRow {
  TraceItem item;
  std::vector<std::pair<const campaign::EvidenceGroup*, const Evidence*>> evidence;  // in report order
};
std::vector<TraceRow> trace(const campaign::Results& r);

// What decides a row. The paper's statement is judged on its own scope: it is refuted (FAIL) when an
// erratum about it is confirmed or when evidence about the printed statement (the non-gating groups:
// eq. (2) as printed, the errata experiments, the paper's claims and comparison properties) FAILs; the
// study's checks (the gating groups) only say what holds on the study's region, with their strength.
enum class StatementStatus { Refuted, Undecided, Supported, NotRefuted };
inline constexpr EnumNames<StatementStatus, 4> kStatementStatusNames{{{StatementStatus::Refuted, "refuted"},
                                                                      {StatementStatus::Undecided, "undecided"},
                                                                      {StatementStatus::Supported, "supported"},
                                                                      {StatementStatus::NotRefuted, "not refuted"}}};
static_assert(names_in_order(kStatementStatusNames));
inline const char* to_string(StatementStatus s) { return name_in(kStatementStatusNames, s, "undecided"); }

struct RowJudgement {
  StatementStatus statement = StatementStatus::NotRefuted;
  FaultKind kind = FaultKind::Error;      // for a refuted statement: the most serious kind among what refutes it
  std::string statement_reason;           // the confirmed erratum or the deciding evidence, in words
  std::string confirmed_errata;           // the places of the errata about it that are confirmed ("; "-joined)
  const Evidence* deciding = nullptr;     // the evidence that decides the paper's statement, if any
  std::string deciding_group;             // its group's key
  bool study_checked = false;             // some gating evidence covers the item
  Verdict study = Verdict::Inconclusive;  // combined over the gating evidence
  std::vector<Evidence> study_evidence;   // copies, for the strengths
  const Evidence* study_worst = nullptr;
};
RowJudgement judge_row(const TraceRow& row, const campaign::Results& r);

}  // namespace afsmc::reports
