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

int run_sensitivity(const std::string& args) {
  const std::string cmd = test::afsmc_binary().string() + " sensitivity " + args + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("sensitivity: bad input exits 2 and an unwritable output 4", "[sensitivity][cli]") {
  REQUIRE(fs::exists(test::afsmc_binary()));
  CHECK(run_sensitivity("--only no.such.fault") == 2);
  CHECK(run_sensitivity("--only K.issue17,,none") == 2);
  CHECK(run_sensitivity("--seed -1") == 2);
  CHECK(run_sensitivity("--seed x") == 2);
  CHECK(run_sensitivity("--config /nonexistent/study.toml") == 4);
  const fs::path file = test::temp_file("test_sensitivity_cli", "a-file", "x");
  CHECK(run_sensitivity("--only nominal.printed --out " + (file / "sub").string()) ==
        4);  // a file where a directory must be
}

TEST_CASE("sensitivity: an unknown --only id is refused before --out is created", "[sensitivity][cli]") {
  // Issue 41: the directory used to be created first, then the id refused (exit 2).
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
