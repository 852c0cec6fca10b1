// The report for its two readers, a reviewer ("is the paper's argument right?") and an engineer ("may this
// controller change merge?"): a refuted statement of the paper is weighed by what refutes it (reports/errata.hpp
// FaultKind: an error of the model or the argument, a claim that rests on parameters the paper never states, a
// consequence of another refuted statement, a misprint), the first screen answers both, the main report stays
// short and the detail goes to the appendix.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "campaign/claims.hpp"
#include "common/text_format.hpp"
#include "gate/scope.hpp"
#include "reports/errata.hpp"
#include "reports/figures.hpp"
#include "reports/report_sections.hpp"
#include "reports/svg_plot.hpp"
#include "reports/traceability.hpp"
#include "test_report_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::reports;
using namespace afsmc::campaign;
using namespace afsmc::gate;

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

TEST_CASE("the first screen lists each refuted statement by kind, most serious first: a misprint is not an error",
          "[report]") {
  const std::string h = headline(refuted_results());
  INFO(h);
  CHECK(h.find("**The paper**, judged on the scope it states: 6 of its 14 traced statements are refuted") !=
        std::string::npos);
  const auto at = [&](const std::string& line) {
    const auto p = h.find(line);
    CHECK(p != std::string::npos);
    return p;
  };
  const auto eq2 = at("- **eq. (2)**, error: erratum eq. (2), A13 and A31; ");
  const auto eq3 = at("- **eq. (3)**, error: erratum eq. (3), the term in lambda; `errata.eq3.printed_law.O8` FAIL");
  const auto s4 = at("- **Section 4, Figures 3-4**, depends on unstated parameters: `claim.settling` FAIL, ");
  const auto eq8 = at("- **eq. (8)**, consequence: `errata.eq3.printed_law.O8` FAIL");
  const auto fig2 = at("- **Figure 2**, misprint: erratum Figure 2, point symmetry\n");
  const auto eq6 = at("- **eq. (6)**, misprint: erratum eq. (6)\n");
  CHECK(eq2 < eq3);
  CHECK(eq3 < s4);
  CHECK(s4 < eq8);
  CHECK(eq8 < fig2);
  CHECK(fig2 < eq6);
  // Without those refutations their lines are gone.
  const std::string fewer = headline(test::results());
  CHECK(fewer.find("consequence") == std::string::npos);
  CHECK(fewer.find("- **Figure 2**, misprint") != std::string::npos);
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
  CHECK(headline(r).find("The trajectory certificates (R.") == std::string::npos);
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

TEST_CASE("the first screen's phase plane: log axes, the runs' starts, the proof region's and B's corners",
          "[report]") {
  // The renderer: on a log x axis 1e-3 lies halfway between 1e-4 and 1e-2; a points-only series draws dots.
  PlotFigure f;
  f.log_x = true;
  PlotPanel p;
  p.log_y = true;
  PlotSeries line, dots;
  line.x = {1e-4, 1e-3, 1e-2, 0.0};  // 0 has no logarithm: not drawn
  line.y = {1.0, 1.0, 1.0, 1.0};
  dots.points_only = true;
  dots.x = {1e-3};
  dots.y = {1.0};
  p.series = {line, dots};
  f.panels = {p};
  const std::string svg = render_svg(f);
  const auto x_of = [&](const std::string& key) {
    const auto at = svg.find(key);
    REQUIRE(at != std::string::npos);
    return std::stod(svg.substr(at + key.size()));
  };
  const double x0 = x_of("d=\"M"), x2 = x_of(" L");  // the path's first two points: 1e-4 and 1e-3
  const double dot = x_of("<circle cx=\"");
  CHECK(dot == Approx(x2).margin(0.1));
  CHECK(x2 > x0);
  const auto third = svg.find(" L", svg.find(" L") + 2);  // the third point, 1e-2, an equal step on a log axis
  REQUIRE(third != std::string::npos);
  CHECK(std::stod(svg.substr(third + 2)) - x2 == Approx(x2 - x0).margin(0.2));
  // The figure from results: one panel per joint, each run's path and start, the region's corner at e_max.
  const Results r = test::results();
  const auto figs = phase_plane_figures(r);
  REQUIRE(figs.size() == 1);
  REQUIRE(figs[0].figure.panels.size() == 3);
  const auto& series = figs[0].figure.panels[0].series;
  const auto named = [&](const std::string& label) {
    return std::find_if(series.begin(), series.end(), [&](const PlotSeries& s) { return s.label == label; });
  };
  REQUIRE(named("constant") != series.end());
  REQUIRE(named("constant start") != series.end());
  CHECK(named("constant start")->points_only);
  REQUIRE(named("proof region") != series.end());
  CHECK(named("proof region")->x[1] == r.study.region.e_max[0]);
  // B's corner only where R.invariant is certified and names its set.
  CHECK(named("B") != series.end());
  Results uncertified = r;
  for (auto& e : uncertified.group("certificates")->items)
    if (e.id == "R.invariant") e.verdict = Verdict::Inconclusive;
  const auto without_figs = phase_plane_figures(uncertified);
  REQUIRE(without_figs.size() == 1);
  const auto& without = without_figs[0].figure.panels[0].series;
  CHECK(std::none_of(without.begin(), without.end(), [](const PlotSeries& s) { return s.label == "B"; }));
  // No run of the controller under test: no figure.
  Results none = r;
  none.runs.clear();
  CHECK(phase_plane_figures(none).empty());
}

TEST_CASE("the committed report: the first screen within 40 lines, the main report within 400", "[report]") {
  std::ifstream in(std::filesystem::path(AFSMC_SOURCE_DIR) / "reports/default/stability.md");
  REQUIRE(in.good());
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  CHECK(lines.size() <= 400);
  const auto summary = std::find(lines.begin(), lines.end(), "## Verdict summary");
  REQUIRE(summary != lines.end());
  CHECK(summary - lines.begin() <= 40);  // the headline, both answers, the picture, the runs' table, contents
  std::string first_screen;
  for (auto it = lines.begin(); it != summary; ++it) first_screen += *it + "\n";
  CHECK(first_screen.find("**This controller**") != std::string::npos);
  CHECK(first_screen.find("**The paper**") != std::string::npos);
  CHECK(first_screen.find("](figures/phase-plane.svg)") != std::string::npos);
  std::ifstream appendix(std::filesystem::path(AFSMC_SOURCE_DIR) / "reports/default/stability-appendix.md");
  CHECK(appendix.good());
}

TEST_CASE("the assumptions table: one row per proof objective, following the study and the certificates", "[report]") {
  Results r = test::results();
  for (auto& e : r.group("certificates")->items)
    if (e.id == "R.invariant")
      for (int i = 1; i <= 3; ++i) e.figures["qd_des_max.joint" + std::to_string(i)] = 0.0;
  const std::string md = sections::assumptions_section(r);
  INFO(md);
  CHECK(md.find("| stability argument O5-O10 | the region | = nominal | none |") != std::string::npos);
  CHECK(md.find("| R.sampled | B's covering box | = nominal | none | references at rest (q\\_dot\\_des = 0) | "
                "sampled-data, torque held 1 ms |") != std::string::npos);
  // A disturbance and a model error in the region show in every argument row; a B not certified has no class.
  r.study.region.fext_max = Vec3<double>(5, 10, 5);
  r.study.region.parameter_deviation = 0.1;
  for (auto& e : r.group("certificates")->items)
    if (e.id == "R.invariant") e.verdict = Verdict::Inconclusive;
  const std::string robust = sections::assumptions_section(r);
  CHECK(robust.find("| certificates C.\\* | the region (conditions: its sliding domain D) | nominal x(1 +- 0.1) | "
                    "\\|f\\_ext\\| \\<= \\[5, 10, 5\\] |") != std::string::npos);
  CHECK(robust.find("R.invariant not certified") != std::string::npos);
  // The main report carries it; the region string is printed once there, in the headline.
  const std::string main = render_stability_md(test::results(), RenderOptions{});
  CHECK(main.find("## Assumptions of each proof objective") != std::string::npos);
  const std::string region = md_escape(region_line(test::results().study));
  CHECK(main.find(region) != std::string::npos);
  CHECK(main.find(region, main.find(region) + 1) == std::string::npos);
}

TEST_CASE("the committed report never says both that the torque hold is covered and that it is not", "[report]") {
  std::string all;
  for (const char* f : {"reports/default/stability.md", "reports/default/stability-appendix.md"}) {
    std::ifstream in(std::filesystem::path(AFSMC_SOURCE_DIR) / f);
    REQUIRE(in.good());
    std::stringstream ss;
    ss << in.rdbuf();
    all += ss.str();
  }
  // R.sampled certifies the 1 ms hold on the default study (its row in the verdict summary): no sentence may deny it.
  REQUIRE(all.find("| certificates | `R.sampled` | **PASS** | certified |") != std::string::npos);
  for (const char* denial : {"torque hold is not covered", "hold is not covered", "1 ms torque hold is not"})
    CHECK(all.find(denial) == std::string::npos);
}
