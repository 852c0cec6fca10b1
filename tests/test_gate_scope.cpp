// Verdicts that say what they mean: the paper's statements judged on their own scope (errata experiments
// that do not depend on the study's region), strength and scope next to every verdict, the region in the
// headline, and the scenarios against the region. Each test fails on the behaviour it replaced.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "campaign/collect.hpp"
#include "campaign/errata_experiments.hpp"
#include "gate/gate.hpp"
#include "gate/gate_text.hpp"
#include "gate/scope.hpp"
#include "reports/committed_report.hpp"
#include "reports/errata.hpp"
#include "reports/markdown.hpp"
#include "reports/report_sections.hpp"
#include "reports/traceability.hpp"
#include "study/load.hpp"
#include "test_report_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::reports;
using namespace afsmc::campaign;
using namespace afsmc::gate;

namespace {

bool has_text(const std::string& s, const std::string& x) { return s.find(x) != std::string::npos; }

const TraceRow& row_of(const std::vector<TraceRow>& rows, const std::string& item) {
  for (const auto& r : rows)
    if (r.item.item == item) return r;
  FAIL("no traceability row " << item);
  return rows.front();
}

const ErratumFinding& erratum(const std::vector<ErratumFinding>& fs, const std::string& place) {
  for (const auto& f : fs)
    if (f.erratum.place == place) return f;
  FAIL("no erratum " << place);
  return fs.front();
}

}  // namespace

TEST_CASE("a row whose printed statement fails never reads as holding, whatever the study's checks say", "[report]") {
  auto r = test::results();
  // The study's scenario check passes (the run reached its end) while the paper's claim fails.
  r.groups.push_back({"claims",
                      "The paper's claims",
                      false,
                      {test::ev("claim.settling", "Section 4, Figures 3-4", {PaperItem::Section4Constant},
                                Verdict::Fail, 2.17, 0.5)}});
  auto rows = trace(r);
  RowJudgement j = judge_row(row_of(rows, "Section 4, Figures 3-4"), r);
  CHECK(j.study == Verdict::Pass);
  CHECK(j.statement == StatementStatus::Refuted);
  REQUIRE(j.deciding != nullptr);
  CHECK(j.deciding->id == "claim.settling");
  r.group("claims")->items[0].verdict = Verdict::Pass;
  rows = trace(r);
  CHECK(judge_row(row_of(rows, "Section 4, Figures 3-4"), r).statement == StatementStatus::Supported);
  // The rendered row states the refutation, not the study's PASS, as the paper's statement.
  r.group("claims")->items[0].verdict = Verdict::Fail;
  const std::string md = sections::traceability_section(r);
  const auto line_at = md.find("| Section 4, Figures 3-4 |");
  REQUIRE(line_at != std::string::npos);
  const std::string line = md.substr(line_at, md.find('\n', line_at) - line_at);
  CHECK(has_text(line, "**refuted: depends on unstated parameters**"));
}

TEST_CASE("eqs. (6), (7): a printed form wrong at every point refutes the row although the identity passes",
          "[report]") {
  auto r = test::results();
  for (auto& e : r.group("obligations")->items)
    if (e.id == "O6") e.figures["points_printed_form_wrong"] = 10;
  const auto rows = trace(r);
  const RowJudgement j = judge_row(row_of(rows, "eq. (6)"), r);
  CHECK(j.study == Verdict::Pass);
  CHECK(j.statement == StatementStatus::Refuted);
  for (auto& e : r.group("obligations")->items)
    if (e.id == "O6") e.figures["points_printed_form_wrong"] = 0;
  CHECK(judge_row(row_of(trace(r), "eq. (6)"), r).statement != StatementStatus::Refuted);
}

TEST_CASE("default study: eq. (2) A11/A33, A22/D2 and eq. (10) errata are confirmed on the paper's scope", "[report]") {
  study::Study s = study::default_study();
  s.proof.samples = 256;
  Results r;
  r.study = s;
  for (auto& g : reference_model_groups(s)) r.groups.push_back(std::move(g));
  r.groups.push_back({"errata", "Experiments behind the errata", false, errata_experiments(s)});
  const auto fs = judge_errata(r);
  // On the study's region (target +- 0.5) the printed M is positive definite; over the workspace it is not.
  CHECK(erratum(fs, "eq. (2), A11 and A33").status == ErratumStatus::Confirmed);
  CHECK(erratum(fs, "eq. (2), A22 against D2").status == ErratumStatus::Confirmed);
  CHECK(erratum(fs, "eq. (10) and the sentence after it").status == ErratumStatus::Confirmed);
  const Evidence* sim = r.find("errata.eq2.printed_simulation");
  REQUIRE(sim != nullptr);
  CHECK(sim->verdict == Verdict::Fail);
  CHECK(sim->worst < 1.0);  // the printed run stops within its first second (t = 0.38 s)
  const Evidence* global = r.find("errata.eq10.global");
  REQUIRE(global != nullptr);
  CHECK(global->worst > 0.0);  // dV/dt > 0 found outside the boundary layer
  CHECK(std::isfinite(global->figures.at("rho_star")));
  // beta2 grows with K under the fuzzy tuner; with a constant lambda it is 0 at every scale.
  const Evidence* ks = r.find("errata.k_scaling");
  REQUIRE(ks != nullptr);
  CHECK(ks->verdict == Verdict::Fail);
  CHECK(ks->worst > 50.0);  // beta2(100 K) / beta2(K)
  // The study's region alone would not have decided them: the same checks on the region's box pass.
  const Evidence* pd = nullptr;
  for (const auto& e : r.group("model.reference.printed")->items)
    if (e.id == "model.positive_definite") pd = &e;
  REQUIRE(pd != nullptr);
  CHECK(pd->worst < 0.0);
}

TEST_CASE("beta2 does not grow with K when lambda is constant", "[report]") {
  study::Study s = study::default_study();
  s.proof.samples = 256;
  s.controller.kind = control::ControllerKind::Smc;
  for (const auto& e : errata_experiments(s))
    if (e.id == "errata.k_scaling") CHECK(e.verdict == Verdict::Pass);
}

TEST_CASE("eq. (10) on the paper's scope: the crossing radius is finite exactly when beta1 > 0", "[report]") {
  // The ray argument: LHS <= rho sum K / sqrt(3), RHS >= 1/2 beta1 rho^2.
  CHECK(std::isinf(eq10_crossing_radius(530.0, 0.0)));
  CHECK(eq10_crossing_radius(530.0, 324.8) == Approx(2.0 * 530.0 / (std::sqrt(3.0) * 324.8)));
}

TEST_CASE("eq. (9) without f_ext: FAIL with the scenarios' disturbance, not judged without one", "[report]") {
  study::Study s = study::default_study();
  Evidence o9 = make_evidence("O9.bound", "eq. (9)", {PaperItem::Eq9}, "");
  o9.figures["beta1"] = 86.4;
  const std::vector<Evidence> ob{o9};
  auto ev = errata_experiments_with_constants(s, &ob);
  REQUIRE(ev.size() == 1);
  CHECK(ev[0].verdict == Verdict::Fail);
  CHECK(ev[0].worst > 0.0);
  CHECK(errata_experiments_with_constants(s, nullptr)[0].verdict == Verdict::Inconclusive);
  for (auto& sc : s.scenarios) sc.disturbance.kind = control::DisturbanceKind::None;
  CHECK(errata_experiments_with_constants(s, &ob)[0].verdict == Verdict::Inconclusive);
}

TEST_CASE("the headline states strength and region, certified only when every obligation is", "[report]") {
  auto r = test::results();
  for (auto& e : r.group("obligations")->items) e.strength = Strength::Searched;
  std::string h = sections::headline(r);
  CHECK(has_text(h, "**Overall verdict: PASS** (searched, not certified) over the region q = "));
  CHECK(has_text(h, "no disturbance, exact model"));
  CHECK_FALSE(has_text(h, "proven"));
  for (auto& e : r.group("obligations")->items) e.strength = Strength::Certified;
  h = sections::headline(r);
  CHECK(has_text(h, "**Overall verdict: PASS** (stability argument certified)"));
  r.group("obligations")->items[0].strength = Strength::Sampled;
  CHECK(has_text(sections::headline(r), "(searched, not certified)"));
}

TEST_CASE("the headline says certified when the certificates of the argument's conditions are, not before",
          "[report]") {
  auto r = test::results();  // the fixture's C.O10.decrease is INCONCLUSIVE
  for (auto& e : r.group("obligations")->items) e.strength = Strength::Searched;
  CHECK(has_text(sections::headline(r), "(searched, not certified)"));
  Evidence* decrease = nullptr;
  for (auto& e : r.group("certificates")->items)
    if (e.id == "C.O10.decrease") decrease = &e;
  REQUIRE(decrease);
  decrease->verdict = Verdict::Pass;
  decrease->strength = Strength::Certified;
  std::string h = sections::headline(r);
  CHECK(has_text(h, "**Overall verdict: PASS** (stability argument certified)"));
  CHECK(has_text(h, "its identities O6-O8 checked pointwise"));
  CHECK(has_text(gate_summary_markdown(judge_gate(r, GateOptions{}), r),
                 "## afsmc gate: PASS (stability argument certified)"));
  for (const std::string& id : argument_certificates()) {
    auto copy = r;
    for (auto& e : copy.group("certificates")->items)
      if (e.id == id) e.strength = Strength::Searched;  // a PASS that is only searched certifies nothing
    INFO(id);
    CHECK(has_text(sections::headline(copy), "(searched, not certified)"));
  }
}

TEST_CASE("the headline says certified in the corrected form where only (9') and (10') certify the decrease",
          "[report]") {
  auto r = test::results();
  for (auto& e : r.group("obligations")->items) e.strength = Strength::Searched;
  auto& items = r.group("certificates")->items;
  for (auto& e : items) {
    if (e.id == "C.O9.bound") e.verdict = Verdict::Fail;  // the print's (9) under a disturbance (an erratum)
    if (e.id == "C.O10.decrease") e.verdict = Verdict::Pass, e.strength = Strength::Certified;
  }
  for (const char* id : {"C.O9.force", "C.O9.bound.robust", "C.O10.adequacy.robust"}) {
    Evidence e = test::ev(id, "eq. (9')", {PaperItem::Eq9}, Verdict::Pass);
    e.strength = Strength::Certified;
    items.push_back(e);
  }
  CHECK(argument_strength(r) == Strength::Certified);
  CHECK(argument_certified_corrected(r));
  const std::string h = sections::headline(r);
  CHECK(has_text(h, "(stability argument certified in its corrected form, eqs. (9') and (10'))"));
  CHECK(has_text(h, "**Robust scope**"));
  CHECK(has_text(h, "(9'), (10') and the decrease of V"));
  // Each of the corrected argument's certificates is needed: one only searched certifies nothing.
  for (const std::string& id : corrected_argument_certificates()) {
    auto copy = r;
    for (auto& e : copy.group("certificates")->items)
      if (e.id == id) e.strength = Strength::Searched;
    INFO(id);
    CHECK_FALSE(argument_certified_corrected(copy));
    CHECK(has_text(sections::headline(copy), "(searched, not certified)"));
    CHECK_FALSE(has_text(sections::headline(copy), "Robust scope"));
  }
}

TEST_CASE("the gate's summary and JUnit carry strength and scope", "[report][gate]") {
  auto r = test::results();
  for (auto& e : r.group("obligations")->items) e.strength = Strength::Searched;
  const GateOutcome g = judge_gate(r, GateOptions{});
  const std::string md = gate_summary_markdown(g, r);
  CHECK(has_text(md, "## afsmc gate: PASS (searched, not certified)"));
  CHECK(has_text(md, "| suite | case | verdict | strength | scope | key figure |"));
  CHECK(has_text(md, "Over the region q = "));
  const std::string x = junit_xml(g, r);
  CHECK(has_text(x, "<property name=\"strength\" value=\"searched\"/>"));
  CHECK(has_text(x, "<property name=\"scope\" value=\"the study&apos;s region\"/>"));
}

TEST_CASE("trajectories against the region: entry time 0 inside from the start, none when it ends outside",
          "[report]") {
  auto r = test::results();
  // The fixture's run goes from e = 1 to e = exp(-5): outside the default region (|e| <= 0.02) throughout.
  auto t = trajectories_in_region(r);
  REQUIRE(t.size() == 1);
  CHECK_FALSE(t[0].starts_inside);
  CHECK(std::isnan(t[0].entry_time));
  CHECK(t[0].max_e_over_bound[0] == Approx(1.0 / 0.02));
  // A run that sits at the target with zero error is inside from its first sample.
  auto& run = r.runs[0];
  for (auto& x : run.series) {
    x.q = 0.5 * (r.study.region.q_lo + r.study.region.q_hi);
    x.e.setZero();
    x.qd.setZero();
    x.qd_des.setZero();
  }
  t = trajectories_in_region(r);
  CHECK(t[0].starts_inside);
  CHECK(t[0].entry_time == 0.0);
}

TEST_CASE("the committed report links no file that is not committed, and no shipped configuration says provably",
          "[report]") {
  const auto spec = committed_report_spec();
  const std::string md = render_stability_md(test::results(), spec.render);
  CHECK_FALSE(has_text(md, "](timings.md)"));
  CHECK(has_text(render_stability_md(test::results(), RenderOptions{}), "[Timings](timings.md)"));
  for (const char* f :
       {"default.toml", "workspace.toml", "disturbed.toml", "paper-printed.toml", "smc.toml", "ctc.toml"}) {
    std::ifstream in(std::string(AFSMC_SOURCE_DIR) + "/configs/" + f);
    std::stringstream ss;
    ss << in.rdbuf();
    INFO(f);
    CHECK_FALSE(has_text(ss.str(), "provabl"));
  }
}
