#pragma once
// The gate's verdict rendered: JUnit XML for CI and a Markdown summary for a pull-request comment.
#include <string>

#include "campaign/results.hpp"
#include "gate/gate.hpp"

namespace afsmc::gate {

// JUnit XML: <testsuites> with one <testsuite> per suite and one <testcase> per case; FAIL is a
// <failure>, INCONCLUSIVE an <error> (a <skipped> when --allow-inconclusive), the details in the body.
std::string junit_xml(const GateOutcome& g, const campaign::Results& r);

// A Markdown summary for a pull-request comment: verdict with its strength and the region it covers,
// study, the cases that did not pass, the baseline regressions, and every case in a collapsed block.
std::string gate_summary_markdown(const GateOutcome& g, const campaign::Results& r);

}  // namespace afsmc::gate
