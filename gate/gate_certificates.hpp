#pragma once
// How the gate judges the certificates: its cases of the required and decided ones, and when the corrected
// argument supersedes the printed (9). Pure functions of Results.
#include <string>
#include <vector>

#include "campaign/results.hpp"
#include "gate/gate.hpp"

namespace afsmc::gate {

// The gate's cases of the certificates (suite "certificates"): one per required id (PASS only when PASS and
// certified; anything else FAIL, INCONCLUSIVE included: a requirement is not waived by
// --allow-inconclusive) and one per other certificate that FAILed or PASSed. A certificate that is
// neither required nor decided makes no case. None when --quick skipped them (the summary says so).
std::vector<GateCase> certificate_cases(const campaign::Results& r);

// On a region with a disturbance or model error the printed eq. (9) has neither term and fails there (an
// erratum, shown as such in the report); the stability argument is then the corrected (9'), (10'). True when
// that argument is certified: C.O9.bound.robust PASS certified and C.O10.decrease PASS certified from it
// (composition.robust). The gate's cases of the printed (9) (obligation O9.bound, certificate C.O9.bound) then
// do not fail the controller: they are superseded, and say so.
bool corrected_argument_supersedes_eq9(const campaign::Results& r);
// The text a superseded case carries.
std::string eq9_superseded_text();

}  // namespace afsmc::gate
