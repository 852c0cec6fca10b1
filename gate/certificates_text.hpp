#pragma once
// What the certificates (group "certificates", certify/certify.hpp) establish, in words (what they say:
// campaign/certificate_results.hpp; how the gate judges them: gate/gate_certificates.hpp). Pure functions of Results.
#include <string>
#include <vector>

#include "campaign/certificate_results.hpp"
#include "campaign/results.hpp"

namespace afsmc::gate {

// One sentence for the headline and the gate summary: which certificates hold, which do not and why.
std::string certificates_sentence(const campaign::Results& r);

// "INCONCLUSIVE (searched): 71 % of the volume proven" and the like: a certificate's result in a few words.
std::string certificate_outcome(const Evidence& e);

}  // namespace afsmc::gate
