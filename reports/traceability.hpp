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

}  // namespace afsmc::reports
