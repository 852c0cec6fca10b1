// Certified margins (certify/margin_bisection.hpp, certify/margins.hpp, afsmc margins): the bracket's ends are
// evaluated values on the right sides of a threshold, whatever the predicate; bad input is exit 2 before any
// computing. The chain itself (15 s per evaluation on configs/robust.toml) runs in the [long] case.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "campaign/study_systems.hpp"
#include "certify/margin_bisection.hpp"
#include "certify/margins.hpp"
#include "common/errors.hpp"
#include "study/load.hpp"
#include "test_helpers.hpp"

using namespace afsmc;
using certify::bracket_margin;

namespace {

int margins_exit(const std::string& args) {
  return test::exit_code_of("timeout 60 " + test::afsmc_binary().string() + " margins --quiet " + args +
                            " >/dev/null 2>/dev/null");
}

}  // namespace

TEST_CASE("margin bisection: the ends bracket the threshold, each an evaluated value", "[certify][margins]") {
  int calls = 0;
  SECTION("closes below 0.37: from 1 down to a closed value, then bisected") {
    const auto b = bracket_margin(1.0, 0.0, 16.0, true, 3, 3, 0.25, [&](double v) { return ++calls, v <= 0.37; });
    CHECK(b.certified <= 0.37);
    CHECK(b.open > 0.37);
    CHECK(b.open - b.certified <= 0.25 / 8 + 1e-15);  // three halvings of [0.25, 0.5]
    CHECK(calls == static_cast<int>(b.steps.size()));
    CHECK(calls == 6);  // 1, 0.5, 0.25, then 3 midpoints
  }
  SECTION("closes above 3.3 (a least gain scale): from 1 up, then bisected") {
    const auto b = bracket_margin(1.0, 1.0 / 64, 64.0, false, 3, 3, 1.0, [&](double v) { return ++calls, v >= 3.3; });
    CHECK(b.certified >= 3.3);
    CHECK(b.open < 3.3);
    CHECK(b.certified - b.open <= 2.0 / 8 + 1e-15);
  }
  SECTION("from 0 the first step outwards is first_step") {
    const auto b = bracket_margin(0.0, 0.0, 0.8, true, 3, 0, 0.05, [&](double v) { return v <= 0.12; });
    REQUIRE(b.steps.size() >= 3);
    CHECK(b.steps[1].value == 0.05);
    CHECK(b.steps[2].value == 0.1);
    CHECK(b.certified == 0.1);
    CHECK(b.open == 0.2);
  }
  SECTION("never closed: no certified end; always closed: no open end, up to the limit") {
    const auto never = bracket_margin(1.0, 0.0, 16.0, true, 3, 3, 0.25, [](double) { return false; });
    CHECK(std::isnan(never.certified));
    CHECK(never.open == 0.125);
    const auto always = bracket_margin(1.0, 0.0, 2.0, true, 5, 3, 0.25, [](double) { return true; });
    CHECK(always.certified == 2.0);  // the limit, reached without going past it
    CHECK(std::isnan(always.open));
    CHECK(always.steps.size() == 2);
  }
  SECTION("a predicate that is not monotone: the ends are still what was evaluated there") {
    auto bumpy = [](double v) { return v < 0.3 || (v > 0.6 && v < 0.7); };
    const auto b = bracket_margin(1.0, 0.0, 16.0, true, 3, 4, 0.25, bumpy);
    CHECK(bumpy(b.certified));
    CHECK_FALSE(bumpy(b.open));
    for (const auto& s : b.steps) CHECK(s.closed == bumpy(s.value));
  }
}

TEST_CASE("afsmc margins: bad input is exit 2 before computing", "[certify][margins][cli]") {
  CHECK(margins_exit("--only M.nope") == 2);
  CHECK(margins_exit("--expansions 11") == 2);
  CHECK(margins_exit("--bisections -1") == 2);
  CHECK(margins_exit("--bisections abc") == 2);
  // A study whose scenarios have no disturbance: nothing to scale.
  const auto cfg = test::temp_file("test_certify_margins", "calm.toml",
                                   "[[scenarios]]\nname = \"constant\"\n[scenarios.disturbance]\nkind = \"none\"\n");
  CHECK(margins_exit("--config " + cfg.string()) == 2);
  const study::Study s = study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/robust.toml");
  certify::MarginOptions o;
  o.disturbance_bound = Vec3<double>(5, 10, 5);
  o.only = {"M.nope"};
  CHECK_THROWS_AS(certify::certified_margins(campaign::proof_system(s), s.certify, campaign::trajectory_options(s), o),
                  InputError);
  o.only = {};
  o.gain_deviation = 1.0;
  CHECK_THROWS_AS(certify::certified_margins(campaign::proof_system(s), s.certify, campaign::trajectory_options(s), o),
                  InputError);
}

TEST_CASE("afsmc margins on configs/robust.toml: the gain scale's bracket holds K and is certified there",
          "[certify][margins][long]") {
  const study::Study s = study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/robust.toml");
  certify::MarginOptions o;
  o.disturbance_bound = Vec3<double>(5, 10, 5);
  o.only = {"M.gain_scale"};
  o.expansions = 1;
  o.bisections = 1;
  const auto ev = certify::certified_margins(campaign::proof_system(s), s.certify, campaign::trajectory_options(s), o);
  REQUIRE(ev.size() == 1);
  INFO(ev[0].notes.front());
  CHECK(ev[0].verdict == Verdict::Pass);  // K x 1 closes at the scenarios' bound and 10 %
  CHECK(ev[0].figures.at("certified") <= 1.0);
  CHECK(ev[0].figures.at("open") < ev[0].figures.at("certified"));
}
