#pragma once
// The file form of proof logs (certify/proof_log.hpp), one file per certificate, read by the checker
// (`afsmc check-certificate`, check/). Layout and meaning: check/README.md "File format". JSON, deterministic
// bytes for the same runs; every double exact (shortest round-trip decimal), ±inf as the strings "inf" and "-inf".
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "certify/proof_log.hpp"

namespace afsmc::certify {

inline constexpr const char* kProofLogFormat = "afsmc proof log";
inline constexpr int kProofLogVersion = 1;

struct CertificateFile {
  int version = kProofLogVersion;
  std::string certificate;        // its id, e.g. "C.O5.mu"
  std::string afsmc_version;      // of the build that made it
  std::string config_hash;        // FNV-1a 64 of the canonical study TOML below
  std::string study;              // the study, canonical TOML (afsmc config --print)
  nlohmann::json evidence;        // the certificate's evidence as afsmc prove --json prints it
  std::vector<std::string> uses;  // certificates whose proven figures it rests on (their files are needed)
  std::vector<RunLog> runs;
};

nlohmann::json to_json(const CertificateFile& f);
// InputError naming the JSON path for anything missing, of the wrong type, or of another format or version.
CertificateFile certificate_file_from_json(const nlohmann::json& j);

nlohmann::json run_json(const RunLog& r);
RunLog run_from_json(const nlohmann::json& j, const std::string& path);

}  // namespace afsmc::certify
