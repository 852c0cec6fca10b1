// afsmc report: runs every component on a study and writes the stability report (stability.md, figures,
// CSV data, results.json, timings.md) to a directory, with the certificates' proof logs (certificates/) and
// their re-check by the independent checker (proof-logs.md).

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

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
#include "common/progress.hpp"
#include "common/shard.hpp"
#include "gate/gate.hpp"
#include "gate/proof_log_citations.hpp"
#include "reports/committed_report.hpp"
#include "reports/markdown.hpp"
#include "study/load.hpp"

namespace afsmc::cli {
namespace {

struct ReportOptions {
  std::string config;
  std::string out;
  bool quick = false;
  bool committed = false;
  std::string shard;                   // "K/N": write this shard's part to --out instead of a report
  std::string from;                    // a merged campaign (afsmc merge) to render instead of computing
  std::string next;                    // --continue: an unfinished merge whose next round this shard computes
  bool quiet = false;                  // no progress on stderr beyond the stage lines
  bool no_recheck = false;             // proof logs written but not re-checked by the checker
  std::optional<std::string> threads;  // the checker's threads
};

// The report folder, written as a whole (common/file_io.hpp): a folder that holds a report (or nothing) is
// replaced, any other refused before computing, since replacing it would delete its files.
DirectoryWrite report_folder(const std::string& dir) {
  return DirectoryWrite(dir, [](const std::string& existing) {
    std::error_code ec;
    return std::filesystem::exists(std::filesystem::path(existing) / "stability.md", ec) ||
           std::filesystem::is_empty(existing, ec);
  });
}

// The report of a merged campaign: its units, the cheap steps recomputed, rendered as the campaign's own
// command would have.
int report_from(const ReportOptions& o) {
  if (!o.config.empty() || o.quick || o.committed || !o.shard.empty())
    throw InputError("--from",
                     "takes the configuration and options from the campaign file: drop --config, --quick, "
                     "--committed and --shard");
  const campaign::CampaignPart part = campaign::read_merged_part(o.from, "report");
  DirectoryWrite folder = report_folder(o.out);
  campaign::CollectOptions collect = campaign::assembly_options(part.header, part.units);
  collect.progress = &std::cerr;
  const campaign::Collected c = campaign::collect(campaign::campaign_study(part.header), collect);
  folder.fill([&](const std::string& dir) { reports::write_report(dir, c.results, c.timings, part.header.render); });
  folder.commit();
  std::cout << "report written to " << o.out << "/stability.md: overall verdict "
            << to_string(gate::gate_verdict(c.results)) << " (" << c.timings.total() << " s)\n";
  return kExitOk;
}

int run_report(const ReportOptions& o) {
  if ((o.no_recheck || o.threads) && (!o.from.empty() || !o.shard.empty()))
    throw InputError(
        o.no_recheck ? "--no-recheck" : "--threads",
        "a sharded campaign writes no proof logs (its runs come from other processes without their trees)");
  if (!o.next.empty()) {
    if (!o.config.empty() || o.quick || o.committed || !o.from.empty())
      throw InputError("--continue",
                       "takes the configuration and options from the merge: drop --config, --quick, --committed "
                       "and --from");
    return continue_round({"report", o.next, o.shard, o.out, 0});
  }
  if (!o.from.empty()) return report_from(o);
  campaign::CollectOptions collect;
  campaign::RenderOptions render;
  if (o.committed) {
    if (!o.config.empty()) throw InputError("--committed", "takes the built-in default configuration: drop --config");
    const auto spec = reports::committed_report_spec();
    collect = spec.collect;
    render = spec.render;
  } else {
    collect.quick = o.quick;
    collect.certificates = !o.quick;
    collect.config_source = config_source(o.config);
    render.command =
        "afsmc report" + (o.config.empty() ? std::string() : " --config " + o.config) + (o.quick ? " --quick" : "");
  }
  const study::Study s = load_study(o.config);
  if (!o.shard.empty()) return write_shard("report", "report", s, collect, render, o.shard, o.out, "units", "render");
  // Proof logs beside the report, re-checked (not for --committed: the repository's copy stays small; not
  // for pieces != 1, whose runs are pieces of the logged ones).
  const bool logs = collect.certificates && !o.committed && s.certify.pieces == 1;
  if (o.no_recheck && !logs)
    throw InputError("--no-recheck", "no proof logs to re-check here (--quick, --committed or certify.pieces != 1)");
  const int threads = recheck_threads(parse_threads(o.threads));
  DirectoryWrite folder = report_folder(o.out);  // every file into a sibling first, renamed when complete
  certify::ProofRecorder recorder;
  if (logs) collect.recorder = &recorder;
  campaign::Collected c = collect_with_progress(s, collect, o.quiet);
  std::optional<gate::ProofLogCheck> checked;
  if (logs) {
    if (!o.no_recheck) std::cerr << "afsmc: re-checking the proof logs on Arb (check/README.md) ...\n";
    const campaign::EvidenceGroup* g = c.results.group(campaign::groups::kCertificates);
    folder.fill([&](const std::string& dir) {
      checked = gate::write_checked_proof_logs(gate::report_proof_logs(dir), s, g ? g->items : std::vector<Evidence>{},
                                               recorder, !o.no_recheck, threads);
    });
    if (checked->rechecked) {
      c.timings.steps.emplace_back("proof-log re-check on Arb", checked->seconds);
      c.timings.wall += checked->seconds;
    }
  }
  folder.fill([&](const std::string& dir) { reports::write_report(dir, c.results, c.timings, render); });
  folder.commit();
  std::cout << "report written to " << o.out << "/stability.md: overall verdict "
            << to_string(gate::gate_verdict(c.results)) << " (" << c.timings.total() << " s)\n";
  if (!checked) return kExitOk;
  if (!checked->rechecked) {
    std::cout << "proof logs written to " << o.out << "/certificates/, not re-checked (" << o.out
              << "/proof-logs.md)\n";
    return kExitOk;
  }
  const bool hold = checked->all_hold();
  std::cout << "proof logs in " << o.out << "/certificates/ re-checked on Arb: "
            << (hold ? "every certified claim holds" : "NOT every certified claim holds") << " (" << o.out
            << "/proof-logs.md)\n";
  return hold ? kExitOk : kExitRejected;
}

}  // namespace

void add_report_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_study_command(
      app, action, "report", "Run every check on a study and write the Markdown stability report", run_report);
  sub->add_option("--out", opts->out,
                  "directory to write stability.md, figures/, data/, results.json, timings.md (with --shard: the "
                  "part file to write)")
      ->required();
  add_quiet_flag(*sub, opts->quiet);
  sub->add_flag("--quick", opts->quick, "fewer Ipopt starts, samples, property cases and Monte Carlo runs");
  sub->add_flag("--committed", opts->committed,
                "the settings of the committed copy reports/default (default configuration, quick, no git commit)");
  add_campaign_options(*sub, {&opts->shard, nullptr, &opts->from, &opts->next},
                       {"report", "the report's campaign", "render"});
  sub->add_flag("--no-recheck", opts->no_recheck,
                "write the proof logs (DIR/certificates/) without re-checking them on Arb (saves ~25 s on the default "
                "study; afsmc check-certificate re-checks them later)");
  add_threads_option(*sub, opts->threads);
}

}  // namespace afsmc::cli
