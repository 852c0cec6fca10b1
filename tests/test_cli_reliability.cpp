// The exit-code contract at the command line on hostile input (README: 0 ok, 1 FAIL/INCONCLUSIVE,
// 2 bad input, 3 model cannot be evaluated, 4 i/o error, 70 internal): no signal, no clamped or defaulted
// value, no "ok" for a run that is not, and messages that stay printable. The binary is the one built
// next to this test.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <sys/wait.h>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>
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

fs::path temp_dir() { return test::temp_dir("test_cli_reliability"); }
fs::path temp_file(const std::string& name, const std::string& content) {
  return test::temp_file("test_cli_reliability", name, content);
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
  // Metrics that overflow (K = 1e308: ∫τ² = inf) make a failed run, not status ok.
  const Outcome k = run("simulate --scenario constant --config " +
                        temp_file("k.toml", "[controller.switching]\nK = [1e308, 1e308, 1e308]\n").string());
  CHECK(k.code == 1);
  // CVODE's empty step under a 1e300 disturbance (q frozen at q(0)) is a failed run, not "ok".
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
  // The outputs are checked first (exit 4 at once, not after the whole computation) and written through
  // temporary files, both or neither (write_files_atomically, tests/test_study_reliability_input.cpp).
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
  // The constant scenario started 0.035 from its target: a set B* small enough for a short search, which the
  // study's K does not certify (the gain search's own case, tests/test_certify_gain_search.cpp).
  const fs::path cfg = temp_file("reach.toml",
                                 "[[scenarios]]\nname = \"constant\"\nq0 = [1.0121975511965976, 1.5357963267948966, "
                                 "3.1065926535897931]\n");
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
  // On a region a fifth of the default's (the logs' format and checks do not depend on it): 0.45x the time.
  const fs::path small = temp_file("small-region.toml",
                                   "[region]\nq_lo = [0.9471975511965976, 1.4707963267948966, 3.041592653589793]\n"
                                   "q_hi = [1.1471975511965976, 1.6707963267948966, 3.241592653589793]\n"
                                   "qd_max = [0.1, 0.1, 0.1]\n");
  REQUIRE(run("prove --quiet --starts 1 --config " + small.string() + " --certificates " + dir.string(), 120).code ==
          0);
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

// No exit 70 on any input, outputs all or none, empty values are errors.
namespace {

// Runs `afsmc args` under a file-size limit of `blocks` (of the shell's ulimit -f: 512 bytes for dash), as a full
// disk: with SIGXFSZ ignored a write past it fails (EFBIG); without, the process is killed by the signal in the
// middle of writing, as by kill -9 (no handler runs). The exit code, -1 when killed.
int run_limited(const std::string& args, int blocks, bool ignore_signal) {
  return test::exit_code_of("ulimit -f " + std::to_string(blocks) + "; " + (ignore_signal ? "trap '' XFSZ; " : "") +
                            "exec " + afsmc_binary().string() + " " + args + " >/dev/null 2>/dev/null");
}

// A study whose whole report takes a fraction of a second: CTC (no proof chain), tiny budgets everywhere.
const char* const kCheapReportStudy =
    "[controller]\nkind = \"ctc\"\n[monte_carlo]\nruns = 2\n[properties]\ncases = 1\n[tuning]\nevaluations = 2\n"
    "latin_hypercube = 1\nsweep_points = 2\n[[scenarios]]\nname = \"constant\"\nduration = 0.5\n";

// Temporary siblings left next to `path` (path.tmp-*).
int temporaries_of(const fs::path& path) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(path.parent_path()))
    n += entry.path().filename().string().rfind(path.filename().string() + ".tmp-", 0) == 0 ? 1 : 0;
  return n;
}

// The two parts of a cheap check campaign (one case per property), written by the binary.
std::pair<fs::path, fs::path> check_parts(const std::string& tag) {
  const fs::path a = temp_dir() / (tag + "-1.json"), b = temp_dir() / (tag + "-2.json");
  REQUIRE(run("check --cases 1 --shard 1/2 --out " + a.string()).code == 0);
  REQUIRE(run("check --cases 1 --shard 2/2 --out " + b.string()).code == 0);
  return {a, b};
}

// `text` with its first occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("a JSON number outside the double range is bad input naming the file and the field, never exit 70",
          "[reliability][cli][campaign]") {
  // nlohmann's out_of_range.406 escaped as exit 70 from every JSON input.
  for (const char* number : {"1e999", "-1e400"}) {
    INFO(number);
    const Outcome top = run("gate --baseline " + temp_file("huge.json", std::string(number) + "\n").string(), 20);
    CHECK(top.code == 2);
    CHECK_THAT(top.err, Catch::Contains("huge.json") && Catch::Contains("outside the range of a double"));
    const Outcome metric =
        run("gate --baseline " + temp_file("metric.json", cat({R"({"format":"afsmc-baseline","format_version":1,)",
                                                               R"("study":"x","metrics":[{"name":"a","value":)", number,
                                                               R"(,"rel_tol":0,"abs_tol":0}]})"}))
                                     .string(),
            20);
    CHECK(metric.code == 2);
    CHECK_THAT(metric.err, Catch::Contains("metric.json:$.metrics[0].value"));
  }
  const auto [p1, p2] = check_parts("range");
  const std::string worst = "\"worst\": 0.0";
  REQUIRE(test::read_file(p1).find(worst) != std::string::npos);
  for (const char* number : {"1e999", "-1e400"}) {
    INFO(number);
    const fs::path bad =
        temp_file("range-bad.json", replaced(test::read_file(p1), worst, "\"worst\": " + std::string(number)));
    const std::string merged = (temp_dir() / "range-merged.json").string();
    for (const std::string& args :
         {"merge " + bad.string() + " " + p2.string() + " --out " + merged, "check --from " + bad.string(),
          "gate --from " + bad.string(), "prove --continue " + bad.string() + " --shard 1/2 --out " + merged,
          "report --continue " + bad.string() + " --shard 1/2 --out " + merged}) {
      INFO(args);
      const Outcome o = run(args, 20);
      CHECK(o.code == 2);
      CHECK_THAT(o.err, Catch::Contains("range-bad.json.units.property:") && Catch::Contains(".evidence.worst") &&
                            Catch::Contains("outside the range of a double"));
    }
  }
}

TEST_CASE("report --out and simulate --csv are all or none: a full disk or a killed writer leaves no partial output",
          "[reliability][cli]") {
  const fs::path config = temp_file("cheap-report.toml", kCheapReportStudy);
  const fs::path dir = temp_dir() / "report";
  fs::remove_all(dir);
  const std::string report = "report --quick --quiet --config " + config.string() + " --out " + dir.string();
  // One of the report's files is > 64 KiB: writes past 64 KiB fail (exit 4) or kill the process. Neither leaves a
  // folder (not one with a stability.md cut at 65 536 bytes, nor some of the files and an empty timings.md).
  CHECK(run_limited(report, 128, true) == 4);
  CHECK_FALSE(fs::exists(dir));
  CHECK(temporaries_of(dir) == 0);
  CHECK(run_limited(report, 128, false) == -1);
  CHECK_FALSE(fs::exists(dir));
  // A complete report is replaced only by another complete one: a full disk leaves it as it was.
  REQUIRE(run(report).code == 0);
  const std::string md = test::read_file(dir / "stability.md");
  const std::string appendix = test::read_file(dir / "stability-appendix.md");
  CHECK(std::max({md.size(), appendix.size(), fs::file_size(dir / "results.json")}) > 65536);
  fs::remove(dir / "results.json");
  CHECK(run_limited(report, 128, true) == 4);
  CHECK(test::read_file(dir / "stability.md") == md);
  CHECK(test::read_file(dir / "stability-appendix.md") == appendix);
  CHECK_FALSE(fs::exists(dir / "results.json"));
  REQUIRE(run(report).code == 0);
  CHECK(fs::exists(dir / "results.json"));
  CHECK(fs::exists(dir / "timings.md"));
  CHECK(temporaries_of(dir) <= 1);  // the killed run's sibling, nothing else
  // A folder that holds something else is not a report to replace: refused, left as it was.
  const fs::path other = temp_dir() / "not-a-report";
  fs::create_directories(other);
  std::ofstream(other / "notes.txt") << "mine";
  CHECK(run("report --quick --quiet --config " + config.string() + " --out " + other.string()).code == 4);
  CHECK(test::read_file(other / "notes.txt") == "mine");

  const fs::path csv = temp_dir() / "series.csv";
  fs::remove(csv);
  const std::string simulate = "simulate --scenario constant --csv " + csv.string();  // 5000 rows, ≈ 1 MB
  CHECK(run_limited(simulate, 128, true) == 4);
  CHECK_FALSE(fs::exists(csv));  // not a CSV cut at the limit (65 536 bytes)
  CHECK(run_limited(simulate, 128, false) == -1);
  CHECK_FALSE(fs::exists(csv));
  CHECK(temporaries_of(csv) <= 1);  // the killed run's temporary file
}

TEST_CASE("an empty option value is bad input naming the option, before any work", "[reliability][cli]") {
  // None is taken as absent (the gate without its regression check, whole campaigns instead of a round or a
  // shard, or everything computed and then exit 4). Every option of every subcommand:
  // tests/test_study_fuzz_configs.cpp.
  const std::string out = (temp_dir() / "empty-out").string();
  const std::vector<std::pair<std::string, std::string>> cases{
      {"gate --baseline ''", "--baseline"},
      {"gate --from ''", "--from"},
      {"gate --continue ''", "--continue"},
      {"gate --shard '' --out " + out, "--shard"},
      {"report --from '' --out " + out, "--from"},
      {"report --continue '' --shard 1/2 --out " + out, "--continue"},
      {"report --shard '' --out " + out, "--shard"},
      {"report --out ''", "--out"},
      {"prove --continue '' --shard 1/2 --out " + out, "--continue"},
      {"prove --from ''", "--from"},
      {"check --only ''", "--only"},
      {"check --from ''", "--from"},
      {"check --shard '' --out " + out, "--shard"},
      {"simulate --from ''", "--from"},
      {"simulate --scenario constant --monte-carlo 2 --shard '' --out " + out, "--shard"},
      {"sensitivity --only ''", "--only"},
      {"merge '' --out " + out, "parts"},
      {"merge a.json --out ''", "--out"},
      {"baseline --out ''", "--out"},
  };
  for (const auto& [args, option] : cases) {
    INFO(args);
    const Outcome o = run(args, 10);  // at once: a run that computes is cut at 10 s
    CHECK(o.code == 2);
    CHECK_THAT(o.err, Catch::Contains(option + ": empty value"));
  }
}

TEST_CASE("model --box validates --q and --qd, and check --shard validates --threads", "[reliability][cli]") {
  for (const char* args : {"model --box --q nan,0,0", "model --box --qd 1,2", "model --box --q ,,"}) {
    INFO(args);
    const Outcome o = run(args, 20);
    CHECK(o.code == 2);
    CHECK_THAT(o.err, Catch::Contains("--q"));
  }
  CHECK(run("model --box --samples 1 --q 0.5,0,0 --qd 0,0,1").code == 0);
  const std::string part = (temp_dir() / "threads-part.json").string();
  for (const char* threads : {"abc", "-5", "1_000", "1025"}) {
    INFO(threads);
    const Outcome o = run("check --cases 1 --shard 1/2 --out " + part + " --threads " + threads, 20);
    CHECK(o.code == 2);
    CHECK_THAT(o.err, Catch::Contains("--threads"));
  }
  CHECK(run("check --cases 1 --shard 1/2 --out " + part + " --threads 2", 20).code == 0);
}

TEST_CASE("merge refuses to overwrite one of its own inputs", "[reliability][cli][campaign]") {
  const auto [p1, p2] = check_parts("self");
  const std::string before = test::read_file(p1);
  for (const std::string& out :
       {p1.string(), (p1.parent_path() / "." / p1.filename()).string(), p2.parent_path().string() + "//self-2.json"}) {
    INFO(out);
    const Outcome o = run("merge " + p1.string() + " " + p2.string() + " --out " + out, 20);
    CHECK(o.code == 2);
    CHECK_THAT(o.err, Catch::Contains("--out"));
  }
  CHECK(test::read_file(p1) == before);
  CHECK(run("merge " + p1.string() + " " + p2.string() + " --out " + (temp_dir() / "self-m.json").string()).code == 0);
}

TEST_CASE("every JSON input is bounded (size, NUL bytes, nesting), and phi = nan is refused with sign switching too",
          "[reliability][cli][campaign]") {
  const auto [p1, p2] = check_parts("bound");
  const std::string merged = (temp_dir() / "bound-m.json").string();
  // 300 MB: refused by its size before it is read (not read, then merged because the rest is padding).
  const fs::path big = temp_dir() / "bound-big.json";
  fs::copy_file(p1, big, fs::copy_options::overwrite_existing);
  fs::resize_file(big, 300u << 20);  // sparse: no 300 MB written
  const Outcome size = run("merge " + big.string() + " " + p2.string() + " --out " + merged, 20);
  CHECK(size.code == 2);
  CHECK_THAT(size.err, Catch::Contains("larger than"));
  // A device: refused at its first NUL byte, not after reading up to the limit (7 s for 1 GiB of /dev/zero).
  const auto start = std::chrono::steady_clock::now();
  CHECK(run("merge /dev/zero " + p2.string() + " --out " + merged, 20).code == 2);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 1.5);
  // A unit nested 200 000 deep: bad input naming the nesting (not a crash in the merge's dump, exit 139).
  const std::string text = test::read_file(p1);
  const std::size_t at = text.find("\"worst\": 0.0");
  REQUIRE(at != std::string::npos);
  const fs::path deep = temp_file("bound-deep.json", cat({text.substr(0, at), "\"worst\": ", repeat("[", 200000),
                                                          repeat("]", 200000), text.substr(at + 12)}));
  const Outcome nested = run("merge " + deep.string() + " " + p2.string() + " --out " + merged, 20);
  CHECK(nested.code == 2);
  CHECK_THAT(nested.err, Catch::Contains("bound-deep.json.units.property:") && Catch::Contains("nested deeper"));
  const Outcome baseline = run("gate --baseline " + temp_file("deep-baseline.json", repeat("[", 100000)).string(), 20);
  CHECK(baseline.code == 2);
  CHECK_THAT(baseline.err, Catch::Contains("nested deeper"));

  const Outcome phi =
      run("config --config " +
          temp_file("phi-nan.toml", "[controller.switching]\nkind = \"sign\"\nphi = [nan, nan, nan]\n").string());
  CHECK(phi.code == 2);
  CHECK_THAT(phi.err, Catch::Contains("controller.switching.phi[0]") && Catch::Contains("finite"));
}

TEST_CASE("a part carries a digest of its content: a part changed after it was written is refused at merge",
          "[reliability][cli][campaign]") {
  const auto [p1, p2] = check_parts("digest");
  const std::string text = test::read_file(p1);
  CHECK(text.find("\"content_fnv1a64\": \"") != std::string::npos);
  // A value changed, the file still well-formed JSON of the right fields: the digest refuses it (no exit 0).
  const fs::path damaged = temp_file("digest-damaged.json", replaced(text, "\"worst\": 0.0", "\"worst\": 0.5"));
  const std::string merged = (temp_dir() / "digest-m.json").string();
  const Outcome o = run("merge " + damaged.string() + " " + p2.string() + " --out " + merged, 20);
  CHECK(o.code == 2);
  CHECK_THAT(o.err, Catch::Contains("digest-damaged.json.content_fnv1a64") && Catch::Contains("damaged"));
  CHECK_FALSE(fs::exists(merged));
  // Reformatted (another indentation) but the same content: the same digest, merged as before.
  const fs::path reformatted = temp_file("digest-reformatted.json", nlohmann::json::parse(text).dump(4));
  CHECK(run("merge " + reformatted.string() + " " + p2.string() + " --out " + merged, 20).code == 0);
  CHECK(run("check --from " + merged, 20).code <= 1);
}
