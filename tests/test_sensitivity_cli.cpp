// `afsmc sensitivity` at the command line: bad input exits 2 before any computing, an unwritable output 4,
// and two cheap faults give exit 0 with sensitivity.md written (same seed, same bytes).
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "test_helpers.hpp"

namespace fs = std::filesystem;
using namespace afsmc;

namespace {

int run_sensitivity(const std::string& args) { return test::run_afsmc_quietly("sensitivity " + args); }

}  // namespace

TEST_CASE("sensitivity: bad input exits 2 and an unwritable output 4", "[sensitivity][cli]") {
  REQUIRE(fs::exists(test::afsmc_binary()));
  CHECK(test::exiting_otherwise(2, "sensitivity",
                                {"--only no.such.fault", "--only K.issue17,,none", "--seed -1", "--seed x"}) ==
        std::vector<std::string>{});
  CHECK(run_sensitivity("--config /nonexistent/study.toml") == 4);
  const fs::path file = test::temp_file("test_sensitivity_cli", "a-file", "x");
  CHECK(run_sensitivity("--only nominal.printed --out " + (file / "sub").string()) ==
        4);  // a file where a directory must be
}

TEST_CASE("sensitivity: an unknown --only id is refused before --out is created", "[sensitivity][cli]") {
  // The ids are checked before --out is created: a refused run leaves nothing behind.
  const fs::path out = test::temp_dir("test_sensitivity_cli") / "sd" / "sub";
  fs::remove_all(out.parent_path());
  CHECK(run_sensitivity("--out " + out.string() + " --only nope") == 2);
  CHECK_FALSE(fs::exists(out.parent_path()));
}

TEST_CASE("sensitivity: two faults rejected give exit 0 and the same sensitivity.md twice", "[sensitivity][cli]") {
  const fs::path a = test::temp_dir("test_sensitivity_cli") / "a", b = test::temp_dir("test_sensitivity_cli") / "b";
  REQUIRE(run_sensitivity("--only K.issue17,nominal.printed --out " + a.string()) == 0);
  REQUIRE(run_sensitivity("--only K.issue17,nominal.printed --out " + b.string()) == 0);
  const std::string md = test::read_file(a / "sensitivity.md");
  CHECK(md.find("**Harmful faults: 2 of 2 rejected**") != std::string::npos);
  CHECK(md == test::read_file(b / "sensitivity.md"));
}
