#pragma once
// What the certificates (group "certificates", certify/certify.hpp) establish, in words and tables, and
// how the gate judges them. Pure functions of Results.
#include <string>
#include <vector>

#include "reports/gate.hpp"
#include "reports/results.hpp"

namespace afsmc::reports {

// Whether the certificates ran, and why not when they did not ("--quick", "not applicable: ...").
struct CertificateStatus {
  bool ran = false;
  std::string not_run_reason;
  std::vector<const Evidence*> certified;  // PASS with strength certified
  std::vector<const Evidence*> other;      // every other certificate, in order
};
CertificateStatus certificate_status(const Results& r);

// The certificate `id` when it is PASS with strength certified; nullptr otherwise.
const Evidence* certified_certificate(const Results& r, const std::string& id);
// How fast the reference may move in the certified set B: the largest of R.invariant's qd_des_max.jointN
// (0: references at rest only). NaN when R.invariant is not certified or does not state it.
double set_reference_speed(const Results& r);

// One sentence for the headline and the gate summary: which certificates hold, which do not and why.
std::string certificates_sentence(const Results& r);

// "INCONCLUSIVE (searched): 71 % of the volume proven" and the like: a certificate's result in a few words.
std::string certificate_outcome(const Evidence& e);

// The gate's cases of the certificates (suite "certificates"): one per required id (PASS only when PASS and
// certified; anything else FAIL, INCONCLUSIVE included: a requirement is not waived by
// --allow-inconclusive) and one per other certificate that FAILed or PASSed. A certificate that is
// neither required nor decided makes no case. None when --quick skipped them (the summary says so).
std::vector<GateCase> certificate_cases(const Results& r);

// On a region with a disturbance or model error the printed eq. (9) has neither term and fails there (an
// erratum, shown as such in the report); the stability argument is then the corrected (9'), (10'). True when
// that argument is certified: C.O9.bound.robust PASS certified and C.O10.decrease PASS certified from it
// (composition.robust). The gate's cases of the printed (9) (obligation O9.bound, certificate C.O9.bound) then
// do not fail the controller: they are superseded, and say so.
bool corrected_argument_supersedes_eq9(const Results& r);
// The text a superseded case carries.
std::string eq9_superseded_text();

}  // namespace afsmc::reports
