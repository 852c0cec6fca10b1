// afsmc report: runs every component on a study and writes the stability report (stability.md, figures,
// CSV data, results.json, timings.md) to a directory.

#include <iostream>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "cli/continue_round.hpp"
#include "common/errors.hpp"
#include "common/file_io.hpp"
#include "common/progress.hpp"
#include "common/shard.hpp"
#include "reports/campaign_part.hpp"
#include "reports/collect.hpp"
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
  std::string shard;   // "K/N": write this shard's part to --out instead of a report
  std::string from;    // a merged campaign (afsmc merge) to render instead of computing
  std::string next;    // --continue: an unfinished merge whose next round this shard computes
  bool quiet = false;  // no progress on stderr beyond the stage lines
};

// The report of a merged campaign: its units, the cheap steps recomputed, rendered as the campaign's own
// command would have.
int report_from(const ReportOptions& o) {
  if (!o.config.empty() || o.quick || o.committed || !o.shard.empty())
    throw InputError("--from",
                     "takes the configuration and options from the campaign file: drop --config, --quick, "
                     "--committed and --shard");
  const reports::CampaignPart part = reports::read_merged_part(o.from, "report");
  reports::CollectOptions collect = reports::assembly_options(part.header, part.units);
  collect.progress = &std::cerr;
  const reports::Collected c = reports::collect(reports::campaign_study(part.header), collect);
  reports::write_report(o.out, c.results, c.timings, part.header.render);
  std::cout << "report written to " << o.out << "/stability.md: overall verdict "
            << to_string(reports::overall_gating(c.results)) << " (" << c.timings.total() << " s)\n";
  return kExitOk;
}

int run_report(const ReportOptions& o) {
  if (!o.next.empty()) {
    if (!o.config.empty() || o.quick || o.committed || !o.from.empty())
      throw InputError("--continue",
                       "takes the configuration and options from the merge: drop --config, --quick, --committed "
                       "and --from");
    return continue_round({"report", o.next, o.shard, o.out, 0});
  }
  if (!o.from.empty()) return report_from(o);
  reports::CollectOptions collect;
  reports::RenderOptions render;
  if (o.committed) {
    if (!o.config.empty()) throw InputError("--committed", "takes the built-in default configuration: drop --config");
    const auto spec = reports::committed_report_spec();
    collect = spec.collect;
    render = spec.render;
  } else {
    collect.quick = o.quick;
    collect.certificates = !o.quick;
    collect.config_source = o.config.empty() ? "built-in default" : o.config;
    render.command =
        "afsmc report" + (o.config.empty() ? std::string() : " --config " + o.config) + (o.quick ? " --quick" : "");
  }
  const study::Study s = study::load_study_or_default(o.config);
  if (!o.shard.empty()) {
    const ShardSpec shard = parse_shard(o.shard);
    const std::size_t units = reports::write_shard_part(o.out, "report", s, collect, render, shard);
    std::cout << "shard " << shard.text() << ": " << units << " units written to " << o.out << "\n";
    return kExitOk;
  }
  collect.progress = &std::cerr;
  collect.detailed_progress = ProgressReporter::wanted(o.quiet);    // every Ipopt search, on a terminal only
  ProgressReporter reporter(std::cerr, collect.detailed_progress);  // and the counts of the long steps
  collect.counts = reporter.callback();
  const reports::Collected c = reports::collect(s, collect);
  reporter.clear();
  reports::write_report(o.out, c.results, c.timings, render);
  std::cout << "report written to " << o.out << "/stability.md: overall verdict "
            << to_string(reports::overall_gating(c.results)) << " (" << c.timings.total() << " s)\n";
  return kExitOk;
}

}  // namespace

void add_report_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<ReportOptions>();
  auto* sub = app.add_subcommand("report", "Run every check on a study and write the Markdown stability report");
  sub->add_option("--config", opts->config, "study TOML file (default: the built-in default = configs/default.toml)");
  sub->add_option("--out", opts->out,
                  "directory to write stability.md, figures/, data/, results.json, timings.md (with --shard: the "
                  "part file to write)")
      ->required();
  sub->add_flag("--quiet", opts->quiet, "no per-search progress on stderr (shown only on a terminal anyway)");
  sub->add_flag("--quick", opts->quick, "fewer Ipopt starts, samples, property cases and Monte Carlo runs");
  sub->add_flag("--committed", opts->committed,
                "the settings of the committed copy reports/default (default configuration, quick, no git commit)");
  sub->add_option("--shard", opts->shard,
                  "K/N: compute shard K of N of the campaign and write its part (JSON) to --out; `afsmc merge` joins "
                  "the N parts, `afsmc report --from` renders them");
  sub->add_option("--from", opts->from, "a merged campaign (afsmc merge): render it instead of computing");
  sub->add_option("--continue", opts->next,
                  "an unfinished merge (afsmc merge exited 5): compute shard --shard K/N of its next round to --out");
  sub->callback([opts, &action] { action = [opts] { return run_report(*opts); }; });
}

}  // namespace afsmc::cli
