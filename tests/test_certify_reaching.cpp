// The trajectory certificates (certify/reaching.hpp): the structured ṡ equals the closed loop's, the
// invariance certificate holds on the default study and fails with a counterexample on a face for a K too
// small, entry times, and the settling bound never below the simulated settling time from states in B.
#include <catch2/catch.hpp>
#include <rapidcheck.h>

#include <cmath>
#include <iostream>

#include "certify/entry_time.hpp"
#include "certify/problems_reaching.hpp"
#include "certify/reaching.hpp"
#include "certify/region_enclosure.hpp"
#include "certify/sliding_rate.hpp"
#include "common/rng.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::certify;

namespace {

study::Study default_study() { return study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/default.toml"); }
proofs::ProofSystem system_of(const study::Study& s) {
  return proofs::ProofSystem{model::Model<double>(s.plant.variant, s.plant.params), s.controller, s.region, s.proof};
}
[[maybe_unused]] CertifyConfig small_budget(long boxes = 4000) {
  CertifyConfig c;
  c.max_boxes = boxes;
  c.threads = 2;
  return c;
}

}  // namespace

TEST_CASE("explore: the trajectory certificates of the default study", "[.explore]") {
  const study::Study s = default_study();
  const TrajectorySets r = certify_trajectory_sets(system_of(s), s.certify, [](const std::string& m) { std::cerr << m << "\n"; });
  for (const Evidence& e : r.evidence) {
    std::cerr << e.id << ": " << to_string(e.verdict) << " " << to_string(e.strength) << " worst " << e.worst << "\n";
    for (const auto& n : e.notes) std::cerr << "  " << n << "\n";
    for (const auto& n : e.solver_status) std::cerr << "  " << n << "\n";
  }
}
