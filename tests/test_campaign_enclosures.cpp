// campaign/enclosures.hpp: where a run's enclosure decides a statement, the simulated evidence of it becomes
// certified (its verdict the enclosure's, said where they differ); an undecided enclosure changes nothing.
#include <catch2/catch.hpp>

#include "campaign/enclosures.hpp"
#include "test_report_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::campaign;

namespace {

Evidence item(const std::string& id, Verdict v, Strength s) { return test::judged(id, "Section 4", v, s); }

Results results_with(const std::vector<Evidence>& enclosures) {
  Results r;
  r.controller = "afsmc";
  sim::Scenario c;
  c.name = "constant";
  r.study.scenarios = {c};
  ScenarioRun run;
  run.scenario = "constant";
  run.controller = "afsmc";
  run.paper_figures = "3-4";
  r.runs.push_back(run);
  r.groups.push_back(
      {"scenarios", "runs", true, {item("scenario.constant.afsmc", Verdict::Pass, Strength::Simulated)}});
  r.groups.push_back({"entry_times", "entry", false, {item("entry.constant", Verdict::Pass, Strength::Simulated)}});
  r.groups.push_back({"claims",
                      "claims",
                      false,
                      {item("claim.settling", Verdict::Pass, Strength::Simulated),
                       item("claim.no_overshoot", Verdict::Pass, Strength::Simulated)}});
  r.groups.push_back({"enclosures", "enclosures", false, enclosures});
  return r;
}

}  // namespace

TEST_CASE("An enclosure's verdict upgrades the simulated claims, entry times and scenario runs it decides",
          "[report][enclose]") {
  Evidence met = item("enclose.constant.meets_set", Verdict::Pass, Strength::Certified);
  met.worst = 2.245;
  Results r = results_with({item("enclose.constant.settling", Verdict::Fail, Strength::Certified),
                            item("enclose.constant.no_overshoot", Verdict::Inconclusive, Strength::Certified),
                            item("enclose.constant.requirements", Verdict::Pass, Strength::Certified), met});
  apply_enclosures(r);
  const Evidence* settling = r.find("claim.settling");
  REQUIRE(settling);
  CHECK(settling->verdict == Verdict::Fail);  // the enclosure decides, and says the simulation differed
  CHECK(settling->strength == Strength::Certified);
  REQUIRE(settling->notes.size() == 2);
  CHECK(settling->notes[0].find("the simulation said PASS") != std::string::npos);
  const Evidence* overshoot = r.find("claim.no_overshoot");
  CHECK(overshoot->strength == Strength::Simulated);  // an undecided enclosure changes nothing
  CHECK(overshoot->verdict == Verdict::Pass);
  CHECK(r.find("entry.constant")->strength == Strength::Certified);
  CHECK(r.find("entry.constant")->worst == 2.245);
  CHECK(r.find("scenario.constant.afsmc")->strength == Strength::Certified);
}

TEST_CASE("Without a certified entry, the entry time stays simulated", "[report][enclose]") {
  Results r = results_with({item("enclose.constant.meets_set", Verdict::Inconclusive, Strength::Certified)});
  apply_enclosures(r);
  CHECK(r.find("entry.constant")->strength == Strength::Simulated);
  // Another controller under test: the paper's claims are not its to upgrade.
  Results other = results_with({item("enclose.constant.settling", Verdict::Fail, Strength::Certified)});
  other.controller = "smc";
  apply_enclosures(other);
  CHECK(other.find("claim.settling")->strength == Strength::Simulated);
}
