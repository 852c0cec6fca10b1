#pragma once
// The proof logs an unsharded `afsmc report` writes beside its report (DIR/certificates/<id>.json), each
// re-checked by the independent checker (check/README.md) unless told not to, and their citation
// DIR/proof-logs.md: the file, the FNV-1a 64 hash of its bytes, the claim and the checker's finding. Kept apart
// from stability.md, as timings.md is: stability.md's bytes are the campaign's, the same when it was computed
// in shards, whose runs leave no trees to log.
#include <cstddef>
#include <string>
#include <vector>

#include "certify/proof_log.hpp"
#include "common/evidence.hpp"
#include "gate/gate.hpp"
#include "study/study.hpp"

namespace afsmc::gate {

struct ProofLogCitation {
  std::string id;
  std::string file;     // relative to the report's directory
  std::string hash;     // FNV-1a 64 of the file's bytes (identifies them; not a signature)
  std::string claimed;  // "PASS certified", ...
  std::string finding;  // the checker's: "HOLDS", "FAILS", "UNCHECKED"; "not re-checked" when not asked
  std::size_t runs = 0, leaves = 0, subdivided = 0;
  std::vector<std::string> problems;
};

struct ProofLogCheck {
  bool rechecked = false;
  std::string prefix;  // the files' directory as the citation names it ("certificates/", "")
  std::vector<ProofLogCitation> citations;
  double seconds = 0.0;  // the checker's wall time (timings only)
  // Every file re-checked and found to hold.
  bool all_hold() const;
};

// Where the logs and their citation go: `logs_dir`/<id>.json, `citation` (Markdown), the files named in it
// as `prefix`<id>.json (relative to the citation's directory).
struct ProofLogPlace {
  std::string logs_dir, citation, prefix;
};
// A report's: DIR/certificates/<id>.json, DIR/proof-logs.md.
ProofLogPlace report_proof_logs(const std::string& report_dir);

// Writes the proof log of every certificate, re-checks them (`recheck`, on `threads` threads) and writes the
// citation. IoError when a file cannot be written.
ProofLogCheck write_checked_proof_logs(const ProofLogPlace& place, const study::Study& s,
                                       const std::vector<Evidence>& certificates,
                                       const certify::ProofRecorder& recorder, bool recheck, int threads);

// The citation: one row per certificate, then each problem the checker found.
std::string proof_logs_markdown(const ProofLogCheck& c, const std::string& config_hash);

// The full gate's case of the re-check (`afsmc gate --certificates DIR`): PASS when every log holds, else FAIL
// naming the first that does not (an empty list fails too).
GateCase proof_log_gate_case(const ProofLogCheck& c, const std::string& dir);

}  // namespace afsmc::gate
