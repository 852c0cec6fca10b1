#pragma once
// The places where the paper's printed equations and text differ from what is right, each decided by
// evidence where a computation can decide it: the printed form's check must FAIL and the derived form's
// check must PASS for the erratum to be confirmed. Text-only slips (names, units, figure numbers) are
// "editorial": no computation decides them, and the report says so.
#include <functional>
#include <string>
#include <vector>

#include "reports/results.hpp"

namespace afsmc::reports {

enum class ErratumStatus { Confirmed, NotConfirmed, Undecided, Editorial };
const char* to_string(ErratumStatus s);

// How a piece of evidence speaks about the printed form.
enum class RefTest {
  Verdict,         // its verdict: FAIL = the printed form fails (printed side); PASS needed (derived side)
  FigurePositive,  // figures[figure] > 0 means the printed form is wrong (e.g. "points_printed_form_wrong")
  WorstNegative,   // worst < -tolerance means an equality is wrong: the two sides differ strictly
};

// A reference to evidence: the group key and the evidence id ("model.reference.printed", "model.symmetry").
struct EvidenceRef {
  EvidenceRef(std::string g, std::string i, RefTest t = RefTest::Verdict, std::string f = "")
      : group(std::move(g)), id(std::move(i)), test(t), figure(std::move(f)) {}
  std::string group;
  std::string id;  // exact id, or a prefix followed by '*' matching several
  RefTest test = RefTest::Verdict;
  std::string figure;  // for FigurePositive
};

struct Erratum {
  std::string place;                        // "eq. (2), A13 and A31"
  PaperItems paper_items;                   // the paper's items it is about, as data
  std::string printed;                      // what the paper prints
  std::string derived;                      // what is right, and why
  std::vector<EvidenceRef> printed_checks;  // must FAIL: the printed form does not hold
  std::vector<EvidenceRef> derived_checks;  // must PASS: the derived form holds
  // A fact decided by plain arithmetic on the configuration (Table 1), instead of evidence: sets the
  // status and returns the finding. Empty for evidence-decided and editorial errata.
  std::function<std::string(const Results&, ErratumStatus&)> fact;
};

struct ErratumFinding {
  Erratum erratum;
  ErratumStatus status = ErratumStatus::Undecided;
  std::string finding;  // the deciding numbers, in words (Markdown: evidence ids in code spans)
};

// The errata list (errata.cpp), in paper order.
const std::vector<Erratum>& errata_list();

// Judges one erratum on the results (also used by the tests with hand-made errata).
ErratumFinding judge_erratum(const Erratum& e, const Results& r);
std::vector<ErratumFinding> judge_errata(const Results& r);

// Evidence matching a reference (exact id, or every id starting with the prefix before a final '*').
std::vector<const Evidence*> find_evidence(const Results& r, const EvidenceRef& ref);

}  // namespace afsmc::reports
