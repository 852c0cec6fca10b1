// A refuted statement of the paper is weighed by what refutes it (reports/errata.hpp FaultKind): an error of
// the model or the argument, a claim that rests on parameters the paper never states, a consequence of another
// refuted statement, a misprint. The headline counts them apart, so a misprint is not counted as an error.
#include <algorithm>
#include <catch2/catch.hpp>

#include "reports/claims.hpp"
#include "reports/errata.hpp"
#include "reports/report_sections.hpp"
#include "reports/traceability.hpp"
#include "test_report_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::reports;
using afsmc::reports::sections::headline;
using afsmc::test::ev;

namespace {

RowJudgement judged(const Results& r, PaperItem item) {
  for (const auto& row : trace(r))
    if (row.item.id == item) return judge_row(row, r);
  FAIL("no row for " << to_string(item));
  return {};
}

Evidence* find(Results& r, const std::string& group, const std::string& id) {
  if (EvidenceGroup* g = r.group(group))
    for (auto& e : g->items)
      if (e.id == id) return &e;
  return nullptr;
}

// The fixture with the evidence that confirms the errata of eqs. (3) and (6) and refutes Section 4's settling.
Results refuted_results() {
  Results r = test::results();
  find(r, "obligations", "O6")->figures["points_printed_form_wrong"] = 12;  // eq. (6) as printed fails
  r.groups.push_back(
      {"errata",
       "Experiments behind the errata",
       false,
       {ev("errata.eq3.printed_law.O8", "eq. (3), eq. (8)", {PaperItem::Eq3, PaperItem::Eq8}, Verdict::Fail),
        ev("errata.eq3.derived_law.O8", "eq. (3), eq. (8)", {PaperItem::Eq3, PaperItem::Eq8}, Verdict::Pass),
        ev("errata.eq3.printed_law.simulation", "eq. (3)", {PaperItem::Eq3}, Verdict::Fail),
        ev("errata.eq3.derived_law.simulation", "eq. (3)", {PaperItem::Eq3}, Verdict::Pass)}});
  r.groups.push_back({"claims",
                      "The paper's claims",
                      false,
                      {ev("claim.settling", "Section 4, Figures 3-4", {PaperItem::Section4Constant}, Verdict::Fail)}});
  return r;
}

}  // namespace

TEST_CASE("each refuted statement carries the kind of what refutes it", "[report]") {
  const Results r = refuted_results();
  const RowJudgement eq2 = judged(r, PaperItem::Eq2), eq3 = judged(r, PaperItem::Eq3), eq6 = judged(r, PaperItem::Eq6),
                     eq8 = judged(r, PaperItem::Eq8), s4 = judged(r, PaperItem::Section4Constant);
  for (const RowJudgement* j : {&eq2, &eq3, &eq6, &eq8, &s4}) CHECK(j->statement == StatementStatus::Refuted);
  CHECK(eq2.kind == FaultKind::Error);  // the printed M is not symmetric
  CHECK(eq3.kind == FaultKind::Error);  // its own erratum, the sign of lambda e_dot
  CHECK(eq6.kind == FaultKind::Misprint);
  CHECK(eq8.kind == FaultKind::Consequence);  // refuted only by eq. (3)'s erratum's check
  CHECK(s4.kind == FaultKind::DependsOnParameters);
  // Without its printed form's failure, eq. (6) is not refuted at all (the check can go either way).
  Results fixed = r;
  find(fixed, "obligations", "O6")->figures["points_printed_form_wrong"] = 0;
  CHECK(judged(fixed, PaperItem::Eq6).statement != StatementStatus::Refuted);
  // A misprint's kind is what the row says: an erratum of the same place made an error would make it one.
  CHECK(most_serious(FaultKind::Misprint, FaultKind::Error) == FaultKind::Error);
  CHECK(most_serious(FaultKind::Consequence, FaultKind::DependsOnParameters) == FaultKind::DependsOnParameters);
}

TEST_CASE("the headline counts refuted statements by kind: a misprint is not an error", "[report]") {
  const std::string h = headline(refuted_results());
  INFO(h);
  CHECK(h.find("are refuted on their own scope: 2 errors of the model or the argument (eq. (2), eq. (3)); 1 claim "
               "that depends on parameters the paper does not state (Section 4, Figures 3-4); 1 consequence of "
               "another refuted statement (eq. (8)); 2 misprints (Figure 2, eq. (6))") != std::string::npos);
  // Without those refutations the kinds they brought are gone from the sentence.
  const std::string fewer = headline(test::results());
  INFO(fewer);
  CHECK(fewer.find("consequence") == std::string::npos);
  CHECK(fewer.find("1 misprint (Figure 2)") != std::string::npos);
}

TEST_CASE("the headline names the reference class of the trajectory certificates and the runs' distance", "[report]") {
  Results r = test::results();
  Evidence* inv = find(r, "certificates", "R.invariant");
  REQUIRE(inv != nullptr);
  for (int i = 1; i <= 3; ++i) inv->figures["qd_des_max.joint" + std::to_string(i)] = 0.0;
  CHECK(headline(r).find("hold for references at rest only") != std::string::npos);
  for (int i = 1; i <= 3; ++i) inv->figures["qd_des_max.joint" + std::to_string(i)] = 0.25;
  const std::string moving = headline(r);
  CHECK(moving.find("at rest") == std::string::npos);
  CHECK(moving.find("references with \\|q\\_dot\\_des,i\\| \\<= 0.25 only") != std::string::npos);
  // Not certified: no class is claimed.
  inv->verdict = Verdict::Inconclusive;
  CHECK(headline(r).find("trajectory certificates (R.*) hold") == std::string::npos);
}

TEST_CASE("Figure 2's point symmetry: the printed table breaks it in three pairs, a symmetric one in none",
          "[report]") {
  const auto breaks = point_symmetry_breaks(control::kFigure2Rules);
  REQUIRE(breaks.size() == 3);
  CHECK(point_symmetry_text(control::kFigure2Rules, breaks) ==
        "3 of the 12 mirror pairs differ: (NL, PS) = M vs (PL, NS) = MS; (NL, PL) = MS vs (PL, NL) = S; "
        "(NS, PL) = S vs (PS, NL) = MS");
  // The table made symmetric (each broken cell given its mirror's output): the check passes.
  control::RuleTable mended = control::kFigure2Rules;
  for (const auto& [c, m] : breaks)
    mended[static_cast<std::size_t>(m[0])][static_cast<std::size_t>(m[1])] =
        mended[static_cast<std::size_t>(c[0])][static_cast<std::size_t>(c[1])];
  CHECK(point_symmetry_breaks(mended).empty());
  // The erratum is confirmed on the printed table, and refutes Figure 2 as a misprint.
  const Results r = test::results();
  const RowJudgement fig2 = judged(r, PaperItem::Figure2);
  CHECK(fig2.statement == StatementStatus::Refuted);
  CHECK(fig2.kind == FaultKind::Misprint);
  CHECK(fig2.statement_reason.find("Figure 2, point symmetry") != std::string::npos);
}

namespace {
Evidence claim_of(const Results& r, const std::string& id) {
  for (const Evidence& e : judge_claims(r, ClaimSettings{}))
    if (e.id == id) return e;
  FAIL("no " << id);
  return Evidence{};
}
}  // namespace

TEST_CASE("Section 4's 0.5 s against physics: joint 3's braking force, feasible or not within the actuators",
          "[report]") {
  Results r = test::results();  // constant run: joint 3 from 0 to 1 m
  const double m3 = r.study.plant.params.m3;
  Evidence e = claim_of(r, "claim.settling_feasibility");
  CHECK(e.strength == Strength::Fact);
  CHECK(e.verdict == Verdict::Pass);  // no actuator limit
  CHECK(e.figures.at("braking_force_needed") == Approx(2 * m3 * 1.0 / 0.25));
  CHECK(e.figures.at("bang_bang_force") == Approx(4 * m3 * 1.0 / 0.25));
  CHECK(e.notes.back().find("out of reach") != std::string::npos);  // the run's peak 10 N is far below
  r.study.plant.torque_limit[2] = 100.0;
  CHECK(claim_of(r, "claim.settling_feasibility").verdict == Verdict::Fail);
  // Where the bound's assumptions fail it decides nothing: friction on q3, the printed model, an inward move.
  Results friction = test::results();
  friction.study.plant.params.viscous[2] = 1.0;
  CHECK(claim_of(friction, "claim.settling_feasibility").verdict == Verdict::Inconclusive);
  Results printed = test::results();
  printed.study.plant.variant = model::Variant::Printed;
  CHECK(claim_of(printed, "claim.settling_feasibility").verdict == Verdict::Inconclusive);
  Results inward = test::results();
  for (auto& s : inward.runs[0].series) s.q_des[2] = -1.0;
  CHECK(claim_of(inward, "claim.settling_feasibility").verdict == Verdict::Inconclusive);
}

TEST_CASE("Section 5 over the Monte Carlo draws: better beyond the interval, a tie within 5 %, worse beyond it",
          "[report]") {
  Results r = test::results();
  MonteCarloComparison m;
  m.baseline = "ctc";
  m.paired = 64;
  m.mean_baseline = {1.0, 1.0, 1.0};
  m.mean_under_test = {0.8, 0.8, 0.8};
  m.mean_difference = {-0.2, -0.2, -0.2};
  m.half_width = {0.05, 0.05, 0.05};
  r.monte_carlo_comparison = {m};
  CHECK(claim_of(r, "claim.better_than_ctc_monte_carlo").verdict == Verdict::Pass);
  r.monte_carlo_comparison[0].mean_difference = {-0.2, 0.01, -0.2};  // joint 2: a tie (+1 % +- 5 %)
  const Evidence tie = claim_of(r, "claim.better_than_ctc_monte_carlo");
  CHECK(tie.verdict == Verdict::Inconclusive);
  CHECK(tie.notes.back().find("a tie") != std::string::npos);
  r.monte_carlo_comparison[0].mean_difference = {-0.2, 0.2, -0.2};  // joint 2 worse by 20 % +- 5 %
  CHECK(claim_of(r, "claim.better_than_ctc_monte_carlo").verdict == Verdict::Fail);
  r.monte_carlo_comparison[0].failed = 1;  // a run that did not end ok: undecided
  CHECK(claim_of(r, "claim.better_than_ctc_monte_carlo").verdict == Verdict::Inconclusive);
  // Only about the paper's controller.
  r.controller = "smc";
  for (const Evidence& e : judge_claims(r, ClaimSettings{})) CHECK(e.id != "claim.better_than_ctc_monte_carlo");
}
