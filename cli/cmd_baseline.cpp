// afsmc baseline: writes the metrics (with tolerances) that a later `afsmc gate --baseline` compares with.

#include <iostream>
#include <memory>
#include <string>

#include "campaign/collect.hpp"
#include "cli/campaign_steps.hpp"
#include "cli/command.hpp"
#include "cli/common_options.hpp"
#include "cli/load_study.hpp"
#include "common/errors.hpp"
#include "common/file_io.hpp"
#include "common/progress.hpp"
#include "gate/baseline.hpp"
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
  // The certificates run, --quick or not (as campaign::CollectOptions's default): the metrics a gate compares.
  const campaign::Collected c = collect_with_progress(s, campaign_options(o.config, o.quick, true), o.quiet);
  const gate::Baseline b = gate::make_baseline(c.results);
  write_files_atomically({{o.out, gate::baseline_to_json(b)}});  // never a truncated baseline
  const Verdict v = campaign::overall_gating(c.results);
  std::cout << "baseline of " << b.metrics.size() << " metrics written to " << o.out << " (the checks: " << to_string(v)
            << ")\n";
  if (v != Verdict::Pass)
    std::cerr << "afsmc baseline: warning: the checks do not all pass; a gate against this study fails anyway\n";
  return kExitOk;
}

}  // namespace

void add_baseline_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_study_command(
      app, action, "baseline", "Write the metrics and tolerances a later `afsmc gate --baseline` uses", run_baseline);
  sub->add_option("--out", opts->out, "baseline JSON file to write")->required();
  add_quiet_flag(*sub, opts->quiet);
  sub->add_flag("--quick", opts->quick,
                "the --quick settings (use the same flag in the gate: Monte Carlo metrics "
                "are compared only under equal settings)");
}

}  // namespace afsmc::cli
