// Entry times: a run meets the certified set B from the first sample after which it never leaves B and the
// box its certificate covers; nothing to meet when B is not certified; the region's bounds count too.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "campaign/entry_times.hpp"
#include "reports/figures.hpp"
#include "test_report_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::reports;
using namespace afsmc::campaign;

namespace {

EvidenceGroup certified_set(double eps, double sigma) {
  Evidence inv = test::ev("R.invariant", "eqs. (3), (7)", {PaperItem::Eq3, PaperItem::Eq7}, Verdict::Pass);
  inv.strength = Strength::Certified;
  inv.figures["scale"] = 1.0;
  for (int i = 1; i <= 3; ++i) {
    inv.figures["epsilon.joint" + std::to_string(i)] = eps;
    inv.figures["sigma.joint" + std::to_string(i)] = sigma;
  }
  return EvidenceGroup{"certificates", "Certified enclosures", false, {inv}};
}

Results fixture() {
  Results r = test::results();
  r.study.region.q_lo = Vec3<double>::Constant(0.0);
  r.study.region.q_hi = Vec3<double>::Constant(2.0);
  return r;
}

const Evidence& entry(const std::vector<Evidence>& ev, const std::string& scenario) {
  for (const auto& e : ev)
    if (e.id == "entry." + scenario) return e;
  FAIL("no entry evidence for " << scenario);
  return ev.front();
}

}  // namespace

TEST_CASE("entry time: the first sample of the final stay in B (e = s = exp(-5t) enters 0.1 at t = 0.46)",
          "[report][certify]") {
  const Results r = fixture();
  const auto ev = entry_time_evidence(r, certified_set(0.1, 0.1));
  const Evidence& c = entry(ev, "constant");
  CHECK(c.verdict == Verdict::Pass);
  CHECK(c.strength == Strength::Simulated);
  CHECK(c.worst == Approx(23.0 / 49.0));  // samples k/49; exp(-5 t) <= 0.1 from t = 0.4605
  CHECK_THAT(c.notes.at(0), Catch::Contains("from t = 0.4694 s on"));
  CHECK(entry(ev, "uncertain").verdict == Verdict::Inconclusive);  // the fixture has no such run
  // A set that contains the start: entry at 0.
  CHECK(entry(entry_time_evidence(r, certified_set(2.0, 2.0)), "constant").worst == 0.0);
}

TEST_CASE("entry time: no certified set, or a run that leaves the covered box at the end, is never an entry",
          "[report][certify]") {
  Results r = fixture();
  EvidenceGroup open = certified_set(0.1, 0.1);
  open.items[0].strength = Strength::Searched;  // a PASS that is not certified is no set
  CHECK(entry(entry_time_evidence(r, open), "constant").verdict == Verdict::Inconclusive);
  // The last sample has a disturbance the region does not cover: the run does not end inside.
  auto& run = r.runs.front();
  run.series.back().f_ext[0] = 1.0;
  const Evidence& c = entry(entry_time_evidence(r, certified_set(0.1, 0.1)), "constant");
  CHECK(c.verdict == Verdict::Inconclusive);
  CHECK(std::isnan(c.worst));
  // And q outside the region's box (the default region's q_lo) is outside too.
  Results d = test::results();
  CHECK(entry(entry_time_evidence(d, certified_set(0.1, 0.1)), "constant").verdict == Verdict::Inconclusive);
}

TEST_CASE("the certified-set figure: one per run under test, bound and entry marked, none without a certified set",
          "[report][certify]") {
  Results r = fixture();
  r.groups.push_back(certified_set(0.1, 0.1));
  r.groups.erase(
      std::find_if(r.groups.begin(), r.groups.end(), [](const EvidenceGroup& g) { return g.key == "certificates"; }));
  r.groups.push_back({"entry_times", "t", false, entry_time_evidence(r, *r.group("certificates"))});
  const auto figs = certified_set_figures(r);
  REQUIRE(figs.size() == 1);  // the fixture's one run under test
  CHECK(figs[0].file == "figures/constant-afsmc-certified-set.svg");
  REQUIRE(figs[0].figure.panels.size() == 3);
  const auto& p = figs[0].figure.panels[0];
  REQUIRE(p.series.size() == 4);                 // |e|/eps, |s|/sigma, the bound, the entry time
  CHECK(p.series[0].y.front() == Approx(10.0));  // e(0) = 1 against eps = 0.1
  CHECK(p.series[3].x.front() == Approx(23.0 / 49.0));
  r.group("certificates")->items[0].strength = Strength::Searched;
  CHECK(certified_set_figures(r).empty());
}
