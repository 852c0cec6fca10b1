#pragma once
// Shared by the tests/test_prop_*.cpp executables: the configurations, and running a suite Property inside
// Catch2 the way rapidcheck/catch.h's rc::prop does (a SECTION; seed and case count from RC_PARAMS through
// rapidcheck's configuration), but with the property's own discard ratio, which rc::prop cannot set.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <sstream>
#include <string>

#include "properties/properties.hpp"
#include "study/load.hpp"

namespace afsmc::properties::test {

inline SuiteConfig default_suite() { return suite_config(study::default_study()); }
inline SuiteConfig printed_suite() { return suite_config(study::load_study(AFSMC_SOURCE_DIR "/configs/paper-printed.toml")); }

inline const Property& find(const std::vector<Property>& ps, const std::string& id) {
  for (const auto& p : ps)
    if (p.id == id) return p;
  FAIL("no property " << id);
  throw std::logic_error("unreachable");
}

// rc::prop for a suite property: passes when rapidcheck finds no counterexample (a case that cannot be
// evaluated fails it: the testable without a sink fails closed).
inline void prop_holds(const Property& p) {
  using namespace rc::detail;
  SECTION(p.id) {
    TestParams params = configuration().testParams;  // RC_PARAMS: seed, max_success, ...
    params.maxDiscardRatio = p.max_discard_ratio;
    TestMetadata meta;
    meta.id = p.id;
    meta.description = p.claim;
    const auto result = checkProperty(toProperty(p.testable()), meta, params);
    std::ostringstream ss;
    printResultMessage(result, ss);
    INFO(p.id << ": " << ss.str());
    CHECK(result.template is<SuccessResult>());
  }
}

// The verdict of `cases` cases from a fixed seed (for the properties that must FAIL or be INCONCLUSIVE on a
// configuration: a fixed seed keeps the demonstration deterministic). Shrinking is cut to `shrink_budget`
// evaluations: the verdict is what these tests need, and the simulations are expensive.
inline PropertyRun run_fixed(const Property& p, int cases = 100, std::uint64_t seed = 42, int shrink_budget = 0) {
  Property q = p;
  q.shrink_budget = shrink_budget;
  return run_property(q, cases, seed);
}

}  // namespace afsmc::properties::test
