// The sensitivity campaign (sensitivity/): the faults are deterministic valid configuration changes; the gate
// without a baseline rejects every fault that breaks tracking or the stability argument and accepts the
// unmodified study (the cheap stages here, every stage in the [long] case); and a missed fault, a rejected
// unmodified study or a fault caught only later than expected fail the campaign.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <set>

#include "common/errors.hpp"
#include "reports/sensitivity_text.hpp"
#include "sensitivity/campaign.hpp"
#include "study/load.hpp"
#include "study/validate.hpp"

using namespace afsmc;
using namespace afsmc::sensitivity;

namespace {

const Fault& fault(const std::vector<Fault>& fs, const std::string& id) {
  const auto it = std::find_if(fs.begin(), fs.end(), [&](const Fault& f) { return f.id == id; });
  REQUIRE(it != fs.end());
  return *it;
}

bool cheap(const Fault& f) {
  return f.expected_stage && (*f.expected_stage == Stage::Model || *f.expected_stage == Stage::Scenarios);
}

}  // namespace

TEST_CASE("the faults are valid changes of the study and deterministic from the seed", "[sensitivity]") {
  const study::Study base = study::default_study();
  const auto a = fault_campaign(base, 1), b = fault_campaign(base, 1), c = fault_campaign(base, 2);
  REQUIRE(a.size() == b.size());
  REQUIRE(a.front().control());
  CHECK(a.front().study == base);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO(a[i].id);
    CHECK(ids.insert(a[i].id).second);
    CHECK(a[i].study == b[i].study);
    CHECK_NOTHROW(study::validate(a[i].study));
    if (a[i].control()) continue;
    CHECK_FALSE(a[i].study == base);
    CHECK_FALSE(a[i].change.empty());
    CHECK(a[i].expected_stage.has_value() != !a[i].limit.empty());  // expected to be rejected, or a stated limit
  }
  // The seeded faults follow the seed; the others do not.
  CHECK_FALSE(fault(a, "K.scaled_down").study == fault(c, "K.scaled_down").study);
  CHECK_FALSE(fault(a, "rules.perturbed").study == fault(c, "rules.perturbed").study);
  CHECK(fault(a, "K.issue17").study == fault(c, "K.issue17").study);
}

TEST_CASE("the gate rejects every fault its cheap stages must catch and accepts the unmodified study there",
          "[sensitivity]") {
  const study::Study base = study::default_study();
  CampaignOptions o;
  o.last = Stage::Scenarios;  // model and scenario checks: seconds; every stage in the [long] case below
  for (const Fault& f : fault_campaign(base, o.seed))
    if (f.control() || cheap(f)) o.only.push_back(f.id);
  REQUIRE(o.only.size() >= 9);
  const Campaign c = run_campaign(base, o);
  REQUIRE(c.group.items.size() == o.only.size() + 1);
  for (const Evidence& e : c.group.items) {
    INFO(e.id << ": " << e.notes.at(std::min<std::size_t>(1, e.notes.size() - 1)));
    CHECK(e.verdict == Verdict::Pass);
  }
  CHECK(c.group.items.front().figures.at("rejected") == 0.0);  // the unmodified study
  const Evidence& rate = c.group.items.back();
  CHECK(rate.figures.at("killed") == static_cast<double>(o.only.size() - 1));
  CHECK(rate.figures.at("breaking_kill_rate") == 1.0);
}

TEST_CASE("a missed fault a rejected unmodified study or a late rejection fail the campaign", "[sensitivity]") {
  const study::Study base = study::default_study();
  const auto faults = fault_campaign(base, 1);

  // The fault's controller judged by completion only (the gate before the tracking checks): it is missed.
  Fault k = fault(faults, "K.issue17");
  k.study.gate.final_error_factor = 1e300;
  k.study.gate.require_settling = false;
  const Evidence missed = fault_evidence(k, staged_gate(k.study, Stage::Scenarios), Stage::Scenarios, 1);
  CHECK(missed.figures.at("rejected") == 0.0);
  CHECK(missed.verdict == Verdict::Fail);
  const Evidence rate = kill_rate_evidence({missed}, 1);
  CHECK(rate.verdict == Verdict::Fail);
  CHECK(rate.worst == 1.0);

  // The same fault with the tracking checks: rejected by the constant scenario.
  const Fault& k17 = fault(faults, "K.issue17");
  const StagedOutcome g = staged_gate(k17.study, Stage::Scenarios);
  REQUIRE(g.rejected());
  CHECK(g.rejected_by->name == "scenario.constant.afsmc");
  CHECK(fault_evidence(k17, g, Stage::Scenarios, 1).verdict == Verdict::Pass);

  // A controller that does not track, posing as the unmodified study: the campaign fails.
  Fault pose = k17;
  pose.id = "none";
  pose.expected_stage.reset();
  CHECK(fault_evidence(pose, g, Stage::Scenarios, 1).verdict == Verdict::Fail);

  // Expected by the model checks, caught only by the scenarios: too late.
  Fault late = k17;
  late.expected_stage = Stage::Model;
  CHECK(fault_evidence(late, g, Stage::Scenarios, 1).verdict == Verdict::Fail);

  // Stopped before the stage expected to catch it: not judged.
  const Fault& mass = fault(faults, "nominal.mass_plus30");
  REQUIRE(mass.expected_stage == Stage::Obligations);
  CHECK(fault_evidence(mass, staged_gate(mass.study, Stage::Scenarios), Stage::Scenarios, 1).verdict ==
        Verdict::Inconclusive);

  // A documented limit is shown, not required.
  const Fault& lim = fault(faults, "sample_time.x10");
  REQUIRE_FALSE(lim.limit.empty());
  const Evidence le = fault_evidence(lim, staged_gate(lim.study, Stage::Scenarios), Stage::Scenarios, 1);
  CHECK(le.figures.at("rejected") == 0.0);
  CHECK(le.verdict == Verdict::Pass);
}

TEST_CASE("the campaign renders one escaped table row per fault", "[sensitivity]") {
  const study::Study base = study::default_study();
  CampaignOptions o;
  o.last = Stage::Scenarios;
  o.only = {"none", "K.issue17", "nominal.printed"};
  const Campaign c = run_campaign(base, o);
  const std::string md = reports::sensitivity_markdown(c.group, "default", "0", "afsmc sensitivity");
  CHECK(md.find("**2 of 2 faults rejected**") != std::string::npos);
  CHECK(md.find("| `K.issue17` |") != std::string::npos);
  // Every row of the table has the header's column count (a raw | in a cell would add one).
  std::size_t rows = 0;
  for (std::size_t at = md.find("\n| "); at != std::string::npos; at = md.find("\n| ", at + 1)) {
    const std::size_t end = md.find('\n', at + 1);
    const std::string line = md.substr(at + 1, end - at - 1);
    std::size_t bars = 0;
    for (std::size_t i = 0; i < line.size(); ++i)
      if (line[i] == '|' && (i == 0 || line[i - 1] != '\\')) ++bars;
    CHECK(bars == 8);
    ++rows;
  }
  CHECK(rows == 2 + 3);  // header, separator and the three faults
  CHECK_THROWS_AS(run_campaign(base, CampaignOptions{1, Stage::Model, {"no.such.fault"}, nullptr}), InputError);
}

TEST_CASE("the whole campaign: every breaking fault rejected the unmodified study accepted", "[sensitivity][long]") {
  const auto start = std::chrono::steady_clock::now();
  const Campaign c = run_campaign(study::default_study(), CampaignOptions{});
  for (const Evidence& e : c.group.items) {
    INFO(e.id << ": " << e.notes.at(std::min<std::size_t>(1, e.notes.size() - 1)));
    CHECK(e.verdict == Verdict::Pass);
  }
  std::cerr << "sensitivity campaign: "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
}
