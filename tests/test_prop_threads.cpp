// The suite's results do not depend on the thread count, and evaluating outside rapidcheck
// (Property::speculate, case_oracle.hpp) finds what the inline evaluation finds: same evidence bytes.
#include <nlohmann/json.hpp>

#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "properties/generators.hpp"
#include "properties/model_properties.hpp"
#include "test_prop_support.hpp"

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
