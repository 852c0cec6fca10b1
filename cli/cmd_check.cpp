// afsmc check: the property-based suite (properties/) against a study configuration: a summary table
// (property, cases, verdict), and for every property that does not hold its shrunk counterexample and
// the exact command that replays it. Exit 0 if all PASS, 1 if any FAIL or INCONCLUSIVE, 2 on bad input.
// Output is deterministic for configuration + seed (no timings in it). `--shard K/N --out part.json` runs
// every N-th property (campaign/campaign.hpp), `afsmc merge` joins the parts, `--from merged.json` prints
// what the unsharded run prints, byte for byte.

#include <cstdio>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign/campaign_part.hpp"
#include "campaign/collect.hpp"
#include "cli/campaign_steps.hpp"
#include "cli/command.hpp"
#include "cli/common_options.hpp"
#include "cli/load_study.hpp"
#include "cli/parse_vector.hpp"
#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "common/file_io.hpp"
#include "common/progress.hpp"
#include "common/shard.hpp"
#include "properties/properties.hpp"
#include "study/load.hpp"

namespace afsmc::cli {
namespace {

struct CheckOptions {
  std::string config;
  std::optional<std::string> cases;  // strings, parsed strictly (parse_vector.hpp): CLI11 clamps and takes ""
  std::optional<std::string> seed;   // for the default
  std::vector<std::string> only;
  std::optional<std::string> threads;
  bool json = false;
  std::string shard;  // "K/N": run this shard's properties and write its part to `out`
  std::string out;
  std::string from;    // a merged check campaign (afsmc merge) to print instead of running
  bool quiet = false;  // no progress on stderr
};

// A word the shell passes through unchanged, quoted when it has to be.
std::string shell_word(const std::string& w) {
  if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=:+,") ==
                        std::string::npos) {
    return w;
  }
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string replay_command(const CheckOptions& o, int cases, std::uint64_t seed, const std::string& id) {
  std::string cmd = "afsmc check";
  if (!o.config.empty()) cmd += " --config " + shell_word(o.config);
  cmd += " --seed " + std::to_string(seed) + " --cases " + std::to_string(cases) + " --only " + id;
  return cmd;
}

std::string cases_column(const properties::PropertyRun& r) {
  std::string c = std::to_string(r.passed) + "/" + std::to_string(r.cases);
  if (r.not_applicable) c += " (" + std::to_string(r.not_applicable) + " n/a)";
  return c;
}

// What the passing cases covered, per property (its RC_CLASSIFY classes; a case may count in several).
void print_classes(const properties::SuiteRun& run) {
  bool header = false;
  for (const auto& r : run.runs) {
    if (r.classes.empty()) continue;
    if (!header) std::cout << "\ncases by class (passing cases):\n";
    header = true;
    std::cout << "  " << r.id << ":";
    const char* sep = " ";
    for (const auto& [name, count] : r.classes) {
      std::cout << sep << name << " " << count;
      sep = ", ";
    }
    std::cout << "\n";
  }
}

void print_text(const study::Study& s, const CheckOptions& o, int cases, std::uint64_t seed,
                const properties::SuiteRun& run) {
  std::cout << "afsmc check: study \"" << s.name << "\" from "
            << (o.config.empty() ? std::string("the built-in default") : o.config) << "; " << cases
            << " cases per property, seed " << seed << "\n";
  std::cout << "  plant " << model::to_string(s.plant.variant) << ", controller "
            << control::to_string(s.controller.kind) << ", law " << control::to_string(s.controller.law)
            << ", switching " << control::to_string(s.controller.switching.kind) << ", nominal "
            << model::to_string(s.controller.nominal_variant) << "\n\n";
  std::cout << std::left << std::setw(30) << "property" << std::setw(24) << "cases (passed/asked)"
            << "verdict\n";
  int n_pass = 0, n_fail = 0, n_inc = 0;
  bool any_claim = false;
  for (std::size_t k = 0; k < run.runs.size(); ++k) {
    const auto& r = run.runs[k];
    const bool claim = !run.properties[k].gating;
    any_claim = any_claim || claim;
    std::cout << std::left << std::setw(30) << r.id << std::setw(24) << cases_column(r) << to_string(r.verdict)
              << (claim ? " (claim *)" : "") << "\n";
    (r.verdict == Verdict::Pass ? n_pass : r.verdict == Verdict::Fail ? n_fail : n_inc)++;
  }
  std::cout << "\n"
            << run.runs.size() << " properties: " << n_pass << " PASS, " << n_fail << " FAIL, " << n_inc
            << " INCONCLUSIVE\n";
  if (any_claim)
    std::cout << "(claim *): a performance claim of the paper (Section 5), reported but not part of the verdict\n";
  print_classes(run);
  for (std::size_t k = 0; k < run.runs.size(); ++k) {
    const auto& r = run.runs[k];
    if (r.verdict == Verdict::Pass) continue;
    const auto& p = run.properties[k];
    std::cout << "\n" << to_string(r.verdict) << " " << r.id << " [" << p.equation << "]: " << p.claim << "\n";
    if (r.verdict == Verdict::Fail && !r.first_failure.detail.empty()) {
      std::cout << "  first found (case " << (r.passed + 1) << "): " << r.first_failure.detail << "\n";
    }
    if (!r.worst.detail.empty())
      std::cout << "  " << (r.verdict == Verdict::Fail ? "shrunk: " : "worst: ") << r.worst.detail << "\n";
    if (!r.message.empty() && r.message != r.worst.detail) std::cout << "  " << r.message << "\n";
    if (!r.counterexample.empty()) {
      std::cout << "  shrunk counterexample (rapidcheck seed " << r.seed << "):\n";
      std::istringstream lines(r.counterexample);
      for (std::string line; std::getline(lines, line);) std::cout << "    " << line << "\n";
    }
    std::cout << "  replay: " << replay_command(o, cases, seed, r.id) << "\n";
  }
  std::cout << "\nverdict: " << to_string(properties::suite_verdict(run)) << "\n";
}

void print_json(const study::Study& s, const CheckOptions& o, int cases, std::uint64_t seed,
                const properties::SuiteRun& run) {
  nlohmann::json j;
  j["verdict"] = to_string(properties::suite_verdict(run));
  j["study"] = s.name;
  j["cases"] = cases;
  j["seed"] = seed;
  j["properties"] = nlohmann::json::array();
  for (std::size_t k = 0; k < run.runs.size(); ++k) {
    nlohmann::json p = run.evidence[k];
    p["cases_passed"] = run.runs[k].passed;
    p["classes"] = run.runs[k].classes;
    p["shrunk_counterexample"] = run.runs[k].counterexample;
    p["replay"] = replay_command(o, cases, seed, run.runs[k].id);
    j["properties"].push_back(p);
  }
  std::cout << j.dump(2) << "\n";
}

// The suite's run as the merged campaign holds it: every property of the campaign's study, in suite order.
int check_from(const CheckOptions& o) {
  if (!o.config.empty() || o.cases || o.seed || !o.only.empty() || !o.shard.empty() || !o.out.empty())
    throw InputError("--from",
                     "takes the configuration, cases and seed from the campaign file: drop --config, --cases, --seed, "
                     "--only, --shard and --out");
  const campaign::CampaignPart part = campaign::read_merged_part(o.from, "check");
  const study::Study s = campaign::campaign_study(part.header);
  properties::SuiteRun run;
  for (properties::Property& p : properties::make_suite(properties::suite_config(s))) {
    campaign::PropertyUnit u = campaign::property_unit_of(s, p, part.units);
    run.properties.push_back(std::move(p));
    run.runs.push_back(std::move(u.run));
    run.evidence.push_back(std::move(u.evidence));
  }
  CheckOptions as_run;
  as_run.config = part.header.config_source == "built-in default" ? "" : part.header.config_source;
  if (o.json) print_json(s, as_run, s.properties.cases, s.properties.seed, run);
  else print_text(s, as_run, s.properties.cases, s.properties.seed, run);
  return properties::suite_verdict(run) == Verdict::Pass ? kExitOk : kExitRejected;
}

int check_shard(const CheckOptions& o, study::Study s, int cases, std::uint64_t seed) {
  if (!o.only.empty()) throw InputError("--shard", "shards the whole suite: drop --only");
  if (o.json) throw InputError("--shard", "writes a part file only: drop --json (print it with --from ... --json)");
  if (o.out.empty()) throw InputError("--shard", "needs --out, the part file to write");
  s.properties.cases = cases;  // the campaign's study carries what was asked for
  s.properties.seed = seed;
  return write_shard("check", "check", s, campaign_options(o.config, false, false), {}, o.shard, o.out, "properties",
                     "print");
}

int run_check(const CheckOptions& o) {
  // Parsed first, whatever runs: a wrong value is exit 2 with --shard and --from too (the output never depends
  // on it).
  const int threads = parse_threads(o.threads);
  if (!o.from.empty()) return check_from(o);
  if (!o.out.empty() && o.shard.empty()) throw InputError("--out", "is the part file of --shard: give --shard K/N");
  const study::Study s = load_study(o.config);  // InputError -> exit 2
  const int cases = static_cast<int>(
      parse_optional_integer(o.cases, "--cases", 1, std::numeric_limits<int>::max()).value_or(s.properties.cases));
  const std::uint64_t seed = seed_or(o.seed, s.properties.seed);
  if (!o.shard.empty()) return check_shard(o, s, cases, seed);
  const properties::SuiteConfig cfg = properties::suite_config(s);
  ProgressReporter reporter(std::cerr, ProgressReporter::wanted(o.quiet));
  properties::SuiteProgress progress;
  if (reporter.enabled()) {
    progress = [&reporter](std::size_t k, std::size_t n, const std::string& id) {
      reporter.update("properties (" + id + ")", "properties", k, n);
    };
  }
  const properties::SuiteRun run = properties::run_suite(cfg, cases, seed, o.only, progress, threads);
  reporter.clear();
  if (o.json) print_json(s, o, cases, seed, run);
  else print_text(s, o, cases, seed, run);
  return properties::suite_verdict(run) == Verdict::Pass ? kExitOk : kExitRejected;
}

}  // namespace

void add_check_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_study_command(app, action, "check",
                                       "Run the property-based suite (rapidcheck) against a configuration", run_check);
  sub->add_option("--cases", opts->cases, "cases per property (default: [properties] cases of the study)");
  add_seed_option(*sub, opts->seed, "the properties' cases (default: [properties] seed of the study)");
  sub->add_option("--only", opts->only, "run only this property (repeatable), e.g. P.law.identity8");
  add_threads_option(*sub, opts->threads, "properties run at once (the output does not depend on it)");
  add_json_flag(*sub, opts->json, "the results");
  add_campaign_options(*sub, {&opts->shard, &opts->out, &opts->from, nullptr},
                       {"check", "the suite (every N-th property)", "print"});
  add_quiet_flag(*sub, opts->quiet);
}

}  // namespace afsmc::cli
