#pragma once
// Traceability: each equation (1)-(10), Figure 2 and each claim of Section 4 -> the evidence that covers
// it. Coverage is read from each evidence's own `equation` tag ("eq. (1)-(2): ...", "eqs. (5)-(10)",
// "Figure 2", "Section 4, Figures 3-4"), so a new check shows up here without editing the report.
#include <string>
#include <vector>

#include "reports/results.hpp"

namespace afsmc::reports {

struct TraceItem {
  std::string item;   // "eq. (3)", "Figure 2", "Section 4, Figures 3-4"
  std::string paper;  // what the paper states there, briefly
};

const std::vector<TraceItem>& trace_items();

// The equation numbers an equation tag mentions: "eq. (1)-(2)" -> {1, 2}; "eqs. (5)-(10)" -> {5..10};
// "eq. (1), eq. (5)" -> {1, 5}. Only numbers in parentheses count.
std::vector<int> equations_mentioned(const std::string& tag);

// Whether evidence tagged `tag` covers `item` (see trace_items()).
bool covers(const std::string& tag, const std::string& item);

struct TraceRow {
  TraceItem item;
  std::vector<std::pair<const EvidenceGroup*, const Evidence*>> evidence;  // in report order
};
std::vector<TraceRow> trace(const Results& r);

// What decides a row. The paper's statement is judged on its own scope: it is refuted (FAIL) when an
// erratum about it is confirmed or when evidence about the printed statement (the non-gating groups:
// eq. (2) as printed, the errata experiments, the paper's claims and comparison properties) FAILs; the
// study's checks (the gating groups) only say what holds on the study's region, with their strength.
enum class StatementStatus { Refuted, Undecided, Supported, NotRefuted };
const char* to_string(StatementStatus s);

struct RowJudgement {
  StatementStatus statement = StatementStatus::NotRefuted;
  std::string statement_reason;           // the confirmed erratum or the deciding evidence, in words
  const Evidence* deciding = nullptr;     // the evidence that decides the paper's statement, if any
  bool study_checked = false;             // some gating evidence covers the item
  Verdict study = Verdict::Inconclusive;  // combined over the gating evidence
  std::vector<Evidence> study_evidence;   // copies, for the strengths
  const Evidence* study_worst = nullptr;
};
RowJudgement judge_row(const TraceRow& row, const Results& r);

}  // namespace afsmc::reports
