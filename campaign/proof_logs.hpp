#pragma once
// The proof logs of a campaign's certificates (certify/proof_log.hpp) as files, one per certificate:
// DIR/<id>.json in the format of check/README.md "File format", for `afsmc check-certificate` to re-verify.
#include <string>
#include <utility>
#include <vector>

#include "certify/proof_log.hpp"
#include "certify/proof_log_json.hpp"
#include "common/evidence.hpp"
#include "study/study.hpp"

namespace afsmc::campaign {

// The certificates a certificate's proven figures rest on (their files must be checked with it).
std::vector<std::string> certificate_uses(const Evidence& certificate);

// The file of one certificate: its evidence, the study and the runs the recorder holds for it.
certify::CertificateFile proof_log_of(const study::Study& s, const Evidence& certificate,
                                      const certify::ProofRecorder& recorder);

// DIR/<id>.json and its bytes for every certificate, in the order given.
std::vector<std::pair<std::string, std::string>> proof_log_files(const std::string& dir, const study::Study& s,
                                                                 const std::vector<Evidence>& certificates,
                                                                 const certify::ProofRecorder& recorder);

// Writes DIR/<id>.json for every certificate (all files or none; IoError when DIR cannot be written).
// Returns the paths written.
std::vector<std::string> write_proof_logs(const std::string& dir, const study::Study& s,
                                          const std::vector<Evidence>& certificates,
                                          const certify::ProofRecorder& recorder);

}  // namespace afsmc::campaign
