#pragma once
// The places where the paper's printed equations and text differ from what is right, each decided by
// evidence where a computation can decide it: the printed form's check must FAIL and the derived form's
// check must PASS for the erratum to be confirmed. Text-only slips (names, units, figure numbers) are
// "editorial": no computation decides them, and the report says so.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "campaign/results.hpp"
#include "common/enum_names.hpp"
#include "control/controller_config.hpp"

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

// What kind of fault a confirmed erratum or a refuted statement is, so that a count of them weighs them
// (in this order): an error of the model or the argument (what is printed is wrong, and it matters); a
// statement that depends on parameters the paper does not state (false at the study's choice, possibly met
// at another); a consequence (wrong only because another printed statement is); a misprint (the argument
// goes through with the evident reading).
enum class FaultKind { Error, DependsOnParameters, Consequence, Misprint };
inline constexpr EnumNames<FaultKind, 4> kFaultKindNames{
    {{FaultKind::Error, "error"},
     {FaultKind::DependsOnParameters, "depends on unstated parameters"},
     {FaultKind::Consequence, "consequence"},
     {FaultKind::Misprint, "misprint"}}};
static_assert(names_in_order(kFaultKindNames));
inline const char* to_string(FaultKind k) { return name_in(kFaultKindNames, k, "error"); }
// The more serious of two kinds (the order above).
FaultKind most_serious(FaultKind a, FaultKind b);

struct Erratum {
  std::string place;                        // "eq. (2), A13 and A31"
  PaperItems paper_items;                   // the paper's items it is about, as data
  std::string printed;                      // what the paper prints
  std::string derived;                      // what is right, and why
  std::vector<EvidenceRef> printed_checks;  // must FAIL: the printed form does not hold
  std::vector<EvidenceRef> derived_checks;  // must PASS: the derived form holds
  // A fact decided by plain arithmetic on the configuration (Table 1), instead of evidence: sets the
  // status and returns the finding. Empty for evidence-decided and editorial errata.
  std::function<std::string(const campaign::Results&, ErratumStatus&)> fact;
  FaultKind kind = FaultKind::Error;
};

struct ErratumFinding {
  Erratum erratum;
  ErratumStatus status = ErratumStatus::Undecided;
  std::string finding;  // the deciding numbers, in words (Markdown: evidence ids in code spans)
};

// The errata list (errata.cpp), in paper order.
const std::vector<Erratum>& errata_list();

// Judges one erratum on the results (also used by the tests with hand-made errata).
ErratumFinding judge_erratum(const Erratum& e, const campaign::Results& r);
std::vector<ErratumFinding> judge_errata(const campaign::Results& r);

// Figure 2's point symmetry: the mirror pairs of cells, (e set, e_dot set) and (-e, -e_dot), whose outputs differ
// (each pair once, in row order), and the finding in words ("3 of the 12 mirror pairs differ: (NL, PS) = M vs ...").
using RuleCell = std::array<int, 2>;
std::vector<std::pair<RuleCell, RuleCell>> point_symmetry_breaks(const control::RuleTable& t);
std::string point_symmetry_text(const control::RuleTable& t, const std::vector<std::pair<RuleCell, RuleCell>>& breaks);

// The first erratum whose printed-side checks include this evidence of group `group_key` (nullptr: none).
const Erratum* erratum_checked_by(const std::string& group_key, const Evidence& e);

// Evidence matching a reference (exact id, or every id starting with the prefix before a final '*').
std::vector<const Evidence*> find_evidence(const campaign::Results& r, const EvidenceRef& ref);

}  // namespace afsmc::reports
