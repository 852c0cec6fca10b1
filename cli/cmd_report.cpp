// afsmc report: runs every component on a study and writes the stability report (stability.md, figures,
// CSV data, results.json, timings.md) to a directory.
#include <unistd.h>

#include <iostream>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "common/errors.hpp"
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
};

int run_report(const ReportOptions& o) {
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
    render.command = "afsmc report" + (o.config.empty() ? std::string() : " --config " + o.config) +
                     (o.quick ? " --quick" : "");
  }
  const study::Study s = study::load_study_or_default(o.config);
  collect.progress = &std::cerr;
  collect.detailed_progress = isatty(2) != 0;  // every Ipopt search, on a terminal only
  const reports::Collected c = reports::collect(s, collect);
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
  sub->add_option("--out", opts->out, "directory to write stability.md, figures/, data/, results.json, timings.md")
      ->required();
  sub->add_flag("--quick", opts->quick, "fewer Ipopt starts, samples, property cases and Monte Carlo runs");
  sub->add_flag("--committed", opts->committed,
                "the settings of the committed copy reports/default (default configuration, quick, no git commit)");
  sub->callback([opts, &action] { action = [opts] { return run_report(*opts); }; });
}

}  // namespace afsmc::cli
