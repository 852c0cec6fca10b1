// `afsmc enclose` at the command line: exit 0 with the evidence as JSON and the per-sample CSV when the
// enclosure reaches the end, 1 when it stops (the sample named), 2 on bad input (the field named).
#include <sys/wait.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <sstream>

#include "test_helpers.hpp"

using namespace afsmc;

namespace {

struct Outcome {
  int code = -1;
  std::string out, err;
};

Outcome enclose_cli(const std::string& args) {
  const auto dir = test::temp_dir("enclose_cli");
  const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
  const std::string cmd =
      "timeout 120 " + test::afsmc_binary().string() + " enclose --quiet --no-set " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = test::read_file(out);
  o.err = test::read_file(err);
  return o;
}

// A study whose scenarios are short: "short" (the constant target, 0.3 s) and "noisy" (the same with the
// band-limited noise disturbance), "stepped" (a step disturbance, which has no Taylor series in time).
std::string short_study() {
  return test::temp_file(
             "enclose_cli", "short.toml",
             "[monte_carlo]\nscenario = \"short\"\n"
             "[[scenarios]]\nname = \"short\"\nduration = 0.3\n"
             "[[scenarios]]\nname = \"noisy\"\nduration = 0.3\n[scenarios.disturbance]\nkind = \"noise\"\n"
             "[[scenarios]]\nname = \"stepped\"\nduration = 0.3\n[scenarios.disturbance]\nkind = \"step\"\n")
      .string();
}

}  // namespace

TEST_CASE("afsmc enclose: exit 0, the evidence as JSON and the enclosure per sample as CSV", "[enclose][cli]") {
  const std::string csv = (test::temp_dir("enclose_cli") / "short.csv").string();
  const Outcome o = enclose_cli("--config " + short_study() + " --scenario short --json --csv " + csv);
  REQUIRE(o.code == 0);
  const nlohmann::json j = nlohmann::json::parse(o.out);
  CHECK(j.at("complete").get<bool>());
  CHECK(j.at("samples").get<int>() == 301);
  CHECK(j.at("end_width").get<double>() < 1e-9);
  bool run_pass = false;
  for (const auto& e : j.at("evidence"))
    if (e.at("id") == "enclose.run") run_pass = e.at("verdict") == "PASS" && e.at("strength") == "certified";
  CHECK(run_pass);
  std::istringstream lines(test::read_file(csv));
  std::string header, line;
  std::getline(lines, header);
  CHECK(header.rfind("t,q1_lo,q1_hi,q1_width,", 0) == 0);
  int rows = 0;
  while (std::getline(lines, line)) ++rows;
  CHECK(rows == 301);
}

TEST_CASE("afsmc enclose: exit 1 when the enclosure stops, naming the sample", "[enclose][cli]") {
  const Outcome o = enclose_cli("--config " + short_study() + " --scenario noisy --disturbance bound --json");
  REQUIRE(o.code == 1);
  const nlohmann::json j = nlohmann::json::parse(o.out);
  CHECK_FALSE(j.at("complete").get<bool>());
  CHECK(j.at("failure").get<std::string>().rfind("sample ", 0) == 0);
}

TEST_CASE("afsmc enclose: exit 2 on bad input, naming the field", "[enclose][cli]") {
  const std::string study = short_study();
  const struct {
    std::string args, field;
  } cases[] = {
      {"--config " + study + " --scenario short --x0-box abc", "--x0-box"},
      {"--config " + study + " --scenario short --parameter-box 1", "--parameter-box"},
      {"--config " + study + " --scenario short --disturbance maybe", "--disturbance"},
      {"--config " + study + " --scenario missing", "--scenario"},
      {"--config " + study + " --scenario stepped", "scenarios.disturbance.kind"},
  };
  for (const auto& c : cases) {
    INFO(c.args);
    const Outcome o = enclose_cli(c.args);
    CHECK(o.code == 2);
    CHECK(o.err.find(c.field) != std::string::npos);
  }
}
