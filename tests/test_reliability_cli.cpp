// The exit-code contract at the command line on hostile input (README: 0 ok, 1 FAIL/INCONCLUSIVE,
// 2 bad input, 3 model cannot be evaluated, 4 i/o error, 70 internal): no signal, no clamped or defaulted
// value, no "ok" for a run that is not, and messages that stay printable. The binary is the one built
// next to this test.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/parse_vector.hpp"
#include "common/errors.hpp"
#include "test_helpers.hpp"

using namespace afsmc;

namespace fs = std::filesystem;

namespace {

using test::afsmc_binary;
using test::cat;
using test::has_control_bytes;
using test::repeat;

fs::path temp_dir() { return test::temp_dir("test_reliability_cli"); }
fs::path temp_file(const std::string& name, const std::string& content) {
  return test::temp_file("test_reliability_cli", name, content);
}

struct Outcome {
  int code = -1;  // the exit code; -1 when killed by a signal (a crash)
  std::string err;
};

// Runs `afsmc args` with a time limit, capturing stderr.
Outcome run(const std::string& args, int seconds = 60) {
  const fs::path err = temp_dir() / "stderr.txt";
  const std::string cmd = "timeout " + std::to_string(seconds) + " " + afsmc_binary().string() + " " + args +
                          " >/dev/null 2>" + err.string();
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.err = test::read_file(err);
  return o;
}

}  // namespace

TEST_CASE("a deeply nested TOML file is exit 2, not a segfault", "[reliability][cli]") {
  REQUIRE(fs::exists(afsmc_binary()));
  const Outcome o = run("config --config " + temp_file("deep.toml", cat({"[", repeat("a.", 40000), "a]\n"})).string());
  CHECK(o.code == 2);
  CHECK_THAT(o.err, Catch::Contains("deep.toml:1:"));
  CHECK(run("config --config " + temp_file("deeparr.toml", cat({"x = ", repeat("[", 40000), "\n"})).string()).code ==
        2);
}

TEST_CASE("accepted configurations do not end in bad_alloc: derived sizes are bad input at load",
          "[reliability][cli]") {
  CHECK(run("config --config " + temp_file("ts.toml", "[integrator]\nsample_time = 1e-8\n").string()).code == 2);
  CHECK(run("simulate --scenario constant --config " +
            temp_file("ts19.toml", "[integrator]\nsample_time = 1e-19\n").string())
            .code == 2);
  CHECK(run("simulate --scenario a --config " +
            temp_file("long.toml", "[[scenarios]]\nname = \"a\"\nduration = 1e6\n[monte_carlo]\nscenario = \"a\"\n")
                .string())
            .code == 2);
  const Outcome mc = run("simulate --scenario constant --monte-carlo 100000000");
  CHECK(mc.code == 2);
  CHECK_THAT(mc.err, Catch::Contains("--monte-carlo"));
  const Outcome box = run("model --box --samples 1000000000000");
  CHECK(box.code == 2);
  CHECK_THAT(box.err, Catch::Contains("--samples"));
}

TEST_CASE("a run that is not ok never exits 0", "[reliability][cli]") {
  // Metrics overflow (K = 1e308: ∫τ² = inf) used to print status ok and exit 0.
  const Outcome k = run("simulate --scenario constant --config " +
                        temp_file("k.toml", "[controller.switching]\nK = [1e308, 1e308, 1e308]\n").string());
  CHECK(k.code == 1);
  // CVODE's empty step under a 1e300 disturbance used to be "ok" with q frozen at q(0).
  const Outcome d = run("simulate --scenario c --config " +
                        temp_file("d.toml",
                                  "[[scenarios]]\nname = \"c\"\nduration = 0.5\n[scenarios.disturbance]\n"
                                  "kind = \"constant\"\namplitude = [1e300, 1e300, 1e300]\n"
                                  "[monte_carlo]\nscenario = \"c\"\n")
                            .string());
  CHECK(d.code == 1);
}

TEST_CASE("command-line integers are refused out of range or empty, never clamped or defaulted", "[reliability][cli]") {
  for (const char* args :
       {"check --seed 18446744073709551616 --cases 1", "check --seed 9223372036854775808 --cases 1",
        "check --seed '' --cases 1", "check --cases ''", "check --cases 0", "prove --starts ''", "prove --seed ''",
        "prove --seed 99999999999999999999", "model --box --seed ''", "model --box --samples ''",
        "simulate --scenario constant --monte-carlo ''", "simulate --scenario constant --monte-carlo 0",
        "reach --cap ''", "reach --cap 0", "reach --steps 31", "reach --max-boxes 0", "reach --scenario nosuch",
        "reach --scenario uncertain"}) {
    INFO(args);
    CHECK(run(args, 20).code == 2);
  }
  CHECK(run("model --box --samples 1 --seed 9223372036854775807").code == 0);
}

TEST_CASE("an unreadable baseline is an i/o error (4), a malformed one bad input (2)", "[reliability][cli]") {
  CHECK(run("gate --baseline /nonexistent/baseline.json").code == 4);
  CHECK(run("gate --baseline " + temp_dir().string()).code == 4);  // a directory
  CHECK(run("gate --baseline " + temp_file("bad.json", "{ not json").string()).code == 2);
}

TEST_CASE("a mass matrix that is not finite at the state is exit 3", "[reliability][cli]") {
  const Outcome o = run("model --q 0,0,1e154");
  CHECK(o.code == 3);
  CHECK_THAT(o.err, Catch::Contains("not finite"));
  CHECK(run("model --q 1e-320,0,0").code == 0);  // a subnormal is a finite number
}

TEST_CASE("messages echo input quoted, escaped and cut", "[reliability][cli]") {
  const Outcome ctl = run("simulate --scenario $'a\\x01\\x1b[2Jb'");
  CHECK(ctl.code == 2);
  CHECK_FALSE(has_control_bytes(ctl.err));
  CHECK_THAT(ctl.err, Catch::Contains("\\x01"));
  const Outcome cli = run("simulate --scenario constant --controller $'z\\x1b[31m'");
  CHECK(cli.code == 2);
  CHECK_FALSE(has_control_bytes(cli.err));
  const Outcome lng = run("simulate --scenario " + std::string(100000, 'x'));
  CHECK(lng.code == 2);
  CHECK(lng.err.size() < 1000);
  const fs::path nul = temp_file("nul.toml", std::string("[plant]\nvariant = \"a\0b\"\n", 24));
  const Outcome n = run("config --config " + nul.string());
  CHECK(n.code == 2);
  CHECK_FALSE(has_control_bytes(n.err));
}

TEST_CASE("gate and baseline refuse an unwritable output before computing, writing nothing",
          "[reliability][cli][gate]") {
  // --junit used to be written and --summary to fail after the whole computation. The outputs are now
  // checked first (exit 4 at once) and written through temporary files, both or neither
  // (write_files_atomically, tests/test_reliability_input.cpp).
  const fs::path junit = temp_dir() / "gate.xml";
  fs::remove(junit);
  const fs::path missing = temp_dir() / "no-such-dir" / "summary.md";
  const Outcome o = run("gate --quick --junit " + junit.string() + " --summary " + missing.string(), 60);
  CHECK(o.code == 4);
  CHECK_THAT(o.err, Catch::Contains("no-such-dir"));
  CHECK_FALSE(fs::exists(junit));
  CHECK(run("gate --quick --junit " + temp_dir().string(), 60).code == 4);  // a directory
  CHECK(run("baseline --quick --out " + missing.string(), 60).code == 4);
  for (const auto& entry : fs::directory_iterator(temp_dir()))
    CHECK(entry.path().filename().string().find(".tmp-") == std::string::npos);
}

TEST_CASE("command-line numbers: subnormals are finite, integers are not clamped, empty is not a default",
          "[reliability][cli]") {
  CHECK(cli::parse_vec3("1e-320,0,0", "--q")[0] > 0.0);
  CHECK_THROWS_AS(cli::parse_vec3("1e400,0,0", "--q"), InputError);
  CHECK_THROWS_AS(cli::parse_vec3("1,2", "--q"), InputError);
  CHECK(cli::parse_seed("9223372036854775807", "--seed") == 9223372036854775807ULL);
  for (const char* bad : {"9223372036854775808", "18446744073709551616", "", "-1", " 1", "1 ", "0x10", "1e3", "+1"}) {
    INFO("'" << bad << "'");
    CHECK_THROWS_AS(cli::parse_seed(bad, "--seed"), InputError);
  }
  CHECK(cli::parse_integer("20", "--cases", 1, 100) == 20);
  CHECK_THROWS_AS(cli::parse_integer("0", "--cases", 1, 100), InputError);
  CHECK_THROWS_AS(cli::parse_integer("101", "--cases", 1, 100), InputError);
}

TEST_CASE("gate --require-certified refuses unknown or duplicate or empty ids before computing",
          "[reliability][cli][gate]") {
  for (const char* ids : {"C.O5.nu", "C.O5.mu,C.O5.mu", "C.O5.mu,", "''", ",C.O5.mu"}) {
    INFO(ids);
    const Outcome o = run(std::string("gate --quick --require-certified ") + ids, 20);
    CHECK(o.code == 2);
    CHECK_THAT(o.err, Catch::Contains("--require-certified"));
  }
  const fs::path bad = temp_file("bad_require.toml", "[gate]\nrequire_certified = [\"C.O9.beta3\"]\n");
  const Outcome o = run("config --config " + bad.string(), 20);
  CHECK(o.code == 2);
  CHECK_THAT(o.err, Catch::Contains("gate.require_certified[0]"));
  const fs::path wrong_type = temp_file("type_require.toml", "[gate]\nrequire_certified = \"C.O5.mu\"\n");
  CHECK(run("config --config " + wrong_type.string(), 20).code == 2);
}

TEST_CASE("afsmc reach: 0 when a K is found, 1 when the cap is below it", "[reliability][cli]") {
  // The constant scenario started 0.3 from its target: a set B* small enough for a short search.
  const fs::path cfg = temp_file("reach.toml",
                                 "[[scenarios]]\nname = \"constant\"\nq0 = [0.7471975511965976, 1.2707963267948966, "
                                 "2.841592653589793]\n");
  CHECK(run("reach --quiet --steps 0 --max-boxes 20000 --config " + cfg.string(), 120).code == 0);
  CHECK(run("reach --quiet --steps 0 --max-boxes 4000 --cap 2 --config " + cfg.string(), 120).code == 1);
}

TEST_CASE(
    "proof logs at the command line: written by prove, re-checked with exit 0, 1 when a leaf lies, 2 and 4 on bad "
    "input",
    "[reliability][cli][check]") {
  // Refused before computing: options that cannot make or check proof logs.
  for (const char* args :
       {"prove --no-certify --certificates logs", "prove --certificates ''",
        "prove --shard 1/2 --out p.json --certificates logs", "check-certificate", "check-certificate ''",
        "report --quick --no-recheck --out r", "report --shard 1/2 --out p.json --threads 2",
        "gate --quick --certificates logs", "gate --threads 2", "gate --certificates ''"}) {
    INFO(args);
    const Outcome o = run(args, 20);
    CHECK(o.code == 2);
    CHECK_FALSE(o.err.empty());
  }
  CHECK(run("check-certificate " + (temp_dir() / "no-such.json").string(), 20).code == 4);
  CHECK(run("check-certificate " + temp_file("garbage.json", "{\"format\": \"afsmc proof log\"").string(), 20).code ==
        2);

  const fs::path dir = temp_dir() / "logs";
  fs::remove_all(dir);
  REQUIRE(run("prove --quiet --starts 1 --certificates " + dir.string(), 120).code == 0);
  const fs::path mu = dir / "C.O5.mu.json";
  REQUIRE(fs::exists(mu));
  CHECK(run("check-certificate --threads 2 " + mu.string(), 60).code == 0);
  // The same file with its one leaf's bound (and the claim with it) lowered below sup ||M||: exit 1, leaf named.
  nlohmann::json j = nlohmann::json::parse(test::read_file(mu));
  auto& leaf = j["runs"][0]["tree"].back();
  REQUIRE(leaf[0] == "closed");
  leaf[1] = 1.0;
  j["runs"][0]["result"]["upper"] = 1.0;
  j["evidence"]["figures"]["proven_upper"] = 1.0;
  const fs::path lied = temp_file("C.O5.mu.lowered.json", j.dump());
  const fs::path out = temp_dir() / "check-stdout.txt";
  const int status = std::system(
      (afsmc_binary().string() + " check-certificate " + lied.string() + " >" + out.string() + " 2>&1").c_str());
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  CHECK_THAT(test::read_file(out), Catch::Contains("FAILS  C.O5.mu") && Catch::Contains("leaf"));
}

TEST_CASE("afsmc eval replays a counterexample of the report, and refuses what is not a point", "[reliability][cli]") {
  const std::string src = AFSMC_SOURCE_DIR;
  const std::string results = src + "/reports/default/results.json";
  std::string centre;  // the default region's centre: q at the Section 4 target, everything else 0
  for (const auto& n : {"q1=1.0471975511965976", "q2=1.5707963267948966", "q3=3.141592653589793"})
    centre += std::string(centre.empty() ? "" : ",") + n;
  for (const char* b : {"qd", "e", "ed", "qdd_des", "f_ext"})
    for (int i = 1; i <= 3; ++i) centre += "," + std::string(b) + std::to_string(i) + "=0";
  centre += ",dev_m1=0,dev_m2=0,dev_m3=0,dev_Iz=0";
  CHECK(run("eval --point " + centre, 20).code == 0);  // s = 0: nothing asked is violated there
  for (const std::string& args : std::vector<std::string>{
           "eval", "eval --point q1=1", "eval --point " + centre + ",q1=2", "eval --point " + centre + ",x9=1",
           "eval --point " + centre + " --constants beta1=1,beta2=x,mu=1", "eval --from-evidence errata.eq10.global",
           "eval --results " + results, "eval --point " + centre + " --from-evidence O10.decrease --results " + results,
           "eval --from-evidence model.symmetry --results " + results,
           "eval --from-evidence no.such --results " + results,
           "eval --config " + src + "/configs/paper-printed.toml --from-evidence errata.eq10.global --results " +
               results}) {
    INFO(args);
    const Outcome o = run(args, 20);
    CHECK(o.code == 2);
    CHECK_FALSE(o.err.empty());
  }
  // The erratum's counterexample (dV/dt > 0 outside the boundary layer) re-derived from the study alone: exit 1,
  // and the value is the evidence's, to the last bit.
  const fs::path out = temp_dir() / "eval.json";
  const int status =
      std::system((afsmc_binary().string() + " eval --json --from-evidence errata.eq10.global --results " + results +
                   " >" + out.string())
                      .c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  const nlohmann::json j = nlohmann::json::parse(test::read_file(out));
  double worst = std::nan("");
  const nlohmann::json all = nlohmann::json::parse(test::read_file(results));
  for (const auto& g : all["groups"])
    for (const auto& e : g["evidence"])
      if (e["id"] == "errata.eq10.global") worst = e["worst"].get<double>();
  bool seen = false;
  for (const auto& c : j["conditions"])
    if (c["id"] == "O10.decrease") {
      seen = true;
      CHECK(c["verdict"] == "VIOLATED");
      CHECK(c["value"].get<double>() == worst);
    }
  CHECK(seen);
}
