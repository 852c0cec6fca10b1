// The long campaign (tag [long], not in the default ctest; AFSMC_LONG_TESTS=ON registers it): every gating
// property of the default configuration, with many more cases (AFSMC_PROP_LONG_CASES, default 2000; the
// closed-loop layer a tenth of that) and the seed of RC_PARAMS if given.
#include "test_properties_support.hpp"

#include <cstdlib>

using namespace afsmc;
using namespace afsmc::properties;

TEST_CASE("long campaign: the default configuration keeps every property it keeps in the short run", "[prop][long]") {
  const char* env = std::getenv("AFSMC_PROP_LONG_CASES");
  const int cases = env ? std::atoi(env) : 2000;
  REQUIRE(cases > 0);
  const std::uint64_t seed = rc::detail::configuration().testParams.seed;
  // Every gating property; the paper's comparison claims (not gated) are known not to hold.
  for (const Property& p : make_suite(test::default_suite())) {
    if (!p.gating) continue;
    const bool simulates = p.layer() == "loop" || p.layer() == "numerics";
    const PropertyRun run = run_property(p, simulates ? std::max(1, cases / 10) : cases, seed);
    INFO(p.id << " (seed " << seed << "): " << run.message << "\n" << run.worst.detail << "\n" << run.counterexample);
    CHECK(run.verdict == Verdict::Pass);
  }
}
