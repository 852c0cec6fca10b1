// `afsmc gate` and `afsmc report` at the command line: exit 2 for bad input (before any computing), exit 1
// with JUnit and summary files for a study that must be rejected (the printed plant of eq. (2) is not
// symmetric). The binary is the one built next to this test.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_helpers.hpp"

namespace fs = std::filesystem;
using namespace afsmc;

namespace {

using test::afsmc_binary;

int run(const std::string& args) { return test::run_afsmc_quietly(args); }

fs::path temp_file(const std::string& name, const std::string& content) {
  return test::temp_file("test_gate_cli", name, content);
}

std::string read(const fs::path& p) { return test::read_file(p); }

}  // namespace

TEST_CASE("a negative seed is bad input for every command that takes one (CLI11 would wrap it)", "[cli]") {
  REQUIRE(fs::exists(afsmc_binary()));
  CHECK(run("prove --seed -3") == 2);
  CHECK(run("model --variant lagrangian --box --seed -1") == 2);
  CHECK(run("check --seed -1 --cases 1") == 2);
  CHECK(run("config --config " + temp_file("narrow.toml", "[controller.fuzzy]\ngaussian_width = 0.01\n").string()) ==
        2);
}

TEST_CASE("gate and report: bad input exits 2", "[gate][cli]") {
  REQUIRE(fs::exists(afsmc_binary()));
  CHECK(run("gate --baseline /nonexistent/baseline.json") == 4);  // unreadable: an i/o error
  CHECK(run("gate --baseline " + temp_file("bad.json", "{ not json").string()) == 2);
  CHECK(run("gate --baseline " +
            temp_file("wrong.json", R"({"format":"afsmc-baseline","format_version":7})").string()) == 2);
  CHECK(run("gate --config " + temp_file("bad.toml", "[plant]\nm2 = -1.0\n").string()) == 2);
  CHECK(run("gate --config /nonexistent/study.toml") != 0);
  CHECK(run("gate --no-such-option") == 2);
  CHECK(run("report") == 2);  // --out is required
  CHECK(run("report --committed --config x.toml --out /tmp/x") == 2);
  CHECK(run("baseline") == 2);
}

TEST_CASE("gate rejects the printed plant with exit 1 and writes JUnit and summary", "[gate][cli]") {
  const fs::path cfg = temp_file("printed.toml", R"(name = "printed-small"
[plant]
variant = "printed"
[controller.switching]
kind = "sign"
[controller.nominal]
variant = "printed"
[[scenarios]]
name = "constant"
duration = 0.2
[monte_carlo]
scenario = "constant"
runs = 2
[proof]
starts = 1
samples = 32
max_iterations = 20
[certify]
max_boxes = 200
[properties]
cases = 2
)");
  const fs::path junit = cfg.parent_path() / "junit.xml", summary = cfg.parent_path() / "summary.md";
  CHECK(run("gate --config " + cfg.string() + " --junit " + junit.string() + " --summary " + summary.string()) == 1);
  const std::string x = read(junit), m = read(summary);
  CHECK(x.rfind("<?xml", 0) == 0);
  CHECK(x.find("name=\"plant model.symmetry\"") != std::string::npos);
  CHECK(x.find("<failure type=\"FAIL\"") != std::string::npos);
  // The full gate judges the certificates (a small [certify] budget: the printed plant exhausts any).
  CHECK(x.find("classname=\"afsmc.certificates\" name=\"R.sampled\"") != std::string::npos);
  CHECK(m.rfind("## afsmc gate: FAIL", 0) == 0);
  fs::remove_all(cfg.parent_path());
}
