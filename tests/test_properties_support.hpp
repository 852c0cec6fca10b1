#pragma once
// Shared by the tests/test_properties_*.cpp files: the configurations, and running a suite Property inside
// Catch2 the way rapidcheck/catch.h's rc::prop does (a SECTION; seed and case count from RC_PARAMS through
// rapidcheck's configuration), but with the property's own discard ratio, which rc::prop cannot set.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "properties/properties.hpp"
#include "study/load.hpp"

namespace afsmc::properties::test {

inline SuiteConfig default_suite() { return suite_config(study::default_study()); }
inline SuiteConfig printed_suite() {
  return suite_config(study::load_study(AFSMC_SOURCE_DIR "/configs/paper-printed.toml"));
}

// A study over the whole workspace of configs/workspace.toml (triangular sets), with the first session's
// K = [30, 60, 40]: the default of the first session, where the pinned counterexamples of
// test_properties_regressions.cpp were found. The default region now is the neighbourhood its K provably covers.
inline study::Study on_workspace(study::Study s) {
  const study::Study w = study::load_study(AFSMC_SOURCE_DIR "/configs/workspace.toml");
  s.region = w.region;
  s.controller.fuzzy.membership = w.controller.fuzzy.membership;
  s.controller.switching.K = {30.0, 60.0, 40.0};
  return s;
}
inline SuiteConfig workspace_suite() { return suite_config(on_workspace(study::default_study())); }
// The print verbatim over the workspace: its M is indefinite there (near the Section 4 target it is not).
inline SuiteConfig printed_workspace_suite() {
  return suite_config(on_workspace(study::load_study(AFSMC_SOURCE_DIR "/configs/paper-printed.toml")));
}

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
    // What the cases covered (properties/case_classes.hpp), in the test output as rc::prop shows it.
    if (result.template is<SuccessResult>() && !result.template get<SuccessResult>().distribution.empty()) {
      WARN(p.id << ": " << ss.str());
    }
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
