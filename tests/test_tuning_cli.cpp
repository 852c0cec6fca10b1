// `afsmc tune` at the command line: bad input exits 2 before any computing, an unwritable output 4; a small search
// writes tuning.md, figures, data and a ready TOML, with the same bytes twice (the seed replays it).
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "test_helpers.hpp"

namespace fs = std::filesystem;
using namespace afsmc;

namespace {

int run_tune(const std::string& args) { return test::run_afsmc_quietly("tune " + args); }

// A study the search answers in about a second: the constant target alone, K searched, the rest at a tuning
// known to meet the claims (tests/test_tuning_search.cpp).
const char* kSmallStudy = R"([controller.switching]
phi = [1.586, 0.3421, 0.03007]
[controller.fuzzy]
output = [7.256, 10.884, 14.512, 18.14, 21.768]
e_universe = [0.2272, 8.225, 0.275]
ed_universe = [0.2522, 4.214, 0.2412]
gaussian_width = 0.9403
[[scenarios]]
name = "constant"
duration = 2.0
[monte_carlo]
scenario = "constant"
[tuning]
vary = ["K", "omega"]
K_min = [30.0, 30.0, 30.0]
evaluations = 40
latin_hypercube = 12
sweep_points = 3
)";

}  // namespace

TEST_CASE("tune: bad input exits 2 and an unwritable output 4", "[tuning][cli]") {
  REQUIRE(fs::exists(test::afsmc_binary()));
  CHECK(test::exiting_otherwise(2, "tune", {"--budget 0", "--budget x", "--seed -1", "--no-such-option"}) ==
        std::vector<std::string>{});
  CHECK(run_tune("--config " + test::temp_file("test_tuning_cli", "bad.toml", "[tuning]\nvary = [\"Q\"]\n").string()) ==
        2);
  CHECK(run_tune("--config " +
                 test::temp_file("test_tuning_cli", "bad2.toml", "[tuning]\ntorque_limit = [1, 0, 1]\n").string()) ==
        2);
  CHECK(run_tune("--config /nonexistent/study.toml") == 4);
  const fs::path file = test::temp_file("test_tuning_cli", "a-file", "x");
  CHECK(run_tune("--budget 1 --out " + (file / "sub").string()) == 4);  // a file where a directory must be
}

TEST_CASE("tune: a small search writes its outputs with the same bytes twice, exit 0 when a tuning is found",
          "[tuning][cli]") {
  const fs::path config = test::temp_file("test_tuning_cli", "small.toml", kSmallStudy);
  const fs::path a = test::temp_dir("test_tuning_cli") / "a", b = test::temp_dir("test_tuning_cli") / "b";
  REQUIRE(run_tune("--config " + config.string() + " --out " + a.string()) == 0);
  REQUIRE(run_tune("--config " + config.string() + " --threads 1 --out " + b.string()) == 0);
  for (const char* f : {"tuning.md", "best-afsmc.toml", "figures/tuning-pareto.svg", "figures/tuning-sensitivity-K.svg",
                        "data/tuning-evaluations.csv", "data/tuning-sensitivity.csv"}) {
    INFO(f);
    REQUIRE(fs::exists(a / f));
    CHECK(test::read_file(a / f) == test::read_file(b / f));
  }
  const std::string md = test::read_file(a / "tuning.md");
  CHECK(md.find("holds for tuning K.joint1 = ") != std::string::npos);
  // The ready TOML is a valid study.
  const std::string check =
      test::afsmc_binary().string() + " config --config " + (a / "best-afsmc.toml").string() + " >/dev/null 2>&1";
  CHECK(std::system(check.c_str()) == 0);
  // With an actuator limit below the gravity load of joint 2 nothing is found: exit 1.
  const fs::path weak = test::temp_file("test_tuning_cli", "weak.toml",
                                        std::string(kSmallStudy) + "torque_limit = [5000.0, 300.0, 5000.0]\n");
  CHECK(run_tune("--config " + weak.string() + " --budget 4 --no-baselines --no-sensitivity") == 1);
}
