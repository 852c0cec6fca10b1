#pragma once
// What the certificates (group "certificates", certify/certify.hpp) establish, in words and tables (how the
// gate judges them: gate_certificates.hpp). Pure functions of Results.
#include <string>
#include <vector>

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

// PASS with strength certified.
bool is_certified_pass(const Evidence& e);

// The certificate `id` when it is PASS with strength certified; nullptr otherwise.
const Evidence* certified_certificate(const Results& r, const std::string& id);
// How fast the reference may move in the certified set B: the largest of R.invariant's qd_des_max.jointN
// (0: references at rest only). NaN when R.invariant is not certified or does not state it.
double set_reference_speed(const Results& r);

// One sentence for the headline and the gate summary: which certificates hold, which do not and why.
std::string certificates_sentence(const Results& r);

// What a certificate covers: the study's region (its sliding domain D), or B and its trajectory class (R.*).
std::string certificate_scope(const std::string& id);

// "INCONCLUSIVE (searched): 71 % of the volume proven" and the like: a certificate's result in a few words.
std::string certificate_outcome(const Evidence& e);

}  // namespace afsmc::reports
