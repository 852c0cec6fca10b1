#pragma once
// The gate's verdict rendered: JUnit XML for CI and a Markdown summary for a pull-request comment.
#include <string>

#include "reports/gate.hpp"
#include "reports/results.hpp"

namespace afsmc::reports {

// JUnit XML: <testsuites> with one <testsuite> per suite and one <testcase> per case; FAIL is a
// <failure>, INCONCLUSIVE an <error> (a <skipped> when --allow-inconclusive), the details in the body.
std::string junit_xml(const GateOutcome& g, const Results& r);

// A Markdown summary for a pull-request comment: verdict with its strength and the region it covers,
// study, the cases that did not pass, the baseline regressions, and every case in a collapsed block.
std::string gate_summary_markdown(const GateOutcome& g, const Results& r);

}  // namespace afsmc::reports
