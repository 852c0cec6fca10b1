// The suite's results do not depend on the thread count, and evaluating outside rapidcheck
// (Property::speculate, case_oracle.hpp) finds what the inline evaluation finds: same evidence bytes.
#include <nlohmann/json.hpp>

#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "properties/generators.hpp"
#include "properties/model_properties.hpp"
#include "test_properties_support.hpp"

using namespace afsmc;
using namespace afsmc::properties;

namespace {

std::string evidence_bytes(const SuiteRun& run) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& e : run.evidence) j.push_back(e);
  return j.dump();
}

std::string evidence_bytes(const Property& p, const PropertyRun& run) {
  return nlohmann::json(to_evidence(p, run, "r")).dump() + run.counterexample + run.message;
}

// Holds, is not applicable, not evaluable and fails on parts of the state space: every path of the oracle
// (discards change the next case's size, a failure starts shrinking).
Observation mixed(const ModelCase& x) {
  if (x.x.qd[0] > 0.3) return not_applicable("qd1 > 0.3");
  if (x.x.qd[1] > 0.45) return not_evaluable("qd2 > 0.45");
  return at_most(x.x.q[2], 2.7, "q3");
}

}  // namespace

TEST_CASE("the suite's evidence is the same bytes for 1, 2 and 4 threads", "[prop][threads]") {
  const SuiteConfig c = test::default_suite();
  const std::string one = evidence_bytes(run_suite(c, 12, 42, {}, {}, 1));
  CHECK(evidence_bytes(run_suite(c, 12, 42, {}, {}, 2)) == one);
  CHECK(evidence_bytes(run_suite(c, 12, 42, {}, {}, 4)) == one);
}

TEST_CASE("speculative evaluation outside rapidcheck finds what inline evaluation finds", "[prop][threads]") {
  Property inline_p = make_property(meta("P.test.mixed", "eq. (t)", {}, "a test claim", "q3", true, 10, 40),
                                    model_case(test::default_suite()), mixed);
  Property speculating = inline_p;
  speculating.speculate = true;
  int failed = 0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const PropertyRun a = run_property(inline_p, 60, seed), b = run_property(speculating, 60, seed);
    failed += a.verdict == Verdict::Fail;
    CHECK(evidence_bytes(inline_p, a) == evidence_bytes(speculating, b));
    CHECK(a.classes == b.classes);
  }
  CHECK(failed > 0);  // the shrinking path was taken
}

TEST_CASE("run_suite: --threads below 0 is an input error", "[prop][threads]") {
  CHECK_THROWS_AS(run_suite(test::default_suite(), 1, 1, {"P.model.symmetry"}, {}, -1), InputError);
}

namespace {

// The run of `p` from its parts (each evaluated on its own, as a campaign shard does), merged in order;
// `first_break`: the first part with an evaluation that did not hold (parts.size() when none).
PropertyRun run_from_parts(const Property& p, int cases, std::uint64_t seed, const std::vector<CaseWindow>& parts,
                           std::size_t& evaluations, std::size_t& first_break) {
  std::vector<std::vector<RecordedCase>> records;
  for (const CaseWindow& w : parts) records.push_back(evaluate_property_part(p, cases, seed, w));
  first_break = parts.size();
  for (std::size_t k = 0; k < parts.size() && first_break == parts.size(); ++k)
    for (const RecordedCase& r : records[k])
      if (r.observation.outcome != Outcome::Holds) first_break = k;
  return run_property(p, cases, seed, merge_case_parts(parts, records), &evaluations);
}

std::vector<CaseWindow> windows_of(std::size_t size, std::size_t count) {
  std::vector<CaseWindow> parts;
  for (std::size_t k = 0; k < count; ++k) parts.push_back({k * size, k + 1 < count ? (k + 1) * size : CaseWindow{}.hi});
  return parts;
}

}  // namespace

TEST_CASE("a property's parts merge to its whole run: the merge evaluates only what follows a later part's break",
          "[prop][threads][campaign]") {
  Property p = make_property(meta("P.test.mixed", "eq. (t)", {}, "a test claim", "q3", true, 10, 40),
                             model_case(test::default_suite()), mixed);
  p.speculate = true;
  int failed = 0, finished_by_merge = 0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    std::size_t whole_evaluations = 0;
    const PropertyRun whole = run_property(p, 60, seed, {}, &whole_evaluations);
    failed += whole.verdict == Verdict::Fail;
    // One part (the whole run), parts of 25 (as a campaign splits 60 cases), of 7, and of 3 evaluations each.
    for (const auto& parts : {windows_of(60, 1), case_parts(p, 60), windows_of(7, 9), windows_of(3, 21)}) {
      std::size_t evaluations = 99, first_break = 0;
      const PropertyRun merged = run_from_parts(p, 60, seed, parts, evaluations, first_break);
      CAPTURE(seed, parts.size(), first_break);
      CHECK(evidence_bytes(p, merged) == evidence_bytes(p, whole));
      CHECK(merged.classes == whole.classes);
      // The first part follows the run to its end; after a later part's break the merge evaluates the rest.
      if (first_break == 0 || first_break == parts.size()) CHECK(evaluations == 0);
      else CHECK((evaluations > 0 && evaluations < whole_evaluations));
      finished_by_merge += first_break > 0 && first_break < parts.size();
    }
  }
  CHECK(failed > 0);             // the shrinking path, taken after a part's own failure
  CHECK(finished_by_merge > 0);  // and a later part's break
  CHECK(case_parts(p, 60).size() == 3);
  CHECK(case_parts(p, 60).back().hi == CaseWindow{}.hi);
  CHECK(case_parts(p, 10000).size() == kMaxCaseParts);
}

TEST_CASE("the suite's speculating properties split into parts that merge to their unsplit runs",
          "[prop][threads][campaign]") {
  int split = 0;
  for (const Property& p : make_suite(test::default_suite())) {
    if (!p.speculate) {
      CHECK(case_parts(p, 60).size() == 1);
      CHECK_THROWS_AS(evaluate_property_part(p, 60, 5, {}), std::invalid_argument);
      continue;
    }
    ++split;
    std::size_t evaluations = 99, first_break = 0;
    CAPTURE(p.id);
    CHECK(evidence_bytes(p, run_from_parts(p, 30, 5, case_parts(p, 30), evaluations, first_break)) ==
          evidence_bytes(p, run_property(p, 30, 5)));
    // On the default study the speculating properties hold or fail within their first 25 evaluations.
    CHECK((first_break == 0 || first_break == case_parts(p, 30).size()));
    CHECK(evaluations == 0);
  }
  CHECK(split >= 5);
}
