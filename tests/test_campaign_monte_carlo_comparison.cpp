// Section 5's paired comparison over the Monte Carlo draws (campaign/monte_carlo_comparison.hpp): one entry per
// baseline in compared_kinds order, every draw paired, the mean difference the difference of the means, its
// interval from the spread of the paired differences, deterministic; the computed-torque baseline, which tracks
// with many times the torque, beats the AFSMC on every draw, and the AFSMC beats the constant-lambda SMC.
#include <catch2/catch.hpp>

#include "campaign/monte_carlo_comparison.hpp"
#include "study/load.hpp"

using namespace afsmc;

TEST_CASE("Monte Carlo comparison: paired runs, one entry per baseline, deterministic") {
  study::Study s = study::default_study();
  s.monte_carlo.runs = 8;
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  const std::vector<campaign::MonteCarloComparison> c = campaign::compare_over_monte_carlo(s, plant);
  REQUIRE(c.size() == 3);
  CHECK(c[0].baseline == "smc");
  CHECK(c[1].baseline == "ctc");
  CHECK(c[2].baseline == "slotine_li");
  for (const auto& x : c) {
    CHECK(x.paired == 8);
    CHECK(x.failed == 0);
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(x.mean_difference[i] == Approx(x.mean_under_test[i] - x.mean_baseline[i]).margin(1e-12));
      CHECK(x.half_width[i] > 0.0);
      CHECK(x.wins[i] <= x.paired);
    }
  }
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(c[0].wins[i] == 8);  // AFSMC better than constant-lambda SMC on every draw
    CHECK(c[1].wins[i] == 0);  // CTC better than AFSMC on every draw (with its larger torque)
    CHECK(c[1].mean_difference[i] - c[1].half_width[i] > 0.0);
  }
  const std::vector<campaign::MonteCarloComparison> again = campaign::compare_over_monte_carlo(s, plant);
  for (std::size_t k = 0; k < c.size(); ++k)
    for (std::size_t i = 0; i < 3; ++i) CHECK(again[k].mean_difference[i] == c[k].mean_difference[i]);
  // Another controller under test: the AFSMC becomes a baseline, the controller under test is left out.
  s.controller.kind = control::ControllerKind::Smc;
  const std::vector<campaign::MonteCarloComparison> smc = campaign::compare_over_monte_carlo(s, plant);
  REQUIRE(smc.size() == 3);
  CHECK(smc[0].baseline == "afsmc");
  s.monte_carlo.runs = 0;
  CHECK(campaign::compare_over_monte_carlo(s, plant).empty());
}
