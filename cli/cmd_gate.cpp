// afsmc gate: the CI gate. Runs every check on a study, judges the evidence (and the metrics against a
// baseline), writes JUnit XML and a Markdown summary. Exit 0 pass, 1 fail, 2 bad input.

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "campaign/campaign_part.hpp"
#include "campaign/collect.hpp"
#include "campaign/groups.hpp"
#include "cli/campaign_steps.hpp"
#include "cli/command.hpp"
#include "cli/common_options.hpp"
#include "cli/continue_round.hpp"
#include "cli/load_study.hpp"
#include "cli/parse_vector.hpp"
#include "common/errors.hpp"
#include "common/file_io.hpp"
#include "common/limits.hpp"
#include "common/progress.hpp"
#include "common/shard.hpp"
#include "gate/baseline.hpp"
#include "gate/gate.hpp"
#include "gate/gate_text.hpp"
#include "gate/proof_log_citations.hpp"
#include "study/load.hpp"

namespace afsmc::cli {
namespace {

struct GateCliOptions {
  std::string config, baseline, junit, summary;
  bool allow_inconclusive = false;
  bool quick = false;
  std::optional<std::string> require_certified;  // "ID,ID,..." or "none": replaces [gate] require_certified
  std::string shard, out;                   // --shard K/N --out part.json: compute this shard's units only, no verdict
  std::string from;                         // a merged campaign (afsmc merge) to judge instead of computing
  std::string next;                         // --continue: an unfinished merge whose next round this shard computes
  bool quiet = false;                       // no progress on stderr beyond the stage lines
  std::optional<std::string> certificates;  // --certificates DIR: proof logs written and re-checked, a gate case
  std::optional<std::string> threads;       // the re-check's threads
};

// "C.O5.mu,C.O9.beta2" -> the ids; "none" -> no id. Each must be a certificate id (study validation).
std::vector<std::string> parse_id_list(const std::string& text, const std::string& option) {
  if (text == "none") return {};
  std::vector<std::string> ids;
  std::size_t at = 0;
  while (true) {
    const std::size_t comma = text.find(',', at);
    ids.push_back(text.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    if (ids.back().empty()) throw InputError(option, "empty certificate id (expected ID,ID,... or none)");
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  certify::validate_certificate_ids(ids, option);
  return ids;
}

int run_gate(const GateCliOptions& o) {
  if (!o.next.empty()) {
    if (!o.config.empty() || o.quick || o.require_certified || !o.from.empty() || !o.baseline.empty() ||
        !o.junit.empty() || !o.summary.empty())
      throw InputError("--continue",
                       "computes a round of the merge's campaign, no verdict: drop --config, --quick, "
                       "--require-certified, --from, --baseline, --junit and --summary");
    return continue_round({"gate", o.next, o.shard, o.out, 0});
  }
  check_shard_options(o.shard, o.out, o.from);
  if (o.shard.empty() && !o.out.empty())
    throw InputError("--out", "is the part file of --shard; without it use --summary/--junit");
  if (!o.from.empty() && (!o.config.empty() || o.quick || o.require_certified))
    throw InputError("--from",
                     "takes the configuration and options from the campaign file: drop --config, --quick and "
                     "--require-certified");
  // Bad input first, before minutes of computing: the campaign or the configuration, and the baseline.
  auto [part, s] = campaign_or_study(o.config, o.from, "gate");
  if (o.require_certified) s.gate.require_certified = parse_id_list(*o.require_certified, "--require-certified");
  std::optional<gate::Baseline> baseline;
  if (!o.baseline.empty()) {
    // Unreadable is an i/o error (exit 4); readable but malformed is bad input (exit 2, parse_baseline).
    const std::string text = read_text_file(o.baseline, "baseline file", limits::kMaxInputFileBytes);
    if (text.size() > limits::kMaxInputFileBytes)
      throw InputError("--baseline", "larger than " + std::to_string(limits::kMaxInputFileBytes) + " bytes");
    baseline = gate::parse_baseline(text, o.baseline);
  }

  // And the output paths: an unwritable one is exit 4 now, not after minutes of computing.
  for (const std::string* out : {&o.junit, &o.summary})
    if (!out->empty()) check_writable(*out);

  if (o.certificates) {
    if (o.quick) throw InputError("--certificates", "needs the certificates, which --quick skips");
    if (!o.shard.empty() || !o.from.empty())
      throw InputError("--certificates",
                       "a sharded campaign writes no proof logs (its runs come from other processes without their "
                       "trees): drop --shard/--from");
    check_logged_pieces(s.certify.pieces);
  } else if (o.threads) {
    throw InputError("--threads", "is the proof-log re-check's: give --certificates DIR");
  }
  const int threads = recheck_threads(parse_threads(o.threads));

  campaign::CollectOptions collect = campaign_options(o.config, o.quick, !o.quick);
  if (!o.shard.empty()) return write_shard("gate", "gate", s, collect, {}, o.shard, o.out, "units", "judge");
  if (part) collect = campaign::assembly_options(part->header, part->units);
  certify::ProofRecorder recorder;
  if (o.certificates) collect.recorder = &recorder;
  const campaign::Collected c = collect_with_progress(s, collect, o.quiet);

  gate::GateOptions go;
  go.allow_inconclusive = o.allow_inconclusive;
  go.baseline = baseline ? &*baseline : nullptr;
  gate::GateOutcome g = gate::judge_gate(c.results, go);
  if (o.certificates) {
    std::cerr << "afsmc gate: re-checking the proof logs on Arb (check/README.md) ...\n";
    const campaign::EvidenceGroup* certs = c.results.group(campaign::groups::kCertificates);
    const std::string& dir = *o.certificates;
    const gate::ProofLogCheck checked =
        gate::write_checked_proof_logs({dir, (std::filesystem::path(dir) / "proof-logs.md").string(), ""}, s,
                                       certs ? certs->items : std::vector<Evidence>{}, recorder, true, threads);
    gate::add_case(g, gate::proof_log_gate_case(checked, dir));
  }
  // Both outputs or neither: a CI job must not read a JUnit file whose summary failed to be written.
  std::vector<std::pair<std::string, std::string>> outputs;
  if (!o.junit.empty()) outputs.emplace_back(o.junit, gate::junit_xml(g, c.results));
  if (!o.summary.empty()) outputs.emplace_back(o.summary, gate::gate_summary_markdown(g, c.results));
  write_files_atomically(outputs);

  for (const auto& k : g.cases)
    if (k.verdict != Verdict::Pass)
      std::cout << to_string(k.verdict) << "  " << k.suite << " / " << k.name << ": " << k.figure << "\n";
  std::cout << "afsmc gate: " << (g.pass() ? "PASS" : "FAIL") << " (" << g.cases.size() << " cases: " << g.passed
            << " pass, " << g.failed << " fail, " << g.inconclusive << " inconclusive"
            << (g.inconclusive && o.allow_inconclusive ? " allowed" : "") << "; " << c.timings.total() << " s)\n";
  return g.exit_code();
}

}  // namespace

void add_gate_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_study_command(
      app, action, "gate",
      "CI gate: exit 0 when every check passes (and no metric regressed against --baseline), 1 otherwise", run_gate);
  sub->add_option("--baseline", opts->baseline, "baseline JSON from `afsmc baseline`: fail on a metric regression");
  add_certificates_option(*sub, opts->certificates,
                          " and DIR/proof-logs.md, and re-check them on Arb: one more gate case, which fails when a "
                          "log does not hold");
  add_threads_option(*sub, opts->threads);
  sub->add_option("--junit", opts->junit, "write JUnit XML here (one test case per check group)");
  sub->add_option("--summary", opts->summary, "write a Markdown summary here (for a pull-request comment)");
  sub->add_flag("--allow-inconclusive", opts->allow_inconclusive, "INCONCLUSIVE checks do not fail the gate");
  add_quiet_flag(*sub, opts->quiet);
  sub->add_flag("--quick", opts->quick,
                "fewer Ipopt starts, samples, property cases and Monte Carlo runs, and no certificates (their "
                "requirement is not judged; the summary says so)");
  sub->add_option("--require-certified", opts->require_certified,
                  "certificates that must be PASS with strength certified, as ID,ID,... (e.g. C.O5.mu,C.O9.beta2) or "
                  "none; replaces [gate] require_certified");
  add_campaign_options(*sub, {&opts->shard, &opts->out, &opts->from, &opts->next},
                       {"gate", "the gate's campaign (no verdict)", "judge"});
}

}  // namespace afsmc::cli
