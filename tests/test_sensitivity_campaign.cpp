// The sensitivity campaign (sensitivity/): the faults are deterministic valid configuration changes; the gate
// without a baseline rejects every fault that breaks tracking or the stability argument and accepts the
// unmodified study (the cheap stages here, every stage in the [long] case); and a missed fault, a rejected
// unmodified study or a fault caught only later than expected fail the campaign.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <limits>
#include <set>

#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "reports/sensitivity_text.hpp"
#include "sensitivity/campaign.hpp"
#include "sensitivity/harmless.hpp"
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

TEST_CASE("the harmless changes: at least 12 valid changes of the controller, seeded, each must be accepted",
          "[sensitivity]") {
  const study::Study base = study::default_study();
  const auto a = harmless_changes(base, 1), b = harmless_changes(base, 1), c = harmless_changes(base, 2);
  REQUIRE(a.size() >= 12);
  REQUIRE(a.size() == b.size());
  std::set<std::string> ids;
  for (const Fault& f : fault_campaign(base, 1)) ids.insert(f.id);
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO(a[i].id);
    CHECK(ids.insert(a[i].id).second);  // unique, also against the faults
    CHECK(a[i].harmless);
    CHECK(a[i].must_pass());
    CHECK_FALSE(a[i].expected_stage.has_value());
    CHECK(a[i].study == b[i].study);
    CHECK_FALSE(a[i].study == base);
    CHECK_FALSE(a[i].change.empty());
    CHECK_NOTHROW(study::validate(a[i].study));
    // A harmless change never touches what the controller is judged against.
    CHECK(a[i].study.requirements.all.final_error == base.requirements.all.final_error);
    CHECK(a[i].study.region.e_max == base.region.e_max);
  }
  CHECK_FALSE(fault(a, "K.seeded_up").study == fault(c, "K.seeded_up").study);
  CHECK_FALSE(fault(a, "fuzzy.seeded").study == fault(c, "fuzzy.seeded").study);
  CHECK(fault(a, "K.x2").study == fault(c, "K.x2").study);
  // Within the stated ranges: gains up to 2x, the singletons' order kept and no slope of lambda steeper.
  for (const Fault& f : a) {
    const auto& K = f.study.controller.switching.K;
    for (int i = 0; i < 3; ++i) {
      CHECK(K[i] >= base.controller.switching.K[i]);
      CHECK(K[i] <= 2.0 * base.controller.switching.K[i]);
    }
    const auto& o = f.study.controller.fuzzy.output;
    for (std::size_t k = 1; k < 5; ++k) {
      CHECK(o[k] > o[k - 1]);
      CHECK(o[k] - o[k - 1] <= base.controller.fuzzy.output[k] - base.controller.fuzzy.output[k - 1] + 1e-12);
    }
  }
}

TEST_CASE("a harmless change the gate rejects is a false alarm: it fails the campaign and is counted",
          "[sensitivity]") {
  const study::Study base = study::default_study();
  Fault alarm = fault(fault_campaign(base, 1), "K.issue17");  // rejected by the scenarios, posing as harmless
  alarm.id = "K.x2";
  alarm.expected_stage.reset();
  alarm.harmless = true;
  const Evidence e = fault_evidence(alarm, staged_gate(alarm.study, Stage::Scenarios), Stage::Scenarios, 1);
  CHECK(e.figures.at("rejected") == 1.0);
  CHECK(e.verdict == Verdict::Fail);
  const auto changes = harmless_changes(base, 1);
  const Fault& ok = fault(changes, "K.x1.5");
  const Evidence accepted = fault_evidence(ok, staged_gate(ok.study, Stage::Scenarios), Stage::Scenarios, 1);
  CHECK(accepted.verdict == Verdict::Pass);
  const Evidence rate = kill_rate_evidence({e, accepted}, 1);
  CHECK(rate.verdict == Verdict::Fail);
  CHECK(rate.figures.at("harmless") == 2.0);
  CHECK(rate.figures.at("harmless_rejected") == 1.0);
  CHECK(rate.figures.at("false_alarm_rate") == 0.5);
  CHECK(rate.worst == 1.0);
  CHECK(kill_rate_evidence({accepted}, 1).figures.at("harmless_rejected") == 0.0);
}

TEST_CASE("the gate rejects every fault its cheap stages must catch and accepts the unmodified study there",
          "[sensitivity]") {
  const study::Study base = study::default_study();
  CampaignOptions o;
  o.last = Stage::Scenarios;  // model and scenario checks: seconds; every stage in the [long] case below
  std::size_t breaking = 0;
  for (const Fault& f : fault_campaign(base, o.seed))
    if (f.control() || cheap(f)) {
      o.only.push_back(f.id);
      breaking += !f.control();
    }
  const std::size_t harmless = harmless_changes(base, o.seed).size();
  for (const Fault& f : harmless_changes(base, o.seed)) o.only.push_back(f.id);  // must pass these stages too
  REQUIRE(breaking >= 9);
  REQUIRE(harmless >= 12);
  const Campaign c = run_campaign(base, o);
  REQUIRE(c.group.items.size() == o.only.size() + 1);
  for (const Evidence& e : c.group.items) {
    INFO(e.id << ": " << e.notes.at(std::min<std::size_t>(1, e.notes.size() - 1)));
    CHECK(e.verdict == Verdict::Pass);
  }
  CHECK(c.group.items.front().figures.at("rejected") == 0.0);  // the unmodified study
  const Evidence& rate = c.group.items.back();
  CHECK(rate.figures.at("killed") == static_cast<double>(breaking));
  CHECK(rate.figures.at("breaking_kill_rate") == 1.0);
  CHECK(rate.figures.at("harmless") == static_cast<double>(harmless));
  CHECK(rate.figures.at("harmless_rejected") == 0.0);
}

TEST_CASE("a missed fault a rejected unmodified study or a late rejection fail the campaign", "[sensitivity]") {
  const study::Study base = study::default_study();
  const auto faults = fault_campaign(base, 1);

  // The fault's controller judged by completion only (the gate before the tracking checks): it is missed.
  Fault k = fault(faults, "K.issue17");
  const Vec3<double> any = Vec3<double>::Constant(std::numeric_limits<double>::infinity());
  k.study.requirements.all = study::Requirement{any, any, any, any};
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
  const Fault& spread = fault(faults, "singletons.spread");
  REQUIRE(spread.expected_stage == Stage::Obligations);
  CHECK(fault_evidence(spread, staged_gate(spread.study, Stage::Scenarios), Stage::Scenarios, 1).verdict ==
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
  CHECK(md.find("**Harmful faults: 2 of 2 rejected**") != std::string::npos);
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

TEST_CASE("faults run side by side give the evidence they give one after another", "[sensitivity]") {
  const study::Study base = study::default_study();
  CampaignOptions o;
  o.last = Stage::Scenarios;
  for (const Fault& f : fault_campaign(base, o.seed))
    if (f.control() || cheap(f)) o.only.push_back(f.id);
  o.only.resize(std::min<std::size_t>(o.only.size(), 5));
  o.workers = 1;
  const Campaign serial = run_campaign(base, o);
  o.workers = 3;
  const Campaign parallel = run_campaign(base, o);
  REQUIRE(serial.group.items.size() == parallel.group.items.size());
  for (std::size_t i = 0; i < serial.group.items.size(); ++i)
    CHECK(evidence_lossless(serial.group.items[i]).dump() == evidence_lossless(parallel.group.items[i]).dump());
  REQUIRE(parallel.seconds.size() == o.only.size());
  CHECK(parallel.wall_seconds > 0);
}
