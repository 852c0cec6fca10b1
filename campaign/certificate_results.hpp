#pragma once
// What the certificates group of a campaign's results says (group "certificates", certify/certify.hpp): which
// certificates ran and hold, and what each covers. The report words it (reports/certificates_text.hpp), the gate
// judges it (gate/gate_certificates.hpp).
#include <string>
#include <vector>

#include "campaign/results.hpp"

namespace afsmc::campaign {

// Whether the certificates ran, and why not when they did not ("--quick", "not applicable: ...").
struct CertificateStatus {
  bool ran = false;
  std::string not_run_reason;
  std::vector<const Evidence*> certified;  // PASS with strength certified
  std::vector<const Evidence*> other;      // every other certificate, in order
};
CertificateStatus certificate_status(const Results& r);

// PASS with strength certified.
bool is_certified_pass(const Evidence& e);

// The certificate `id` when it is PASS with strength certified; nullptr otherwise.
const Evidence* certified_certificate(const Results& r, const std::string& id);
// How fast the reference may move in the certified set B: the largest of R.invariant's qd_des_max.jointN
// (0: references at rest only). NaN when R.invariant is not certified or does not state it.
double set_reference_speed(const Results& r);

// What a certificate covers: the study's region (its sliding domain D), or B and its trajectory class (R.*).
std::string certificate_scope(const std::string& id);

}  // namespace afsmc::campaign
