// Fuzzing the inputs with rapidcheck. The configuration path: each case takes a shipped configuration
// (configs/*.toml) and applies a few generated mutations (deleted, duplicated or swapped lines; extreme numbers;
// values of the wrong type or vector length; unknown keys; truncation; random bytes; deep or long keys and values),
// then runs what `afsmc config` and `afsmc simulate` run: load + validate, the canonical print and its round trip,
// and a short simulation of the first scenario. The property: the outcome is a documented exit code (0 ok, 1 run
// not ok, 2 bad input, 3 model cannot be evaluated) and never an exception escaping, a crash, or "ok" with a
// non-finite number; a bad-input message is printable and bounded.
//
// The JSON inputs: a baseline and the parts of a check and a Monte Carlo campaign, mutated as text
// (numbers outside the double range, truncation, random bytes, deep nesting, padding, lines) and as values (a
// field of another type, removed, an extreme number; the part's digest recomputed or not, so that changed content
// reaches the field readers), then read as `afsmc gate --baseline`, `afsmc merge` and `--from` read them: exit 0,
// 2 (naming the file) or 4, never another exception. And every option of every subcommand given an empty value:
// exit 2 naming the option, at once.
//
// The short simulation is cut to at most 20 samples, rk4_substeps <= 64 and max_steps <= 20000 so that a
// case costs milliseconds. The fast test runs 300 cases from a fixed seed; the [long] campaign
// AFSMC_FUZZ_CASES (default 5000) from the RC_PARAMS seed, and prints the exit-code histogram.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign/campaign.hpp"
#include "campaign/campaign_part.hpp"
#include "campaign/collect.hpp"
#include "common/errors.hpp"
#include "common/json_input.hpp"
#include "gate/baseline.hpp"
#include "properties/properties.hpp"
#include "simulation/metrics.hpp"
#include "simulation/run_exit_code.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"
#include "test_helpers.hpp"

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

// Runs `cases` cases of `property` from `seed` and returns rapidcheck's verdict message ("" when it held).
template <class Property>
std::string check_cases(const Property& property, int cases, std::uint64_t seed, const std::string& id,
                        const std::string& description) {
  using namespace rc::detail;
  TestParams params = configuration().testParams;
  params.maxSuccess = cases;
  params.seed = seed;
  TestMetadata meta;
  meta.id = id;
  meta.description = description;
  const auto result = checkProperty(toProperty(property), meta, params);
  if (result.template is<SuccessResult>()) return "";
  std::ostringstream ss;
  printResultMessage(result, ss);
  return ss.str();
}

// The campaign of the shipped configurations: `cases` cases from `seed`, counted in `c`.
std::string run_campaign(int cases, std::uint64_t seed, Campaign& c) {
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
  return check_cases(property, cases, seed, "fuzz.configs",
                     "mutated shipped configurations keep the exit-code contract");
}

std::uint64_t seed_or(std::uint64_t fixed) {
  // RC_PARAMS="seed=..." replays a campaign; without it the fast test is deterministic.
  return std::getenv("RC_PARAMS") ? rc::detail::configuration().testParams.seed : fixed;
}

using CampaignRun = std::string (*)(int cases, std::uint64_t seed, Campaign& c);

// 300 cases from `seed`: the property holds, and the campaign reaches past the readers (some cases are
// refused, some end ok).
void check_quick_campaign(CampaignRun run, std::uint64_t seed) {
  Campaign c;
  const std::string failure = run(300, seed_or(seed), c);
  INFO(failure);
  CHECK(failure.empty());
  INFO(c.histogram());
  CHECK(c.by_code[kExitBadInput] > 0);
  CHECK(c.by_code[kExitOk] > 0);
}

// AFSMC_FUZZ_CASES cases (default 5000) from seed 1: the property holds; the histogram is printed.
void check_long_campaign(CampaignRun run, const std::string& name) {
  const char* env = std::getenv("AFSMC_FUZZ_CASES");
  const int cases = env ? std::atoi(env) : 5000;
  REQUIRE(cases > 0);
  Campaign c;
  const std::uint64_t seed = seed_or(1);
  const std::string failure = run(cases, seed, c);
  std::cout << name << " (seed " << seed << "): " << c.histogram() << std::endl;
  INFO(failure);
  CHECK(failure.empty());
}

}  // namespace

TEST_CASE("fuzz: mutated shipped configurations keep the exit-code contract", "[fuzz][reliability]") {
  // Past the parser: some cases are refused, some simulate to the end.
  check_quick_campaign(run_campaign, 20261216);
}

TEST_CASE("fuzz campaign: many more mutated configurations (AFSMC_FUZZ_CASES)", "[fuzz][long]") {
  check_long_campaign(run_campaign, "fuzz campaign");
}

// --- JSON inputs: baselines and campaign parts ---
namespace {

// The texts mutated: a baseline, and shard 1/2 of a check and of a Monte Carlo campaign with their 2/2 siblings.
struct JsonFixtures {
  std::string baseline;
  std::vector<std::string> parts;                // check 1/2, monte-carlo 1/2
  std::vector<campaign::CampaignPart> siblings;  // check 2/2, monte-carlo 2/2
};

const JsonFixtures& json_fixtures() {
  static const JsonFixtures f = [] {
    JsonFixtures out;
    gate::Baseline b{"default", "0123456789abcdef", {}};
    b.metrics.push_back({"scenario.constant.joint1.iae", 0.25, 0.1, 1e-6, "controller=afsmc"});
    b.metrics.push_back({"scenario.constant.joint2.settling_time", std::nan(""), 0.1, 0.01, ""});
    b.metrics.push_back({"monte_carlo.runs_failed", 0.0, 0.0, 0.0, "controller=afsmc;monte_carlo.runs=2"});
    out.baseline = gate::baseline_to_json(b);
    campaign::CollectOptions o;
    o.certificates = false;
    o.tuning = false;
    o.record_git_commit = false;
    o.config_source = "fuzz";
    study::Study check = study::default_study();
    check.properties.cases = 1;
    study::Study mc = study::default_study();
    mc.monte_carlo.runs = 3;
    for (auto& sc : mc.scenarios) sc.duration = 0.2;
    for (const auto& [command, s] : {std::pair<std::string, study::Study>{"check", check}, {"monte-carlo", mc}}) {
      const campaign::CampaignHeader h = campaign::campaign_header(command, s, o, {});
      for (int k = 1; k <= 2; ++k) {
        const campaign::CampaignPart p{h, ShardSpec{k, 2},
                                       campaign::run_campaign_shard(s, o, ShardSpec{k, 2}, command)};
        if (k == 1) out.parts.push_back(campaign::part_json(p).dump(1) + "\n");
        else out.siblings.push_back(p);
      }
    }
    return out;
  }();
  return f;
}

enum JsonKind {
  kJsonNumber,
  kJsonTruncate,
  kJsonRandomBytes,
  kJsonDeep,
  kJsonPadding,
  kJsonLine,
  kJsonRetype,
  kJsonErase,
  kJsonExtremeValue,
  kJsonKinds
};
const char* kJsonKindNames[] = {"number token", "truncate",   "random bytes", "deep nesting", "padding",
                                "line",         "other type", "erase field",  "extreme value"};
const std::vector<std::string> kJsonNumbers{"1e999",
                                            "-1e400",
                                            "1e308",
                                            "-1.7976931348623157e308",
                                            "4.9e-324",
                                            "1e-400",
                                            "-0",
                                            "0",
                                            "-1",
                                            "99999999999999999999",
                                            "-9223372036854775809",
                                            "18446744073709551615",
                                            "2147483648",
                                            "0.5",
                                            "1e6"};

// Positions of the number tokens of a JSON text (outside strings).
std::vector<std::pair<std::size_t, std::size_t>> number_tokens(const std::string& t) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  bool in_string = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      std::size_t e = i;
      while (e < t.size() && std::string("-+.eE0123456789").find(t[e]) != std::string::npos) ++e;
      out.emplace_back(i, e - i);
      i = e - 1;
    }
  }
  return out;
}

// A value of a JSON document, by one of its leaves (json_pointer of flatten()).
nlohmann::json::json_pointer json_leaf(const nlohmann::json& j, std::uint32_t pick) {
  const nlohmann::json flat = j.flatten();
  if (flat.empty() || !flat.is_object()) return nlohmann::json::json_pointer();
  auto it = flat.begin();
  std::advance(it, static_cast<long>(pick % flat.size()));
  return nlohmann::json::json_pointer(it.key());
}

std::string mutate_json(const std::string& text, int kind, std::uint32_t where, std::uint32_t pick) {
  switch (kind) {
    case kJsonNumber:
    case kJsonDeep: {
      const auto tokens = number_tokens(text);
      if (tokens.empty()) return text;
      const auto [at, n] = tokens[where % tokens.size()];
      const int depth = std::array{2, 63, 64, 65, 1000, 100000}[pick % 6];
      const std::string value = kind == kJsonNumber ? kJsonNumbers[pick % kJsonNumbers.size()]
                                                    : test::repeat("[", depth) + "0" + test::repeat("]", depth);
      return text.substr(0, at) + value + text.substr(at + n);
    }
    case kJsonTruncate: return text.substr(0, where % (text.size() + 1));
    case kJsonRandomBytes: {
      std::string t = text;
      for (int k = 0; k < 1 + static_cast<int>(pick % 4); ++k)
        t.insert(t.begin() + static_cast<long>((where + 7u * k) % (t.size() + 1)), static_cast<char>(pick >> (8 * k)));
      return t;
    }
    case kJsonPadding: {
      std::string t = text;
      t.insert(where % (t.size() + 1), std::string(pick % 5000, pick % 2 ? ' ' : '\n'));
      return t;
    }
    case kJsonLine: {
      std::vector<std::string> lines = split_lines(text);
      if (lines.empty()) return text;
      const std::size_t a = where % lines.size(), b = pick % lines.size();
      if (pick % 3 == 0) lines.erase(lines.begin() + static_cast<long>(a));
      else if (pick % 3 == 1) lines.insert(lines.begin() + static_cast<long>(a), lines[b]);
      else std::swap(lines[a], lines[b]);
      return join(lines);
    }
    default: break;
  }
  // As values: the text must be JSON for these.
  nlohmann::json j;
  try {
    j = parse_json_text(text, "");
  } catch (const InputError&) {
    return text;
  }
  const nlohmann::json::json_pointer p = json_leaf(j, where);
  if (p.empty()) return text;
  if (kind == kJsonErase) {
    nlohmann::json& parent = j.at(p.parent_pointer());
    if (parent.is_array()) parent.erase(static_cast<std::size_t>(std::stoul(p.back())));
    else parent.erase(p.back());
  } else if (kind == kJsonRetype) {
    static const std::vector<nlohmann::json> others{nullptr,
                                                    true,
                                                    "text",
                                                    "",
                                                    1,
                                                    -1,
                                                    2.5,
                                                    nlohmann::json::array(),
                                                    nlohmann::json::object(),
                                                    {1, 2, 3},
                                                    std::string(100000, 'x')};
    j[p] = others[pick % others.size()];
  } else {
    static const std::vector<nlohmann::json> extremes{1e308,
                                                      -1e308,
                                                      4.9e-324,
                                                      0,
                                                      -1,
                                                      std::numeric_limits<std::int64_t>::min(),
                                                      std::numeric_limits<std::uint64_t>::max(),
                                                      2147483648LL,
                                                      100000,
                                                      4097};
    j[p] = extremes[pick % extremes.size()];
  }
  return j.dump(1);
}

// With the content's own digest: what a part changed and "re-sealed" would carry, so that the change reaches the
// readers of the fields instead of the digest check.
std::string resealed(const std::string& text) {
  try {
    nlohmann::json j = parse_json_text(text, "");
    if (!j.is_object()) return text;
    j["content_fnv1a64"] = campaign::part_digest(j);
    return j.dump(1);
  } catch (const InputError&) {
    return text;
  }
}

// What `afsmc gate --baseline`, or `afsmc merge` of the part with its sibling and then `--from` of the merge,
// exits with on `text`; any exception other than InputError and IoError escapes (and fails the property).
int json_outcome(std::size_t fixture, const std::string& text) {
  const std::string name = fixture == 0 ? "fuzz-baseline.json" : "fuzz-part.json";
  try {
    if (fixture == 0) {
      gate::parse_baseline(text, name);
      return kExitOk;
    }
    const std::filesystem::path path = test::temp_file("test_fuzz_json", name, text);
    const campaign::CampaignPart part = campaign::read_part(path.string());
    const campaign::CampaignPart merged =
        campaign::merge_parts({{path.string(), part}, {"sibling.json", json_fixtures().siblings[fixture - 1]}});
    if (merged.pending > 0) return kExitNextRound;
    // As --from reads the merge: through its file, then every unit decoded.
    const std::filesystem::path merged_path =
        test::temp_file("test_fuzz_json", "fuzz-merged.json", part_json(merged).dump(1));
    const campaign::CampaignPart m = campaign::read_merged_part(merged_path.string(), merged.header.command);
    const study::Study s = campaign::campaign_study(m.header);
    if (m.header.command == "check") {
      for (const properties::Property& p : properties::make_suite(properties::suite_config(s)))
        campaign::property_unit_of(s, p, m.units);
    } else {
      for (int i = 0; i < s.monte_carlo.runs; ++i) {
        const std::string key = campaign::monte_carlo_unit_key(i);
        if (!m.units.data.count(key)) throw InputError(key, "missing");
        campaign::monte_carlo_run_from_json(m.units.data.at(key), key);
      }
    }
    return kExitOk;
  } catch (const InputError& e) {
    const std::string what = e.what();
    RC_ASSERT(what.size() < 300000);
    // Named: the file, or the merge (which names the files in its reason).
    RC_ASSERT(what.find(name) != std::string::npos || what.find("merge") == 0 || what.find("units.") == 0 ||
              what.find("monte_carlo:") == 0 || what.find("property:") == 0 || what.find("--from") == 0);
    return kExitBadInput;
  } catch (const IoError&) {
    return kExitIoError;
  }
}

std::string run_json_campaign(int cases, std::uint64_t seed, Campaign& c) {
  const auto property = [&c] {
    const std::size_t fixture = *rc::gen::inRange<std::size_t>(0, 3);
    std::string text = fixture == 0 ? json_fixtures().baseline : json_fixtures().parts[fixture - 1];
    const int count = *rc::gen::inRange(1, 4);
    std::string what;
    for (int k = 0; k < count; ++k) {
      const int kind = *rc::gen::resize(100, rc::gen::inRange(0, static_cast<int>(kJsonKinds)));
      text = mutate_json(text, kind, *rc::gen::arbitrary<std::uint32_t>(), *rc::gen::arbitrary<std::uint32_t>());
      what += std::string(k ? ", " : "") + kJsonKindNames[kind];
      ++c.by_kind[kJsonKindNames[kind]];
    }
    if (fixture > 0 && *rc::gen::inRange(0, 3) > 0) text = resealed(text);  // mostly past the digest
    RC_LOG() << "fixture " << fixture << ", mutations: " << what << "\n" << text.substr(0, 2000) << "\n";
    const int code = json_outcome(fixture, text);
    ++c.by_code[code];
    ++c.cases;
  };
  return check_cases(property, cases, seed, "fuzz.json",
                     "mutated baselines and campaign parts keep the exit-code contract");
}

// `afsmc args`: the exit code and stderr (cut at 10 s: an option taken as absent starts computing).
std::pair<int, std::string> run_afsmc(const std::string& args) {
  const std::filesystem::path err = test::temp_dir("test_fuzz_json") / "stderr.txt";
  const std::string cmd =
      "timeout 10 " + test::afsmc_binary().string() + " " + args + " </dev/null >/dev/null 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::read_file(err)};
}

}  // namespace

TEST_CASE("fuzz: mutated baselines and campaign parts keep the exit-code contract", "[fuzz][reliability]") {
  // Past the readers too: some merges complete, some are refused.
  check_quick_campaign(run_json_campaign, 20261223);
}

TEST_CASE("fuzz campaign: many more mutated baselines and parts (AFSMC_FUZZ_CASES)", "[fuzz][long]") {
  check_long_campaign(run_json_campaign, "fuzz campaign of the JSON inputs");
}

TEST_CASE("fuzz: every option of every subcommand refuses an empty value, naming it, before any work",
          "[fuzz][reliability][cli]") {
  // The options as `--help` lists them, so that an option added later is covered too: "  --name TYPE ..." under
  // Options, "  name TYPE ..." under Positionals; flags have no TYPE. A REQUIRED one is given a value when another
  // is tested.
  const auto help = [](const std::string& sub) {
    const std::filesystem::path out = test::temp_dir("test_fuzz_json") / "help.txt";
    std::system((test::afsmc_binary().string() + " " + sub + " --help >" + out.string() + " 2>&1").c_str());
    return test::read_file(out);
  };
  std::vector<std::string> subcommands;
  {
    std::istringstream in(help(""));
    bool listed = false;
    for (std::string line; std::getline(in, line);) {
      if (line == "Subcommands:") listed = true;
      else if (listed && line.size() > 2 && line[2] != ' ')
        subcommands.push_back(line.substr(2, line.find(' ', 2) - 2));
    }
  }
  REQUIRE(subcommands.size() >= 14);
  const std::regex option_line(R"(^  (?:-\w,)?(--[\w-]+|[\w-]+) [A-Z]+(?:[:\s].*)?$)");
  int tested = 0;
  for (const std::string& sub : subcommands) {
    struct Option {
      std::string name;
      bool required;
    };
    std::vector<Option> options;
    std::istringstream in(help(sub));
    for (std::string line; std::getline(in, line);) {
      std::smatch m;
      if (std::regex_match(line, m, option_line))
        options.push_back({m[1].str(), line.find(" REQUIRED") != std::string::npos});
    }
    for (const Option& o : options) {
      std::string args = sub + " " + (o.name[0] == '-' ? o.name + " ''" : "''");
      for (const Option& r : options)
        if (r.required && r.name != o.name)
          args += " " + (r.name[0] == '-' ? r.name + " " : std::string()) + "/nonexistent-afsmc/x.json";
      INFO(args);
      const auto [code, err] = run_afsmc(args);
      CHECK(code == 2);
      CHECK_THAT(err, Catch::Contains(o.name));
      ++tested;
    }
  }
  CHECK(tested >= 60);
}
