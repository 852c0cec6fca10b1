#pragma once
// Validated enclosures of the study's scenario runs (enclose/): each run of the controller under test from
// its point initial state with the scenario's own disturbance signal, enclosed from t = 0 to its end, and
// the certified verdicts on it (group "enclosures", ids "enclose.<scenario>.<what>"). Where an enclosure
// decides a statement, the simulated evidence of the same statement is upgraded to certified: the entry
// into B ("entry_times") and the Section 4 claims ("claims", for the AFSMC under test).
#include <vector>

#include "campaign/results.hpp"
#include "enclose/run_claims.hpp"

namespace afsmc::campaign {

struct RunEnclosure {
  std::string scenario;
  enclose::LoopSpec loop;
  enclose::EnclosureOptions options;
  enclose::EnclosureResult result;
};

// Every scenario of the study in sampled-data mode (none in continuous mode: there is no sample map).
std::vector<RunEnclosure> enclose_scenario_runs(const study::Study& s);

EnclosureSeries enclosure_series(const RunEnclosure& e);

// Judged with B from the certificates group (R.invariant's set, R.sampled), when there is one.
EvidenceGroup enclosure_group(const Results& r, const std::vector<RunEnclosure>& runs,
                              const EvidenceGroup* certificates);

// The entry times and the claims that an enclosure decides, upgraded in place (strength certified, the
// enclosure's bracket in a note and figures, its verdict where it differs from the simulated one).
void apply_enclosures(Results& r);

}  // namespace afsmc::campaign
