#pragma once
// Trajectories meet certificates: for each scenario run of the controller under test, the
// first time from which every later sample lies in the certified forward-invariant set B of R.invariant
// and in the box that certificate covers (the region's q, q̇, q̈_d and f_ext bounds). Evidence ids
// "entry.<scenario>", strength simulated (the run is a simulation; what holds from then on is certified
// for the continuous-time loop). PASS: it enters for good; INCONCLUSIVE: it never does, or B is not
// certified (nothing to meet).
#include <vector>

#include "campaign/results.hpp"

namespace afsmc::campaign {

std::vector<Evidence> entry_time_evidence(const Results& r, const EvidenceGroup& certificates);

}  // namespace afsmc::campaign
