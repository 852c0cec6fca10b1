// afsmc baseline: writes the metrics (with tolerances) that a later `afsmc gate --baseline` compares with.

#include <iostream>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "cli/load_study.hpp"
#include "common/errors.hpp"
#include "common/file_io.hpp"
#include "common/progress.hpp"
#include "reports/baseline.hpp"
#include "reports/collect.hpp"
#include "study/load.hpp"

namespace afsmc::cli {
namespace {

struct BaselineOptions {
  std::string config, out;
  bool quick = false;
  bool quiet = false;  // no progress on stderr beyond the stage lines
};

int run_baseline(const BaselineOptions& o) {
  const study::Study s = load_study(o.config);
  check_writable(o.out);  // before minutes of computing
  reports::CollectOptions collect;
  collect.tuning = false;  // not gating: nothing a later gate compares
  collect.monte_carlo_comparison = false;
  collect.quick = o.quick;
  collect.config_source = o.config.empty() ? "built-in default" : o.config;
  collect.progress = &std::cerr;
  collect.detailed_progress = ProgressReporter::wanted(o.quiet);    // every Ipopt search, on a terminal only
  ProgressReporter reporter(std::cerr, collect.detailed_progress);  // and the counts of the long steps
  collect.counts = reporter.callback();
  const reports::Collected c = reports::collect(s, collect);
  reporter.clear();
  const reports::Baseline b = reports::make_baseline(c.results);
  write_files_atomically({{o.out, reports::baseline_to_json(b)}});  // never a truncated baseline
  const Verdict v = reports::overall_gating(c.results);
  std::cout << "baseline of " << b.metrics.size() << " metrics written to " << o.out << " (the checks: " << to_string(v)
            << ")\n";
  if (v != Verdict::Pass)
    std::cerr << "afsmc baseline: warning: the checks do not all pass; a gate against this study fails anyway\n";
  return kExitOk;
}

}  // namespace

void add_baseline_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<BaselineOptions>();
  auto* sub = app.add_subcommand("baseline", "Write the metrics and tolerances a later `afsmc gate --baseline` uses");
  sub->add_option("--config", opts->config, "study TOML file (default: the built-in default = configs/default.toml)");
  sub->add_option("--out", opts->out, "baseline JSON file to write")->required();
  sub->add_flag("--quiet", opts->quiet, "no per-search progress on stderr (shown only on a terminal anyway)");
  sub->add_flag("--quick", opts->quick,
                "the --quick settings (use the same flag in the gate: Monte Carlo metrics "
                "are compared only under equal settings)");
  sub->callback([opts, &action] { action = [opts] { return run_baseline(*opts); }; });
}

}  // namespace afsmc::cli
