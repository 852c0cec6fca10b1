// The report's rendering on hand-made results: text formatting and escapes, SVG figures, traceability,
// errata and claims judgements (each shown to fail where it must), and stability.md's sections.
#include <catch2/catch.hpp>

#include "campaign/claims.hpp"
#include "common/text_format.hpp"
#include "reports/errata.hpp"
#include "reports/figures.hpp"
#include "reports/markdown.hpp"
#include "reports/svg_plot.hpp"
#include "reports/traceability.hpp"
#include "test_report_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::reports;
using namespace afsmc::campaign;

namespace {
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

TEST_CASE("numbers are formatted deterministically, NaN as n/a", "[report]") {
  CHECK(fmt_num(0.123456789) == "0.1235");
  CHECK(fmt_num(-0.0) == "0");
  CHECK(fmt_num(1e-20) == "1e-20");
  CHECK(fmt_num(std::nan("")) == "n/a");
  CHECK(fmt_num(std::numeric_limits<double>::infinity()) == "inf");
  CHECK(fmt_exact(0.1) == "0.10000000000000001");
  CHECK(fmt_vec({1.0, 2.5}) == "[1, 2.5]");
}

TEST_CASE("Markdown escapes keep table cells and emphasis intact", "[report]") {
  CHECK(md_escape("a|b") == "a\\|b");
  CHECK(md_escape("x_1 * y") == "x\\_1 \\* y");
  CHECK(md_escape("<script>") == "\\<script\\>");
  CHECK(md_escape("# not a heading") == "\\# not a heading");
  CHECK(md_escape("a # b") == "a # b");
  CHECK(md_escape("line\nbreak") == "line break");
  CHECK(md_code("O5.symmetric") == "`O5.symmetric`");
  CHECK(md_code("a`b") == "``a`b``");
  CHECK(md_code("a|b") == "`a\\|b`");
  CHECK(md_anchor("Obligation O10") == "obligation-o10");
  CHECK(md_anchor("The paper's claims") == "the-papers-claims");
  CHECK(md_anchor("Property group P.model") == "property-group-pmodel");
}

TEST_CASE("XML escapes every special character and drops what XML forbids", "[report][gate]") {
  CHECK(xml_escape("a<b & \"c\" 'd'>") == "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  CHECK(xml_escape(std::string("x\x01y")) == "xy");
  CHECK(xml_escape("θ̇") == "θ̇");                  // valid UTF-8 is kept
  CHECK(xml_escape(std::string("\xff")) == "?");  // invalid UTF-8 is replaced
}

TEST_CASE("FNV-1a 64 matches the reference values", "[report]") {
  CHECK(fnv1a64_hex("") == "cbf29ce484222325");
  CHECK(fnv1a64_hex("a") == "af63dc4c8601ec8c");
  CHECK(fnv1a64_hex("a") != fnv1a64_hex("b"));
}

TEST_CASE("SVG plots: nice ticks, envelope-keeping thinning, breaks at non-finite points", "[report]") {
  const auto t = nice_ticks(0.0, 5.0, 5);
  REQUIRE(t.size() == 6);
  CHECK(t.front() == 0.0);
  CHECK(t.back() == Approx(5.0));
  std::vector<double> y(10000, 0.0);
  y[1234] = 7.0;
  y[8765] = -3.0;
  const auto keep = thin_indices(y, 100);
  CHECK(keep.size() <= 110);
  CHECK(std::find(keep.begin(), keep.end(), 1234u) != keep.end());  // the spike survives
  CHECK(std::find(keep.begin(), keep.end(), 8765u) != keep.end());

  PlotFigure f;
  f.title = "a <title> & more";
  f.panels.push_back({"p", "y", {{"s", {0, 1, 2, 3}, {0, 1, std::nan(""), 3}, false, -1}}, false});
  const std::string svg = render_svg(f);
  CHECK(contains(svg, "a &lt;title&gt; &amp; more"));
  CHECK(contains(svg, " M"));  // the NaN starts a new sub-path
  CHECK(render_svg(f) == svg);
}

TEST_CASE("traceability lists the evidence of each paper item", "[report]") {
  const auto r = test::results();
  const auto rows = trace(r);
  const auto eq1 = std::find_if(rows.begin(), rows.end(), [](const TraceRow& x) { return x.item.item == "eq. (1)"; });
  REQUIRE(eq1 != rows.end());
  CHECK(eq1->evidence.size() >= 3);  // model checks of the plant and the references, P.model.*
  const auto eq3 = std::find_if(rows.begin(), rows.end(), [](const TraceRow& x) { return x.item.item == "eq. (3)"; });
  CHECK(eq3->evidence.empty());  // nothing in the fixture covers eq. (3): shown as "no check"
}

TEST_CASE("an erratum is confirmed only when the printed check fails and the derived one passes", "[report]") {
  auto r = test::results();
  const Erratum e{"eq. (2)",
                  {PaperItem::Eq2},
                  "asymmetric",
                  "symmetric",
                  {{"model.reference.printed", "model.symmetry"}},
                  {{"model.reference.lagrangian", "model.symmetry"}},
                  {}};
  CHECK(judge_erratum(e, r).status == ErratumStatus::Confirmed);
  r.group("model.reference.printed")->items[0].verdict = Verdict::Pass;  // the print would hold
  CHECK(judge_erratum(e, r).status == ErratumStatus::NotConfirmed);
  r.group("model.reference.printed")->items[0].verdict = Verdict::Inconclusive;
  CHECK(judge_erratum(e, r).status == ErratumStatus::Undecided);
  const Erratum missing{"x", {}, "p", "d", {{"obligations", "O99"}}, {}, {}};
  CHECK(judge_erratum(missing, r).status == ErratumStatus::Undecided);
  const Erratum editorial{"Section 4", {}, "ASMC", "AFSMC", {}, {}, {}};
  CHECK(judge_erratum(editorial, r).status == ErratumStatus::Editorial);
}

TEST_CASE("the Table 1 erratum is decided by the configured masses", "[report]") {
  auto r = test::results();
  const auto& list = errata_list();
  const auto t1 = std::find_if(list.begin(), list.end(), [](const Erratum& e) { return e.place == "Table 1"; });
  REQUIRE(t1 != list.end());
  CHECK(judge_erratum(*t1, r).status == ErratumStatus::Confirmed);
  r.study.plant.params.m1 = 40.0;
  CHECK(judge_erratum(*t1, r).status == ErratumStatus::NotConfirmed);
}

TEST_CASE("claims: settling, overshoot and comparison judged on the numbers, failing where they must", "[report]") {
  ClaimSettings c;
  auto find = [](const std::vector<Evidence>& ev, const std::string& id) {
    for (const auto& e : ev)
      if (e.id == id) return e;
    FAIL("no " << id);
    return Evidence{};
  };
  auto r = test::results();
  auto ev = judge_claims(r, c);
  CHECK(find(ev, "claim.settling").verdict == Verdict::Pass);  // 0.3 s < 0.5 s
  CHECK(find(ev, "claim.no_overshoot").verdict == Verdict::Pass);
  CHECK(find(ev, "claim.better_than_smc").verdict == Verdict::Pass);  // IAE 0.1 < 0.2
  CHECK(find(ev, "claim.better_than_ctc").verdict == Verdict::Pass);
  CHECK(find(ev, "claim.robust_uncertain").verdict == Verdict::Inconclusive);  // no such scenario
  CHECK(find(ev, "claim.robust_monte_carlo").verdict == Verdict::Inconclusive);

  for (auto& j : r.runs[0].metrics.joint) {
    j.settling_time = 0.8;
    j.overshoot_pct = 3.0;
    j.iae = 0.25;
  }
  ev = judge_claims(r, c);
  CHECK(find(ev, "claim.settling").verdict == Verdict::Fail);
  CHECK(find(ev, "claim.no_overshoot").verdict == Verdict::Fail);
  CHECK(find(ev, "claim.better_than_smc").verdict == Verdict::Fail);  // 0.25 > 0.2
  CHECK(find(ev, "claim.better_than_ctc").verdict == Verdict::Pass);  // 0.25 < 0.3

  r.runs[0].metrics.joint[1].settled = false;  // never settles: a failure, not a missing number
  r.runs[0].metrics.joint[1].settling_time = std::nan("");
  CHECK(find(judge_claims(r, c), "claim.settling").verdict == Verdict::Fail);
  r.runs[0].metrics.joint[1].settled = true;  // settled at a time that is not a number: nothing is known
  for (auto& j : r.runs[0].metrics.joint)
    if (std::isfinite(j.settling_time)) j.settling_time = 0.3;
  CHECK(find(judge_claims(r, c), "claim.settling").verdict == Verdict::Inconclusive);
  r.runs[0].ok = false;
  r.runs[0].status = "integrator_error";
  CHECK(find(judge_claims(r, c), "claim.settling").verdict == Verdict::Inconclusive);
}

TEST_CASE("the Monte Carlo robustness claim fails on a failed run and on a large final error", "[report]") {
  auto find = [](const std::vector<Evidence>& ev) {
    for (const auto& e : ev)
      if (e.id == "claim.robust_monte_carlo") return e;
    FAIL("no claim.robust_monte_carlo");
    return Evidence{};
  };
  ClaimSettings c;
  auto r = test::results();
  r.monte_carlo.ran = true;
  r.monte_carlo.summary.runs = 2;
  r.monte_carlo.summary.complete = 2;
  sim::MetricStatistics sse;
  sse.name = "steady_state_error";
  sse.max = {1e-4, 2e-4, 5e-4};
  r.monte_carlo.summary.metrics.push_back(sse);
  CHECK(find(judge_claims(r, c)).verdict == Verdict::Pass);
  r.monte_carlo.summary.metrics[0].max[1] = 0.5;  // far beyond the 1e-3 bound
  CHECK(find(judge_claims(r, c)).verdict == Verdict::Fail);
  r.monte_carlo.summary.metrics[0].max[1] = 2e-4;
  r.monte_carlo.summary.failures = 1;
  r.monte_carlo.summary.complete = 1;
  CHECK(find(judge_claims(r, c)).verdict == Verdict::Fail);
}

TEST_CASE("claim thresholds follow the boundary layer of the study", "[report]") {
  auto s = study::default_study();
  const ClaimSettings c = claim_settings(s);
  CHECK(c.error_bound[0] == Approx(0.05 / 4.0));  // phi / smallest singleton
  s.controller.switching.kind = control::Switching::Sign;
  CHECK(claim_settings(s).error_bound[0] == Approx(1e-3));
}

TEST_CASE("stability.md: summary rows per obligation and property group, escapes, overall verdict", "[report]") {
  auto r = test::results(Verdict::Fail);
  r.group("obligations")->items[0].claim = "a | pipe and *stars* <b>";
  const std::string md = render_stability_md(r, RenderOptions{});
  const std::string appendix = render_appendix_md(r, RenderOptions{});
  CHECK(contains(md, "**Overall verdict: FAIL**"));
  for (const char* o : {"`O5`", "`O6`", "`O7`", "`O8`", "`O9`", "`O10`", "`P.model`", "`P.fuzzy`", "`P.law`"})
    CHECK(contains(md, o));
  CHECK(contains(appendix, "a \\| pipe and \\*stars\\* \\<b\\>"));
  CHECK_FALSE(contains(md + appendix, "<b>"));
  CHECK(contains(md, "(stability-appendix.md#obligation-o10)"));  // the detail moved: the link names its file
  CHECK(contains(appendix, "### Obligation O10"));
  CHECK(contains(appendix, "](figures/constant-afsmc-positions.svg)"));
  CHECK(contains(md, "[Timings](timings.md)"));
  for (const char* section : {"## Verdict summary", "## Traceability", "## The paper's claims", "## Errata",
                              "## K analysis", "## Controller comparison", "## Monte Carlo robustness"})
    CHECK(contains(md, section));
  for (const char* section : {"## Model structural checks", "## Fuzzy tuner checks", "## Proof obligations",
                              "## Closed-loop scenarios", "## Property suite", "## Reproducibility", "## Timings"})
    CHECK(contains(appendix, section));
  // Every link to a heading points to one that exists, in the file it names.
  const auto headings = [](const std::string& doc) {
    std::vector<std::string> out;
    std::size_t h = 0;
    while ((h = doc.find("\n#", h)) != std::string::npos) {
      const auto line_end = doc.find('\n', h + 1);
      std::string line = doc.substr(h + 1, line_end - h - 1);
      out.push_back(md_anchor(line.substr(line.find(' ') + 1)));
      h = line_end;
    }
    return out;
  };
  const auto in_md = headings(md), in_appendix = headings(appendix);
  const auto check_links = [&](const std::string& doc, const std::vector<std::string>& own) {
    std::size_t pos = 0;
    while ((pos = doc.find("](", pos)) != std::string::npos) {
      const auto end = doc.find(')', pos);
      const std::string target = doc.substr(pos + 2, end - pos - 2);
      pos = end;
      const auto hash = target.find('#');
      if (hash == std::string::npos) continue;
      const std::string file = target.substr(0, hash), anchor = target.substr(hash + 1);
      const std::vector<std::string>* where = file.empty()                      ? &own
                                              : file == "stability.md"          ? &in_md
                                              : file == "stability-appendix.md" ? &in_appendix
                                                                                : nullptr;
      REQUIRE(where != nullptr);
      const bool found = std::find(where->begin(), where->end(), anchor) != where->end();
      CHECK(found);
      if (!found) WARN("dangling link " << target);
    }
  };
  check_links(md, in_md);
  check_links(appendix, in_appendix);
  r.group("obligations")->items.back().verdict = Verdict::Pass;
  CHECK(contains(render_stability_md(r, RenderOptions{}), "**Overall verdict: PASS**"));
}

namespace {
// Unescaped '|' in a Markdown table line (a '\|' inside cells and code spans does not split a cell).
std::size_t cell_separators(const std::string& line) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < line.size(); ++i)
    if (line[i] == '|' && (i == 0 || line[i - 1] != '\\')) ++n;
  return n;
}
// Every row of every table has as many cells as its header; returns the first bad line, or "".
std::string broken_table_row(const std::string& md) {
  std::size_t expected = 0;
  std::size_t pos = 0;
  while (pos < md.size()) {
    const auto end = md.find('\n', pos);
    const std::string line = md.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    if (!line.empty() && line[0] == '|') {
      if (expected == 0) expected = cell_separators(line);
      else if (cell_separators(line) != expected) return line;
    } else {
      expected = 0;
    }
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  return "";
}
}  // namespace

TEST_CASE("every table row has as many cells as its header, whatever the evidence texts hold", "[report]") {
  CHECK(broken_table_row("| a | b |\n| --- | --- |\n| 1 | 2 \\| 3 |\n").empty());
  CHECK_FALSE(broken_table_row("| a | b |\n| --- | --- |\n| 1 | 2 | 3 |\n").empty());  // the checker can fail
  auto r = test::results();
  for (auto& g : r.groups)
    for (auto& e : g.items) {
      e.worst_label = "max |M - M^T| | x";
      e.claim = "a | b";
      e.notes.push_back("n | m");
      e.figures["f|g"] = 1.0;
      e.counterexample["q|x"] = {1.0};
    }
  const std::string md = render_stability_md(r, RenderOptions{}) + render_appendix_md(r, RenderOptions{});
  INFO(broken_table_row(md));
  CHECK(broken_table_row(md).empty());
}

TEST_CASE("the report files: figures of the run under test, CSV of every run, results.json", "[report]") {
  const auto r = test::results();
  const auto files = render_report(r, RenderOptions{});
  auto has = [&](const std::string& p) {
    return std::any_of(files.begin(), files.end(), [&](const ReportFile& f) { return f.path == p; });
  };
  CHECK(has("stability.md"));
  CHECK(has("stability-appendix.md"));
  CHECK(has("results.json"));
  CHECK(has("figures/constant-afsmc-errors.svg"));
  CHECK_FALSE(has("figures/constant-smc-errors.svg"));  // baselines only in the comparison figure
  CHECK(has("figures/constant-comparison-errors.svg"));
  CHECK(has("data/constant-ctc.csv"));
  const std::string csv = run_csv(r.runs[0], 10);
  CHECK(csv.rfind("t,q1,q2,q3,qd1", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 5 + 1);  // header, samples 0,10,..,40, and the last
}
