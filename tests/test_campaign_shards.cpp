// Sharded campaigns: the N parts of a campaign merge, in any order, into the part of shard 1/1 byte for
// byte, and what is assembled from it (results.json, stability.md, the gate's verdict) equals the unsharded
// run's, for N = 1, 2, 3, 7. A merge of parts that do not make one whole campaign is refused, naming why.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>

#include "campaign/campaign.hpp"
#include "campaign/campaign_part.hpp"
#include "campaign/collect.hpp"
#include "campaign/evidence_from_json.hpp"
#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "gate/gate.hpp"
#include "proofs/search_ledger.hpp"
#include "properties/properties.hpp"
#include "reports/markdown.hpp"
#include "reports/results_json.hpp"
#include "study/load.hpp"
#include "test_helpers.hpp"

using namespace afsmc;
using namespace afsmc::reports;
using namespace afsmc::campaign;
using namespace afsmc::gate;

namespace {

// The default study on a small budget: every kind of unit, in seconds.
study::Study small_study() {
  study::Study s = study::default_study();
  s.proof.starts = 1;
  s.proof.samples = 16;
  s.proof.max_iterations = 3;  // unconverged searches: INCONCLUSIVE evidence, as deterministic as any
  s.properties.cases = 1;
  s.monte_carlo.runs = 5;
  s.monte_carlo.threads = 2;
  for (auto& sc : s.scenarios) sc.duration = 1.0;
  return s;
}

CollectOptions small_options() {
  CollectOptions o;
  o.certificates = false;  // the certificates ride in the proof chain unit: the same path, minutes more
  o.tuning = false;
  o.record_git_commit = false;
  o.config_source = "test_campaign_shards";
  return o;
}

RenderOptions render_options() {
  RenderOptions r;
  r.command = "afsmc report (test)";
  return r;
}

// Everything a run produces that must not depend on sharding.
struct Produced {
  std::string results_json, stability_md, gate;
};
Produced produced(const Results& r) {
  const GateOutcome g = judge_gate(r, GateOptions{});
  std::string gate = g.pass() ? "pass" : "fail";
  for (const auto& c : g.cases)
    gate.append("|").append(c.suite).append("/").append(c.name).append("=").append(to_string(c.verdict));
  return {results_json(r).dump(1), render_stability_md(r, render_options()), gate};
}

// A part as another process reads it: through the text of its file.
CampaignPart through_file(const CampaignPart& p) {
  return part_from_json(nlohmann::json::parse(part_json(p).dump(1)), "part");
}

// The parts of one round of the campaign of `command` in n shards; `base`: the merge the round continues.
std::vector<std::pair<std::string, CampaignPart>> shards(const study::Study& s, const CollectOptions& o, int n,
                                                         const std::string& command = "report",
                                                         const CampaignPart* base = nullptr) {
  const CampaignHeader h = campaign_header(command, s, o, render_options());
  std::vector<std::pair<std::string, CampaignPart>> parts;
  for (int k = 1; k <= n; ++k) {
    CampaignPart p{h, ShardSpec{k, n},
                   run_campaign_shard(s, o, ShardSpec{k, n}, command, base ? &base->units : nullptr)};
    p.round = base ? base->round + 1 : 1;
    parts.emplace_back("part-" + std::to_string(k) + ".json", through_file(p));
  }
  return parts;
}

// The campaign of `command` in n shards, round after round until the merge is complete (each round's parts
// merged in reverse order, or rotated for n = 7, each merge read back from its file); `rounds` it took.
CampaignPart merged_campaign(const study::Study& s, const CollectOptions& o, int n, const std::string& command,
                             int& rounds, std::size_t* unused = nullptr) {
  std::optional<CampaignPart> base;
  for (rounds = 1;; ++rounds) {
    auto parts = shards(s, o, n, command, base ? &*base : nullptr);
    std::reverse(parts.begin(), parts.end());  // the order the parts arrive in does not matter
    if (n == 7) std::rotate(parts.begin(), parts.begin() + 3, parts.end());
    const CampaignPart merged = merge_parts(parts);
    if (unused) *unused = merged.unused;
    if (merged.pending == 0) return through_file(merged);
    REQUIRE(rounds < 30);
    base = through_file(merged);
    CHECK(base->round == rounds);
    CHECK_FALSE(base->units.ledger.empty());
  }
}

std::string merge_error(const std::vector<std::pair<std::string, CampaignPart>>& parts) {
  try {
    merge_parts(parts);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Shards the campaign of `s` 1, 2, 3 and 7 ways and checks the merges and what they assemble to.
void check_shard_identity(const study::Study& s, const CollectOptions& o) {
  const Produced unsharded = produced(collect(s, o).results);
  std::string complete;  // the merge of N = 1: the part of shard 1/1
  for (const int n : {1, 2, 3, 7}) {
    INFO("N = " << n);
    int rounds = 0;
    const CampaignPart merged = merged_campaign(s, o, n, "report", rounds);
    CHECK(merged.shard.count == 1);
    CHECK(merged.round == 1);
    CHECK(merged.units.ledger.empty());
    if (n == 1) CHECK(rounds == 1);
    const std::string text = part_json(merged).dump(1);
    if (n == 1) complete = text;
    CHECK(text == complete);
    const CampaignPart read = through_file(merged);
    const CollectOptions assemble = assembly_options(read.header, read.units);
    const Produced from_parts = produced(collect(campaign_study(read.header), assemble).results);
    CHECK(from_parts.results_json == unsharded.results_json);
    CHECK(from_parts.stability_md == unsharded.stability_md);
    CHECK(from_parts.gate == unsharded.gate);
  }
}

}  // namespace

TEST_CASE("a campaign sharded 1, 2, 3 or 7 ways merges to the unsharded bytes, in any order of the parts",
          "[campaign]") {
  // CTC: the proof chain is a not-applicable note, so this runs in seconds; the AFSMC's is the [long] twin.
  study::Study s = small_study();
  s.controller.kind = control::ControllerKind::Ctc;
  check_shard_identity(s, small_options());
  // Every unit once, in the fixed order: the proof chain, the trajectory sets, the properties, the Monte Carlo runs.
  const std::vector<std::string> keys = expected_units(campaign_header("report", s, small_options(), render_options()));
  CHECK(keys.at(0) == "proof_chain");
  CHECK(keys.at(1) == "trajectory_sets");
  CHECK(keys.at(2).rfind("property:", 0) == 0);
  CHECK(std::count_if(keys.begin(), keys.end(), [](const std::string& k) { return k.rfind("monte_carlo:", 0) == 0; }) ==
        5);
}

TEST_CASE("a property's cases split into parts across shards assemble to the unsharded runs, for N = 1, 2, 3, 7",
          "[campaign]") {
  study::Study s = small_study();
  s.properties.cases = 30;  // the speculating properties in two parts: calls [0, 25) and [25, ...)
  const properties::SuiteRun whole =
      properties::run_suite(properties::suite_config(s), s.properties.cases, s.properties.seed);
  const std::vector<std::string> keys = campaign_unit_keys(s, "check");
  std::size_t split = 0;
  for (const auto& p : whole.properties) {
    const bool parts = std::count(keys.begin(), keys.end(), property_part_key(p.id, 1)) == 1;
    CHECK(parts == p.speculate);
    CHECK(std::count(keys.begin(), keys.end(), "property:" + p.id) == (parts ? 0 : 1));
    split += parts;
  }
  CHECK(split >= 5);
  const CollectOptions o = small_options();
  const CampaignHeader h = campaign_header("check", s, o, render_options());
  for (const int n : {1, 2, 3, 7}) {
    INFO("N = " << n);
    std::vector<std::pair<std::string, CampaignPart>> parts;
    for (int k = n; k >= 1; --k)
      parts.emplace_back(
          "part-" + std::to_string(k) + ".json",
          through_file(CampaignPart{h, ShardSpec{k, n}, run_campaign_shard(s, o, ShardSpec{k, n}, "check")}));
    const CampaignPart merged = through_file(merge_parts(parts));
    for (std::size_t i = 0; i < whole.properties.size(); ++i) {
      const PropertyUnit u = property_unit_of(s, whole.properties[i], merged.units);
      CAPTURE(whole.properties[i].id);
      CHECK(nlohmann::json(u.evidence).dump() == nlohmann::json(whole.evidence[i]).dump());
      CHECK(u.run.counterexample == whole.runs[i].counterexample);
      CHECK(u.run.classes == whole.runs[i].classes);
      CHECK(u.run.passed == whole.runs[i].passed);
    }
  }
  // A part's data that does not read back is an input error naming the unit.
  CampaignUnits broken;
  const properties::Property& p = *std::find_if(whole.properties.begin(), whole.properties.end(),
                                                [](const properties::Property& q) { return q.speculate; });
  for (std::size_t k = 0; k < 2; ++k) broken.data[property_part_key(p.id, k)] = {{"cases", nlohmann::json::array()}};
  broken.data[property_part_key(p.id, 1)] = {{"cases", {{{"call", 3}, {"shown", "x"}, {"outcome", "sometimes"}}}}};
  CHECK_THROWS_WITH(property_unit_of(s, p, broken), Catch::Contains("units." + property_part_key(p.id, 1)));
  broken.data.erase(property_part_key(p.id, 1));
  CHECK_THROWS_WITH(property_unit_of(s, p, broken), Catch::Contains("missing from the merged campaign"));
}

TEST_CASE("the chain and the trajectory sets are shared, the other units go round-robin over the shards",
          "[campaign]") {
  const std::vector<std::string> keys{"proof_chain", "trajectory_sets", "property:a", "property:b", "monte_carlo:0"};
  auto owners = [&](int n) {
    std::vector<int> o;
    for (std::size_t u = 0; u < keys.size(); ++u) o.push_back(unit_owner(keys, u, n));
    return o;
  };
  // The proof chain and the trajectory sets (0) are shared by every shard once there are several.
  CHECK(owners(1) == std::vector<int>{1, 1, 1, 1, 1});
  CHECK(owners(2) == std::vector<int>{0, 0, 1, 2, 1});
  CHECK(owners(3) == std::vector<int>{0, 0, 1, 2, 3});
  CHECK(owners(4) == std::vector<int>{0, 0, 1, 2, 3});
  CHECK(chain_shared(keys, 2));
  CHECK_FALSE(chain_shared(keys, 1));
  // The trajectory sets ride on the chain's rounds: without a chain they are a unit like the others.
  const std::vector<std::string> no_chain{"trajectory_sets", "property:a", "property:b"};
  CHECK_FALSE(chain_shared(no_chain, 3));
  CHECK(unit_owner(no_chain, 0, 2) == 1);
  CHECK(unit_owner(no_chain, 1, 2) == 2);
  CHECK(unit_owner(no_chain, 2, 2) == 1);
  const std::vector<std::string> check{"property:a", "property:b", "property:c"};  // `afsmc check`: no long units
  CHECK(unit_owner(check, 0, 2) == 1);
  CHECK(unit_owner(check, 1, 2) == 2);
  CHECK(unit_owner(check, 2, 2) == 1);
}

TEST_CASE("the chain's missing cells and runs go round-robin over the shards", "[campaign]") {
  // The owner of each of the first six missing items met on a walk, as every shard sees it.
  auto owners = [](int n) {
    std::vector<int> o(6, 0);
    for (int k = 1; k <= n; ++k) {
      proofs::SearchLedger ledger({}, ShardSpec{k, n}, true);
      for (std::size_t i = 0; i < o.size(); ++i)
        if (ledger.owns_next_missing()) {
          CHECK(o[i] == 0);  // one owner each
          o[i] = k;
        }
    }
    return o;
  };
  CHECK(owners(1) == std::vector<int>{1, 1, 1, 1, 1, 1});
  CHECK(owners(2) == std::vector<int>{1, 2, 1, 2, 1, 2});
  CHECK(owners(3) == std::vector<int>{1, 2, 3, 1, 2, 3});
  // The assembly computes nothing.
  proofs::SearchLedger reader({}, ShardSpec{1, 1}, false);
  CHECK_FALSE(reader.owns_next_missing());
}

TEST_CASE("the trajectory sets unit: R.* from the study alone, through JSON unchanged, after C.* in the group",
          "[campaign]") {
  study::Study s = small_study();
  s.certify.max_boxes = 60;  // INCONCLUSIVE certificates, as deterministic as any (the [long] twin: full budget)
  CollectOptions o = small_options();
  o.certificates = true;
  const std::vector<Evidence> r = trajectory_certificates(s, o);
  REQUIRE(r.size() == 4);
  CHECK(r.front().id == "R.reaching");
  CHECK(r.back().id == "R.sampled");
  const std::vector<Evidence> read = trajectory_sets_from_json(nlohmann::json::parse(trajectory_sets_json(r).dump(1)));
  REQUIRE(read.size() == r.size());
  for (std::size_t i = 0; i < r.size(); ++i) CHECK(evidence_lossless(read[i]).dump() == evidence_lossless(r[i]).dump());
  // The group the report shows: C.* first, then R.*; no group (and so no R.*) without C.*.
  EvidenceGroup c{"certificates", "Certified enclosures", false, {make_evidence("C.O5.mu", "eq. (5)", {}, "claim")}};
  const std::optional<EvidenceGroup> joined = with_trajectory_sets(c, r);
  REQUIRE(joined);
  REQUIRE(joined->items.size() == 5);
  CHECK(joined->items.front().id == "C.O5.mu");
  CHECK(joined->items.at(1).id == "R.reaching");
  CHECK_FALSE(with_trajectory_sets(std::nullopt, r));
  // Not run without certificates, nor for CTC (no sliding surface).
  o.certificates = false;
  CHECK(trajectory_certificates(s, o).empty());
  o.certificates = true;
  s.controller.kind = control::ControllerKind::Ctc;
  CHECK(trajectory_certificates(s, o).empty());
}

TEST_CASE("the AFSMC's campaign, obligations and certificates included, shards to the unsharded bytes",
          "[campaign][long]") {
  CollectOptions o = small_options();
  o.certificates = true;
  check_shard_identity(small_study(), o);
}

TEST_CASE(
    "a proof chain shared by 2 (AFSMC) or 7 (printed) shards completes in rounds and merges to the part of shard 1/1",
    "[campaign]") {
  // `afsmc prove`'s campaign (the chain and the trajectory sets) on a small budget, certificates included:
  // the default AFSMC, and the printed plant, whose (10) fails and sends the chain through the gain-scale
  // searches (the deepest dependencies: b, then the sufficient scale, then beta2 at it, then its check).
  // Sign switching: 8 cells per search instead of 56, so that 13 walks of the chain take seconds.
  study::Study afsmc = small_study();
  afsmc.controller.switching.kind = control::Switching::Sign;
  afsmc.proof.max_iterations = 1;
  afsmc.certify.max_boxes = 60;
  study::Study printed = afsmc;
  printed.plant.variant = model::Variant::Printed;
  for (const study::Study& s : {afsmc, printed}) {
    CollectOptions o = small_options();
    o.certificates = true;
    CAPTURE(model::to_string(s.plant.variant));
    int one_round = 0;
    const std::string whole = part_json(merged_campaign(s, o, 1, "prove", one_round)).dump(1);
    REQUIRE(one_round == 1);
    const ProofChain unsharded = run_proof_chain(s, o);
    // The printed plant's chain, the deepest, in 7 shards (more shards than some rounds have cells); the
    // AFSMC's in 2; 3 shards: the CLI's `afsmc prove --shard` case below.
    const int n = s.plant.variant == model::Variant::Printed ? 7 : 2;
    INFO("N = " << n);
    int rounds = 0;
    std::size_t unused = 1;
    const CampaignPart merged = merged_campaign(s, o, n, "prove", rounds, &unused);
    CHECK(part_json(merged).dump(1) == whole);
    CHECK(unused == 0);  // no round computed a cell the final chain does not ask for
    CHECK(proof_chain_json(proof_chain_from_json(merged.units.data.at(kProofChainUnit))) ==
          proof_chain_json(unsharded));
    CHECK(rounds >= 3);  // O5, beta1, beta2, dV/dt; then (9), (10); then the certificates
    if (s.plant.variant == model::Variant::Printed) CHECK(rounds >= 4);
  }
}

TEST_CASE("a shared chain computes no cell the final chain does not use, where the searches converge", "[campaign]") {
  // The default study's converged searches (one start per cell): O10.adequacy and O10.decrease PASS, so
  // the soundness search, the coverage and the gain-scale searches must not run in any round, although in
  // the round that computes adequacy its verdict is not known yet (the inputs of every search and the
  // decisions to run it are declared: Objective::inputs).
  study::Study s = small_study();
  s.proof = study::default_study().proof;
  s.proof.starts = 1;
  s.controller.switching.kind = control::Switching::Sign;  // 8 cells per search instead of 56
  CollectOptions o = small_options();
  int rounds = 0;
  std::size_t unused = 1;
  const CampaignPart merged = merged_campaign(s, o, 2, "prove", rounds, &unused);
  const ProofChain chain = proof_chain_from_json(merged.units.data.at(kProofChainUnit));
  auto verdict_of = [&](const std::string& id) {
    for (const Evidence& e : chain.obligations.items)
      if (e.id == id) return e.verdict;
    FAIL("no evidence " << id);
    return Verdict::Inconclusive;
  };
  REQUIRE(verdict_of("O10.adequacy") == Verdict::Pass);
  REQUIRE(verdict_of("O10.decrease") == Verdict::Pass);
  CHECK(rounds == 2);  // no certificates: O5, beta1, beta2, dV/dt; then (9), (10)
  CHECK(unused == 0);
  CHECK(proof_chain_json(chain) == proof_chain_json(run_proof_chain(s, o)));
}

TEST_CASE("a merge of a later round refuses parts of another round, of another merge or with other results",
          "[campaign]") {
  study::Study s = small_study();
  s.controller.switching.kind = control::Switching::Sign;  // 8 cells per search instead of 56: the same rounds
  CollectOptions o = small_options();
  const auto first = shards(s, o, 2, "prove");
  const CampaignPart r1 = merge_parts(first);
  REQUIRE(r1.pending > 0);
  const CampaignPart m1 = through_file(r1);  // as the next round reads it
  CHECK(m1.round == 1);
  REQUIRE_FALSE(campaign_complete(m1));
  const auto second = shards(s, o, 2, "prove", &m1);
  REQUIRE(merge_error(second).empty());
  // Any shard count goes on from a merge: one shard finishes the chain in its round, from the cells it has.
  const CampaignPart finished = merge_parts(shards(s, o, 1, "prove", &m1));
  CHECK(finished.pending == 0);
  CHECK(part_json(finished).dump(1) == part_json(merge_parts(shards(s, o, 1, "prove"))).dump(1));
  CHECK_THAT(merge_error({first[0], second[1]}), Catch::Contains("of round 1") && Catch::Contains("round 2"));
  // A part continuing another state: its units differ from the other part's.
  auto other_state = second;
  other_state[1].second.units.data["property:x"] = nlohmann::json("changed");
  CHECK_THAT(merge_error(other_state), Catch::Contains("continue different merges"));
  // Two results for one step of the chain.
  auto conflicting = second;
  REQUIRE_FALSE(conflicting[0].second.units.ledger.empty());
  const std::string step = conflicting[0].second.units.ledger.begin()->first;
  conflicting[1].second.units.ledger[step] = "other bytes";
  CHECK_THAT(merge_error(conflicting), Catch::Contains("another result for the chain's step"));
  // A round's shard is never credited with another's cells: without shard 2/2 no merge at all.
  CHECK_THAT(merge_error({second[0]}), Catch::Contains("shard(s) 2/2 missing"));
  // The ledger travels through the file bit for bit; a malformed entry is bad input naming it.
  nlohmann::json j = part_json(first[0].second);
  REQUIRE(j.contains("ledger"));
  CHECK(part_from_json(j, "p").units.ledger == first[0].second.units.ledger);
  j["ledger"][step] = "0g";
  CHECK_THROWS_WITH(part_from_json(j, "p"), Catch::Contains("p.ledger.") && Catch::Contains("hexadecimal"));
  j["round"] = 0;
  CHECK_THROWS_WITH(part_from_json(j, "p"), Catch::Contains("p.round"));
  // The next round continues an unfinished merge of its own command, computed by the same build.
  const auto merge_file = [](const CampaignPart& p, const std::string& name) {
    return test::temp_file("test_campaign_shards_rounds", name, part_json(p).dump(1)).string();
  };
  CHECK(read_unfinished_merge(merge_file(m1, "m1.json"), "prove").round == 1);
  CHECK_THROWS_WITH(read_unfinished_merge(merge_file(m1, "m1.json"), "gate"), Catch::Contains("not of `afsmc gate`"));
  CampaignPart older = m1;
  older.header.afsmc_version = "0.0.1";
  CHECK_THROWS_WITH(read_unfinished_merge(merge_file(older, "older.json"), "prove"), Catch::Contains("same build"));
  CHECK_THROWS_WITH(read_merged_part(merge_file(m1, "m1.json"), "prove"), Catch::Contains("--continue"));
}

TEST_CASE("the parts' number form reads back every double bit for bit, the non-finite ones included", "[campaign]") {
  Evidence e = make_evidence("x", "eq. (10)", {PaperItem::Eq10}, "c");
  const double tiny = std::numeric_limits<double>::denorm_min(), nan = std::numeric_limits<double>::quiet_NaN();
  e.worst = std::numeric_limits<double>::infinity();
  e.tolerance = -std::numeric_limits<double>::infinity();
  e.figures = {{"a", nan}, {"b", -nan}, {"c", tiny}, {"d", 0.1 + 0.2}, {"e", -0.0}, {"f", 1.7976931348623157e308}};
  e.counterexample["q"] = {nan, 1.0 / 3.0, -tiny};
  const Evidence back = evidence_from_json(nlohmann::json::parse(evidence_lossless(e).dump()), "e");
  auto same = [](double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b) && std::signbit(a) == std::signbit(b));
  };
  CHECK(same(back.worst, e.worst));
  CHECK(same(back.tolerance, e.tolerance));
  for (const auto& [k, v] : e.figures) CHECK(same(back.figures.at(k), v));
  for (std::size_t i = 0; i < 3; ++i) CHECK(same(back.counterexample.at("q")[i], e.counterexample.at("q")[i]));
  // The results.json form (null for every non-finite number) would not: that is why the parts do not use it.
  nlohmann::json lossy;
  to_json(lossy, e);
  CHECK(std::isnan(evidence_from_json(lossy, "e").worst));
}

TEST_CASE("a merge refuses parts that are not one whole campaign, naming why", "[campaign]") {
  study::Study s = small_study();
  s.controller.kind = control::ControllerKind::Ctc;  // the proof chain is a not-applicable note: fast
  s.monte_carlo.runs = 3;
  const CollectOptions o = small_options();
  const auto parts = shards(s, o, 3);
  REQUIRE(merge_error(parts).empty());

  CHECK_THAT(merge_error({parts[0], parts[2]}), Catch::Contains("shard(s) 2/3 missing"));
  CHECK_THAT(merge_error({parts[0], parts[1], parts[1], parts[2]}), Catch::Contains("shard 2/3 given twice"));

  study::Study other = s;
  other.monte_carlo.seed += 1;
  auto foreign = parts;
  foreign[1].second.header = campaign_header("report", other, o, render_options());
  CHECK_THAT(merge_error(foreign), Catch::Contains("another campaign") && Catch::Contains("study configuration"));

  auto version = parts;
  version[2].second.header.afsmc_version = "0.0.0";
  CHECK_THAT(merge_error(version), Catch::Contains("afsmc version"));

  auto gate = parts;
  gate[0].second.header.command = "gate";
  CHECK_THAT(merge_error(gate), Catch::Contains("command"));

  auto recounted = parts;
  recounted[2].second.shard = ShardSpec{2, 2};
  CHECK_THAT(merge_error(recounted), Catch::Contains("different shard counts"));

  auto moved = parts;
  const auto unit = *moved[1].second.units.data.begin();
  moved[0].second.units.data.insert(unit);
  CHECK_THAT(merge_error(moved), Catch::Contains("of another shard"));

  auto lost = parts;
  lost[2].second.units.data.erase(lost[2].second.units.data.begin());
  CHECK_THAT(merge_error(lost), Catch::Contains("units"));

  // Assembling from a part that is not the whole campaign names the missing unit.
  const CampaignPart one = parts[0].second;
  CHECK_THROWS_WITH(collect(campaign_study(one.header), assembly_options(one.header, one.units)),
                    Catch::Contains("missing from the merged campaign"));
}

TEST_CASE("afsmc merge and report --from at the command line: exit 2 for a missing shard or a partial campaign",
          "[campaign][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = test::temp_dir("test_campaign_shards");
  const auto run = test::run_afsmc_quietly;
  const fs::path config =
      test::temp_file("test_campaign_shards", "ctc.toml",
                      "[controller]\nkind = \"ctc\"\n[monte_carlo]\nruns = 2\n[properties]\ncases = 1\n");
  const std::string common = "gate --quick --config " + config.string();
  REQUIRE(run(common + " --shard 1/2 --out " + (dir / "p1.json").string()) == 0);
  REQUIRE(run(common + " --shard 2/2 --out " + (dir / "p2.json").string()) == 0);
  CHECK(run("merge " + (dir / "p1.json").string() + " --out " + (dir / "m.json").string()) == 2);  // 2/2 missing
  CHECK(run("gate --from " + (dir / "p1.json").string()) == 2);                                    // one shard only
  CHECK(run(common + " --shard 3/2 --out " + (dir / "p3.json").string()) == 2);
  REQUIRE(run("merge " + (dir / "p2.json").string() + " " + (dir / "p1.json").string() + " --out " +
              (dir / "m.json").string()) == 0);
  REQUIRE(run(common + " --shard 1/1 --out " + (dir / "whole.json").string()) == 0);
  CHECK(test::read_file(dir / "m.json") == test::read_file(dir / "whole.json"));
  CHECK(run("report --from " + (dir / "m.json").string() + " --out " + (dir / "r").string()) == 2);  // a gate campaign
  const int verdict = run("gate --from " + (dir / "m.json").string());
  CHECK(verdict == run(common));  // the same verdict as the unsharded gate
}

namespace {

struct Shell {
  std::filesystem::path dir;
  // Runs afsmc with `args`, stdout to `out` (in dir) when given; the exit code.
  int operator()(const std::string& args, const std::string& out = "") const {
    const std::string to = out.empty() ? "/dev/null" : (dir / out).string();
    return test::exit_code_of(test::afsmc_binary().string() + " " + args + " >" + to + " 2>/dev/null");
  }
  std::string read(const std::string& name) const { return test::read_file(dir / name); }
  std::string path(const std::string& name) const { return (dir / name).string(); }
};

// `command` sharded n ways (parts written in reverse order, merged), then printed from the merge with each
// `print` of `prints`: the printout must equal the unsharded one, its `whole`.
struct Printout {
  std::string print, whole;
};
void check_cli_shards(const Shell& sh, const std::string& command, const std::vector<Printout>& prints,
                      int expected_exit, const std::vector<int>& counts = {1, 2, 3}) {
  for (int n : counts) {
    INFO(command << " in " << n << " shards");
    // Round 1 from the command, each further round (merge exits 5) from the merge before (--continue).
    std::string from;
    for (int round = 1;; ++round) {
      REQUIRE(round < 30);
      std::string parts;
      for (int k = n; k >= 1; --k) {
        // .append, not "..." + std::string: GCC 12 warns falsely (-Wrestrict) on the latter.
        const std::string spec = std::to_string(k).append("/").append(std::to_string(n));
        const std::string part =
            std::string("part-").append(std::to_string(k)).append("-of-").append(std::to_string(n));
        const std::string file = sh.path(part + ".json");
        const std::string round_command =
            from.empty() ? command : command.substr(0, command.find(' ')).append(" --continue ").append(from);
        REQUIRE(sh(std::string(round_command).append(" --shard ").append(spec).append(" --out ").append(file)) == 0);
        parts.append(" ").append(file);
      }
      const std::string merged = sh.path("merged-" + std::to_string(round) + ".json");
      const int merge_exit = sh("merge" + parts + " --out " + merged);
      if (merge_exit == 0) {
        std::filesystem::copy_file(merged, sh.path("merged.json"), std::filesystem::copy_options::overwrite_existing);
        break;
      }
      REQUIRE(merge_exit == 5);  // the shared proof chain needs another round
      CHECK(n > 1);
      CHECK(sh(command.substr(0, command.find(' ')) + " --from " + merged) == 2);  // not complete yet
      from = merged;
    }
    for (const Printout& p : prints) {
      INFO(p.print);
      CHECK(sh(p.print + " --from " + sh.path("merged.json"), "from.txt") == expected_exit);
      CHECK(sh.read("from.txt") == p.whole);
    }
  }
}

// `command` unsharded as text (whole.txt) and as JSON (whole.json), with one exit code, 0 or 1, which it
// returns; then sharded, the merge printed by `print` and `print --json` as the unsharded run printed.
int check_text_and_json_shards(const Shell& sh, const std::string& command, const std::string& print,
                               const std::vector<int>& counts = {1, 2, 3}) {
  const int exit_code = sh(command, "whole.txt");
  REQUIRE((exit_code == 0 || exit_code == 1));
  REQUIRE(sh(command + " --json", "whole.json") == exit_code);
  check_cli_shards(sh, command, {{print, sh.read("whole.txt")}, {print + " --json", sh.read("whole.json")}}, exit_code,
                   counts);
  return exit_code;
}

}  // namespace

TEST_CASE("afsmc check --shard: the merged suite prints what the unsharded check prints, text and JSON",
          "[campaign][cli]") {
  const Shell sh{test::temp_dir("test_campaign_shards_check")};
  // 30 cases: the speculating properties in two parts of their cases each (property:<id>#0, #1). 3 shards:
  // the suite's parts for N = 1, 2, 3, 7 are the in-process case above, a part 1/1 at the command line prove's.
  const std::string command = "check --cases 30 --seed 7";
  check_text_and_json_shards(sh, command, "check", {3});
  CHECK(sh.read("whole.txt").find("cases by class") != std::string::npos);
  // Refusals: --only with --shard, --out without --shard, a check campaign printed by report.
  CHECK(sh(command + " --only P.model.symmetry --shard 1/2 --out " + sh.path("x.json")) == 2);
  CHECK(sh(command + " --out " + sh.path("x.json")) == 2);
  CHECK(sh("report --from " + sh.path("merged.json") + " --out " + sh.path("r")) == 2);
  CHECK(sh("simulate --from " + sh.path("merged.json")) == 2);
}

TEST_CASE("afsmc simulate --monte-carlo --shard: the merged runs print what the unsharded campaign prints",
          "[campaign][cli]") {
  const Shell sh{test::temp_dir("test_campaign_shards_mc")};
  const std::string command = "simulate --scenario constant --controller smc --monte-carlo 5";
  const int exit_code = check_text_and_json_shards(sh, command, "simulate");
  REQUIRE(sh(command + " --csv " + sh.path("whole.csv")) == exit_code);
  REQUIRE(sh("simulate --from " + sh.path("merged.json") + " --csv " + sh.path("from.csv")) == exit_code);
  CHECK(sh.read("from.csv") == sh.read("whole.csv"));
  // A part of 3 runs is not the 5-run campaign: merging it with the others is refused.
  REQUIRE(sh("simulate --scenario constant --controller smc --monte-carlo 3 --shard 2/2 --out " +
             sh.path("other.json")) == 0);
  REQUIRE(sh(command + " --shard 1/2 --out " + sh.path("one.json")) == 0);
  CHECK(sh("merge " + sh.path("one.json") + " " + sh.path("other.json") + " --out " + sh.path("bad.json")) == 2);
  CHECK(sh("simulate --scenario constant --shard 1/2 --out " + sh.path("x.json")) == 2);  // no --monte-carlo
  CHECK(sh("check --from " + sh.path("merged.json")) == 2);                               // a Monte Carlo campaign
}

TEST_CASE("afsmc prove --shard: the merged proof chain and trajectory sets print what the unsharded prove prints",
          "[campaign][cli]") {
  const Shell sh{test::temp_dir("test_campaign_shards_prove")};
  // Sign switching (8 cells instead of 56), one Ipopt iteration, 60 boxes per branch-and-bound run: every
  // unit in seconds, its evidence INCONCLUSIVE and as deterministic as any.
  const std::filesystem::path config =
      test::temp_file("test_campaign_shards_prove", "tiny.toml",
                      "[controller.switching]\nkind = \"sign\"\n[proof]\nstarts = 1\nsamples = 16\nmax_iterations = 1\n"
                      "[certify]\nmax_boxes = 60\n");
  const std::string command = "prove --quiet --config " + config.string();
  const int exit_code = sh(command, "whole.txt");
  REQUIRE(exit_code == 1);                                             // INCONCLUSIVE on this budget
  CHECK(sh.read("whole.txt").find("C.O5.mu") != std::string::npos);    // the proof chain's certificates
  CHECK(sh.read("whole.txt").find("R.sampled") != std::string::npos);  // and the trajectory sets
  check_cli_shards(sh, command, {{"prove --quiet", sh.read("whole.txt")}}, exit_code, {1, 3});  // 2: above
  REQUIRE(sh(command + " --json", "whole.json") == exit_code);
  CHECK(sh("prove --quiet --json --from " + sh.path("merged.json"), "from.json") == exit_code);
  CHECK(sh.read("from.json") == sh.read("whole.json"));
  // Refusals: --shard without --out, --out without --shard, --from with --config, a prove campaign judged by
  // the gate, CTC (nothing to prove).
  CHECK(sh(command + " --shard 1/2") == 2);
  CHECK(sh(command + " --out " + sh.path("x.json")) == 2);
  CHECK(sh("prove --from " + sh.path("merged.json") + " --config " + config.string()) == 2);
  CHECK(sh("gate --from " + sh.path("merged.json")) == 2);
  // --continue: only an unfinished merge of the same command, with --shard and --out, no configuration.
  CHECK(sh("prove --continue " + sh.path("merged.json") + " --shard 1/2 --out " + sh.path("x.json")) == 2);
  CHECK(sh("prove --continue " + sh.path("merged-1.json") + " --out " + sh.path("x.json")) == 2);
  CHECK(sh("prove --continue " + sh.path("merged-1.json") + " --config " + config.string() + " --shard 1/2 --out " +
           sh.path("x.json")) == 2);
  CHECK(sh("gate --continue " + sh.path("merged-1.json") + " --shard 1/2 --out " + sh.path("x.json")) == 2);
  CHECK(sh("prove --continue " + sh.path("merged-1.json") + " --shard 2/2 --out " + sh.path("x.json")) == 0);
  CHECK(sh("prove --config " +
           test::temp_file("test_campaign_shards_prove", "ctc.toml", "[controller]\nkind = \"ctc\"\n").string() +
           " --shard 1/2 --out " + sh.path("c.json")) == 2);
}
