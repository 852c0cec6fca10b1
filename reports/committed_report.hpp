#pragma once
// How the committed report (reports/default/) is produced, in one place: `afsmc report --committed --out
// reports/default` and the staleness test (tests/test_reports_committed.cpp) both use this, so that the
// test regenerates exactly the committed bytes.
#include <string>

#include "campaign/collect.hpp"
#include "reports/markdown.hpp"

namespace afsmc::reports {

struct CommittedReportSpec {
  campaign::CollectOptions collect;
  campaign::RenderOptions render;
  std::string directory;  // relative to the source tree
};

// The built-in default configuration; the git commit is not recorded (the copy lives in the commit it
// would name). See committed_report.cpp for the quick-mode choice.
CommittedReportSpec committed_report_spec();

}  // namespace afsmc::reports
