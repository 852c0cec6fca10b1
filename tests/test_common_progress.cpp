// The progress line of long work (common/progress.hpp): shown only when enabled (a terminal, no --quiet),
// never otherwise, so logs and report bytes stay clean; the certificates and the report's Monte Carlo step
// count into it; and --quiet is accepted by the long commands.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "campaign/gating_groups.hpp"
#include "campaign/study_systems.hpp"
#include "certify/certify.hpp"
#include "certify/reaching.hpp"
#include "common/progress.hpp"
#include "study/load.hpp"
#include "test_helpers.hpp"

using afsmc::ProgressReporter;
namespace fs = std::filesystem;
namespace certify = afsmc::certify;

namespace {
afsmc::study::Study default_study() {
  return afsmc::study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/default.toml");
}
certify::CertifyConfig small_budget() {
  certify::CertifyConfig c;
  c.max_boxes = 100;  // every run reports from its first round: a small budget shows the same names
  c.threads = 1;
  return c;
}
// What the certificates write through the callback of a reporter enabled or not (delay 0); the trajectory
// sets (the longer part) only where asked.
std::string certificate_progress(bool enabled, bool trajectory_sets) {
  const afsmc::study::Study s = default_study();
  std::ostringstream out;
  {
    ProgressReporter r(out, enabled, std::chrono::seconds(0));
    certify::certify_obligations(afsmc::campaign::proof_system(s), small_budget(), {}, {}, {"C.O5.lambda_min"},
                                 r.callback());
    if (trajectory_sets)
      certify::certify_trajectory_sets(afsmc::campaign::proof_system(s), small_budget(), {}, {}, r.callback());
  }
  return out.str();
}
std::string monte_carlo_progress(bool enabled) {
  afsmc::study::Study s = default_study();
  s.monte_carlo.runs = 3;
  for (auto& sc : s.scenarios) sc.duration = 0.05;
  std::ostringstream out;
  {
    ProgressReporter r(out, enabled, std::chrono::seconds(0));
    afsmc::campaign::monte_carlo_report(s, afsmc::model::Model<double>(s.plant.variant, s.plant.params), r.callback());
  }
  return out.str();
}
}  // namespace

TEST_CASE("a disabled reporter writes nothing and hands out empty callbacks", "[progress]") {
  std::ostringstream out;
  {
    ProgressReporter r(out, false, std::chrono::seconds(0));
    CHECK_FALSE(r.callback());
    CHECK_FALSE(r.stage_callback());
    r.update("monte carlo", "runs", 1, 2);
    r.update("monte carlo", "runs", 2, 2);
    r.clear();
  }
  CHECK(out.str().empty());
}

TEST_CASE("an enabled reporter shows done/total, elapsed and the rest, then clears its line", "[progress]") {
  std::ostringstream out;
  {
    ProgressReporter r(out, true, std::chrono::seconds(0));
    r.callback()("monte carlo", "runs", 1, 4);
  }
  const std::string s = out.str();
  CHECK_THAT(s, Catch::Contains("afsmc: monte carlo: 1/4 runs, "));
  CHECK_THAT(s, Catch::Contains(" elapsed, ~"));
  CHECK_THAT(s, Catch::EndsWith("\r\033[K"));  // the destructor leaves a clean line
}

TEST_CASE("a stage shorter than the delay is never shown", "[progress]") {
  std::ostringstream out;
  ProgressReporter r(out, true, std::chrono::hours(1));
  for (std::size_t k = 1; k <= 100; ++k) r.update("quick", "items", k, 100);
  r.clear();
  CHECK(out.str().empty());
}

TEST_CASE("an empty stage clears the line, and stages from two threads keep their own clocks", "[progress]") {
  std::ostringstream out;
  ProgressReporter r(out, true, std::chrono::seconds(0));
  r.update("a", "runs", 1, 4);
  r.update("b", "boxes", 1, 9);
  r.update("a", "runs", 4, 4);  // the last item is drawn however soon after the last draw
  CHECK_THAT(out.str(), Catch::Contains("afsmc: a: 4/4 runs"));
  out.str("");
  r.update("", "", 0, 0);
  CHECK(out.str() == "\r\033[K");
  out.str("");
  r.update("", "", 0, 0);  // nothing shown: nothing to clear
  CHECK(out.str().empty());
}

TEST_CASE("every branch-and-bound run of the C.* and R.* certificates counts its boxes", "[progress][certify]") {
  const std::string s = certificate_progress(true, true);
  CHECK_THAT(s, Catch::Contains("afsmc: certify: ") && Catch::Contains("/100 boxes, "));
  CHECK_THAT(s, Catch::Contains("certify: -lambda_min"));       // C.O5.lambda_min
  CHECK_THAT(s, Catch::Contains("certify: sign(s_1) sdot_1"));  // R.reaching
  CHECK_THAT(s, Catch::Contains("certify: e_1 edot_1"));        // R.invariant's faces
  CHECK(certificate_progress(false, false).empty());
}

TEST_CASE("the report's Monte Carlo step counts its runs", "[progress]") {
  CHECK_THAT(monte_carlo_progress(true), Catch::Contains("afsmc: monte carlo: 3/3 runs, "));
  CHECK(monte_carlo_progress(false).empty());
}

TEST_CASE("progress is not wanted when stderr is not a terminal, nor with --quiet", "[progress]") {
  // Whatever ctest gives us, point fd 2 at a file for the check, then put it back.
  const fs::path file = afsmc::test::temp_dir("test_common_progress") / "stderr.txt";
  const int saved = dup(STDERR_FILENO);
  const int fd = open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  REQUIRE(saved >= 0);
  REQUIRE(fd >= 0);
  dup2(fd, STDERR_FILENO);
  const bool plain = ProgressReporter::wanted(false), quiet = ProgressReporter::wanted(true);
  dup2(saved, STDERR_FILENO);
  close(fd);
  close(saved);
  CHECK_FALSE(plain);
  CHECK_FALSE(quiet);
}

namespace {
struct Outcome {
  int code = -1;
  std::string err;
};
Outcome run(const std::string& args) {
  const fs::path err = afsmc::test::temp_dir("test_common_progress") / "cli-stderr.txt";
  const std::string cmd =
      "timeout 120 " + afsmc::test::afsmc_binary().string() + " " + args + " >/dev/null 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, afsmc::test::read_file(err)};
}
}  // namespace

TEST_CASE("the long commands accept --quiet", "[progress][cli]") {
  // A missing study file is an i/o error (4) after the options were parsed; an unknown option would be 2.
  for (const char* cmd :
       {"simulate --scenario constant", "prove", "check", "report --out /tmp/x", "gate", "baseline --out /tmp/x"}) {
    INFO(cmd);
    const Outcome o = run(std::string(cmd) + " --quiet --config /nonexistent/study.toml");
    CHECK(o.code == 4);
  }
}

TEST_CASE("a Monte Carlo campaign writes no progress when stderr is not a terminal", "[progress][cli]") {
  const Outcome o = run("simulate --scenario constant --monte-carlo 2");
  CHECK(o.code == 0);
  CHECK(o.err.empty());
}
