// Fuzzing the configuration path with rapidcheck: each case takes a shipped configuration (configs/*.toml)
// and applies a few generated mutations (deleted, duplicated or swapped lines; extreme numbers; values of
// the wrong type or vector length; unknown keys; truncation; random bytes; deep or long keys and values),
// then runs what `afsmc config` and `afsmc simulate` run: load + validate, the canonical print and its
// round trip, and a short simulation of the first scenario. The property: the outcome is a documented exit
// code (0 ok, 1 run not ok, 2 bad input, 3 model cannot be evaluated) and never an exception escaping, a
// crash, or "ok" with a non-finite number; a bad-input message is printable and bounded.
//
// The short simulation is cut to at most 20 samples, rk4_substeps <= 64 and max_steps <= 20000 so that a
// case costs milliseconds. The fast test runs 300 cases from a fixed seed; the [long] campaign
// AFSMC_FUZZ_CASES (default 5000) from the RC_PARAMS seed, and prints the exit-code histogram.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "simulation/metrics.hpp"
#include "simulation/run_exit_code.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"

using namespace afsmc;

namespace {

const std::vector<std::string>& shipped() {
  static const std::vector<std::string> texts = [] {
    std::vector<std::string> out;
    for (const char* name : {"default", "paper-printed", "smc", "ctc", "workspace", "disturbed"}) {
      std::ifstream in(std::string(AFSMC_SOURCE_DIR) + "/configs/" + name + ".toml", std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      out.push_back(ss.str());
    }
    return out;
  }();
  return texts;
}

enum Kind {
  kDeleteLine,
  kDuplicateLine,
  kSwapLines,
  kExtremeNumber,
  kWrongType,
  kVectorLength,
  kUnknownKey,
  kTruncate,
  kRandomBytes,
  kDeepKey,
  kLongValue,
  kKinds
};
const char* kKindNames[] = {"delete line",  "duplicate line", "swap lines",  "extreme number",
                            "wrong type",   "vector length",  "unknown key", "truncate",
                            "random bytes", "deep key",       "long value"};

struct Mutation {
  int kind = 0;
  std::uint32_t where = 0;
  std::uint32_t pick = 0;
};

const std::vector<std::string> kExtremes{"1e308",
                                         "-1e308",
                                         "1.7976931348623157e308",
                                         "1e-320",
                                         "4.9e-324",
                                         "0",
                                         "-0.0",
                                         "nan",
                                         "inf",
                                         "-inf",
                                         "+inf",
                                         "9223372036854775807",
                                         "-9223372036854775808",
                                         "99999999999999999999",
                                         "1e19",
                                         "1e-19",
                                         "2147483648",
                                         "-1",
                                         "0.5",
                                         "1e6",
                                         "1e-9",
                                         "1e300",
                                         "-1e-300",
                                         "0x7fffffff",
                                         "1_000_000"};
const std::vector<std::string> kWrongTypes{"\"text\"",   "true",    "[1, 2]",    "{ a = 1 }", "1979-05-27T07:32:00Z",
                                           "[]",         "[[1.0]]", "'literal'", "\"\"",      "07:32:00",
                                           "[\"S\", 1]", "{}"};

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}
std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// Lines that assign a value: "key = value".
std::vector<std::size_t> assignments(const std::vector<std::string>& lines) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].find('=') != std::string::npos && lines[i].find('#') != 0) out.push_back(i);
  return out;
}

std::string mutate(std::string text, const Mutation& m) {
  std::vector<std::string> lines = split_lines(text);
  if (lines.empty()) lines.push_back("");
  const std::size_t n = lines.size();
  const std::vector<std::size_t> assign = assignments(lines);
  const std::size_t a = assign.empty() ? 0 : assign[m.where % assign.size()];
  switch (m.kind) {
    case kDeleteLine: lines.erase(lines.begin() + static_cast<long>(m.where % n)); break;
    case kDuplicateLine: lines.insert(lines.begin() + static_cast<long>(m.where % n), lines[m.where % n]); break;
    case kSwapLines: std::swap(lines[m.where % n], lines[m.pick % n]); break;
    case kExtremeNumber: {
      // The first number of an assignment (a scalar or a vector element) becomes an extreme.
      std::string& l = lines[a];
      const std::size_t eq = l.find('=');
      if (eq == std::string::npos) break;
      const std::size_t b = l.find_first_of("-0123456789", eq);
      if (b == std::string::npos) break;
      const std::size_t e = l.find_first_not_of("-+.0123456789eE_", b);
      l = l.substr(0, b) + kExtremes[m.pick % kExtremes.size()] + (e == std::string::npos ? "" : l.substr(e));
      break;
    }
    case kWrongType: {
      std::string& l = lines[a];
      const std::size_t eq = l.find('=');
      if (eq != std::string::npos) l = l.substr(0, eq + 1) + " " + kWrongTypes[m.pick % kWrongTypes.size()];
      break;
    }
    case kVectorLength: {
      std::string& l = lines[a];
      const std::size_t close = l.find(']');
      if (close == std::string::npos || l.find('[') == std::string::npos) break;
      if (m.pick % 2) {
        l.insert(close, ", 1.0");
      } else {
        const std::size_t comma = l.rfind(',', close);
        if (comma != std::string::npos) l.erase(comma, close - comma);
      }
      break;
    }
    case kUnknownKey:
      lines.insert(lines.begin() + static_cast<long>(m.where % n), "zz_unknown_" + std::to_string(m.pick % 7) + " = 1");
      break;
    case kTruncate: return text.substr(0, m.where % (text.size() + 1));
    case kRandomBytes: {
      std::string bytes;
      for (int k = 0; k < 1 + static_cast<int>(m.pick % 4); ++k) bytes += static_cast<char>((m.pick >> (8 * k)) & 0xff);
      text.insert(m.where % (text.size() + 1), bytes);
      return text;
    }
    case kDeepKey: {
      std::string key = "a";
      for (std::uint32_t k = 0; k < m.pick % 40000; ++k) key += ".a";
      lines.insert(lines.begin() + static_cast<long>(m.where % n), m.pick % 2 ? "[" + key + "]" : key + " = 1");
      break;
    }
    case kLongValue: {
      std::string& l = lines[a];
      const std::size_t eq = l.find('=');
      const std::string v = m.pick % 2 ? "\"" + std::string(100000, 'x') + "\"" : "\"a\\u0000\\u001b[2J\\u0007b\"";
      if (eq != std::string::npos) l = l.substr(0, eq + 1) + " " + v;
      break;
    }
    default: break;
  }
  return join(lines);
}

bool printable(const std::string& s) {
  for (const char c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  return true;
}

bool finite_series(const sim::SimulationResult& r) {
  for (const sim::Sample& s : r.series)
    if (!s.q.allFinite() || !s.qd.allFinite() || !s.tau.allFinite() || !s.e.allFinite() || !std::isfinite(s.V))
      return false;
  return true;
}

// What `afsmc config` + `afsmc simulate` would exit with on `text`; RC_FAIL on a broken contract.
int outcome(const std::string& text) {
  study::Study s;
  try {
    s = study::parse_study(text, "fuzz.toml");
  } catch (const InputError& e) {
    const std::string what = e.what();
    RC_ASSERT(printable(what));
    RC_ASSERT(what.size() < 3000);
    return kExitBadInput;
  }
  // `afsmc config --print`: the canonical form reads back to the same study.
  RC_ASSERT(study::parse_study(study::to_toml(s), "printed.toml") == s);

  sim::Scenario sc = s.scenarios.front();
  sc.duration = std::min(sc.duration, 20.0 * s.integrator.sample_time);
  sim::IntegratorConfig ic = s.integrator;
  ic.rk4_substeps = std::min(ic.rk4_substeps, 64);
  ic.max_steps = std::min(ic.max_steps, 20000L);
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  sim::SimulationResult r;
  try {
    r = sim::run_scenario(plant, s.controller, sc, ic);
  } catch (const InputError& e) {
    RC_ASSERT(printable(std::string(e.what())));
    return kExitBadInput;
  }
  const sim::Metrics m = sim::compute_metrics_or_fail(r, sim::boundary_layer(s.controller));
  if (r.ok()) {
    RC_ASSERT(m.complete);
    RC_ASSERT(finite_series(r));
  }
  return sim::exit_code(r.status);
}

struct Campaign {
  std::map<int, long> by_code;
  std::map<std::string, long> by_kind;
  long cases = 0;
  std::string histogram() const {
    std::ostringstream os;
    os << cases << " cases; exit codes:";
    for (const auto& [code, n] : by_code) os << " " << code << ": " << n;
    os << "; mutations:";
    for (const auto& [kind, n] : by_kind) os << " " << kind << " " << n << ",";
    return os.str();
  }
};

// Runs `cases` cases from `seed` and returns rapidcheck's verdict message ("" when the property held).
std::string run_campaign(int cases, std::uint64_t seed, Campaign& c) {
  using namespace rc::detail;
  TestParams params = configuration().testParams;
  params.maxSuccess = cases;
  params.seed = seed;
  TestMetadata meta;
  meta.id = "fuzz.configs";
  meta.description = "mutated shipped configurations keep the exit-code contract";
  const auto property = [&c] {
    const std::size_t config = *rc::gen::inRange<std::size_t>(0, shipped().size());
    const int count = *rc::gen::inRange(1, 5);
    std::string text = shipped()[config];
    std::string what;
    for (int k = 0; k < count; ++k) {
      Mutation m;
      // At full size: rapidcheck scales inRange with the case's size, which would favour the first kinds.
      m.kind = *rc::gen::resize(100, rc::gen::inRange(0, static_cast<int>(kKinds)));
      m.where = *rc::gen::arbitrary<std::uint32_t>();
      m.pick = *rc::gen::arbitrary<std::uint32_t>();
      text = mutate(text, m);
      what += std::string(k ? ", " : "") + kKindNames[m.kind];
      ++c.by_kind[kKindNames[m.kind]];
    }
    RC_LOG() << "config " << config << ", mutations: " << what << "\n" << text.substr(0, 2000) << "\n";
    // A crash leaves no rapidcheck report: AFSMC_FUZZ_TRACE=file keeps the case being run in that file.
    if (const char* trace = std::getenv("AFSMC_FUZZ_TRACE")) std::ofstream(trace, std::ios::binary) << text;
    const int code = outcome(text);
    ++c.by_code[code];
    ++c.cases;
  };
  const auto result = checkProperty(toProperty(property), meta, params);
  if (result.template is<SuccessResult>()) return "";
  std::ostringstream ss;
  printResultMessage(result, ss);
  return ss.str();
}

std::uint64_t seed_or(std::uint64_t fixed) {
  // RC_PARAMS="seed=..." replays a campaign; without it the fast test is deterministic.
  return std::getenv("RC_PARAMS") ? rc::detail::configuration().testParams.seed : fixed;
}

}  // namespace

TEST_CASE("fuzz: mutated shipped configurations keep the exit-code contract", "[fuzz][reliability]") {
  Campaign c;
  const std::string failure = run_campaign(300, seed_or(20261216), c);
  INFO(failure);
  CHECK(failure.empty());
  INFO(c.histogram());
  // The campaign reaches past the parser: some cases are refused, some simulate to the end.
  CHECK(c.by_code[kExitBadInput] > 0);
  CHECK(c.by_code[kExitOk] > 0);
}

TEST_CASE("fuzz campaign: many more mutated configurations (AFSMC_FUZZ_CASES)", "[fuzz][long]") {
  const char* env = std::getenv("AFSMC_FUZZ_CASES");
  const int cases = env ? std::atoi(env) : 5000;
  REQUIRE(cases > 0);
  Campaign c;
  const std::uint64_t seed = seed_or(1);
  const std::string failure = run_campaign(cases, seed, c);
  std::cout << "fuzz campaign (seed " << seed << "): " << c.histogram() << std::endl;
  INFO(failure);
  CHECK(failure.empty());
}
