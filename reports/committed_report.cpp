#include "reports/committed_report.hpp"

namespace afsmc::reports {

CommittedReportSpec committed_report_spec() {
  CommittedReportSpec s;
  s.directory = "reports/default";
  s.collect.quick = true;  // the staleness test regenerates it within the default ctest budget
  s.collect.config_source = "built-in default (= configs/default.toml)";
  s.collect.record_git_commit = false;
  s.render.command = "afsmc report --committed --out reports/default";
  s.render.link_timings = false;  // timings.md is written beside it but not committed (not deterministic)
  s.render.header_note =
      "This is the committed copy of the report for the built-in default configuration, made with `--quick` "
      "(fewer Ipopt starts, sampled points, property cases and Monte Carlo runs than `afsmc report` uses by "
      "default; the list is under Reproducibility) so that `tests/test_reports_committed.cpp` can regenerate it "
      "and fail when it is stale; unlike `--quick`, it runs the certificates with the full `[certify]` budget. The git "
      "commit is not recorded: it is the commit that contains this file. "
      "Regenerate with `build/bin/afsmc report --committed --out reports/default`.";
  return s;
}

}  // namespace afsmc::reports
