#pragma once
// `afsmc check-certificate FILE...`: every proof log re-checked (check/rules.hpp), the certificates a file
// rests on taken from the other files given, in dependency order.
#include <string>
#include <vector>

#include "check/rules.hpp"

namespace afsmc::check {

// The largest proof log read (bytes): far above the default study's (< 1 MB each).
inline constexpr std::size_t kMaxProofLogBytes = std::size_t{256} << 20;

// InputError (exit 2) for a file that is not a well-formed proof log of this version; IoError when one cannot
// be read. A certificate whose inputs are not among the files, or do not hold, FAILS.
std::vector<CertificateCheck> check_files(const std::vector<std::string>& paths, const CheckOptions& options);
// The same for proof logs already read (`names`: what to call each in messages, e.g. its path).
std::vector<CertificateCheck> check_logs(const std::vector<certify::CertificateFile>& logs,
                                         const std::vector<std::string>& names, const CheckOptions& options);

// 0 when every certificate HOLDS, 1 otherwise.
int exit_code(const std::vector<CertificateCheck>& checks);

// One paragraph per certificate: finding, what was re-derived, each problem.
std::string report_text(const std::vector<CertificateCheck>& checks);

}  // namespace afsmc::check
