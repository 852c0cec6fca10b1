// The long campaign (tag [long], not in the default ctest; AFSMC_LONG_TESTS=ON registers it): every property
// that holds on the default configuration, with many more cases (AFSMC_PROP_LONG_CASES, default 2000; the
// closed-loop layer a tenth of that) and the seed of RC_PARAMS if given.
#include "test_prop_support.hpp"

#include <cstdlib>

using namespace afsmc;
using namespace afsmc::properties;

TEST_CASE("long campaign: the default configuration keeps every property it keeps in the short run", "[prop][long]") {
  const char* env = std::getenv("AFSMC_PROP_LONG_CASES");
  const int cases = env ? std::atoi(env) : 2000;
  REQUIRE(cases > 0);
  const std::uint64_t seed = rc::detail::configuration().testParams.seed;
  // Known not to hold on the default configuration (findings, see test_prop_regressions.cpp).
  const std::vector<std::string> known{"P.law.K_adequate", "P.loop.lyapunov_decrease", "P.loop.afsmc_vs_ctc",
                                       "P.loop.afsmc_vs_smc"};
  for (const Property& p : make_suite(test::default_suite())) {
    if (std::find(known.begin(), known.end(), p.id) != known.end()) continue;
    const bool simulates = p.layer() == "loop" || p.layer() == "numerics";
    const PropertyRun run = run_property(p, simulates ? std::max(1, cases / 10) : cases, seed);
    INFO(p.id << " (seed " << seed << "): " << run.message << "\n" << run.worst.detail << "\n" << run.counterexample);
    CHECK(run.verdict == Verdict::Pass);
  }
}
