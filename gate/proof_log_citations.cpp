#include "gate/proof_log_citations.hpp"

#include <chrono>
#include <filesystem>
#include <system_error>

#include "campaign/proof_logs.hpp"
#include "check/checker.hpp"
#include "common/errors.hpp"
#include "common/file_io.hpp"
#include "common/fnv1a.hpp"
#include "common/text_format.hpp"
#include "gate/gate.hpp"
#include "study/load.hpp"

namespace afsmc::gate {

namespace {
// A log that claims nothing certified (a FAIL or INCONCLUSIVE certificate) leaves the checker nothing to re-prove:
// UNCHECKED, and its verdict is the report's and the gate's to judge, not a failed re-check.
bool nothing_to_recheck(const ProofLogCitation& c) { return c.finding == "UNCHECKED" && c.claimed != "PASS certified"; }
}  // namespace

bool ProofLogCheck::all_hold() const {
  if (!rechecked || citations.empty()) return false;
  for (const ProofLogCitation& c : citations)
    if (c.finding != "HOLDS" && !nothing_to_recheck(c)) return false;
  return true;
}

ProofLogPlace report_proof_logs(const std::string& report_dir) {
  namespace fs = std::filesystem;
  return {(fs::path(report_dir) / "certificates").string(), (fs::path(report_dir) / "proof-logs.md").string(),
          "certificates/"};
}

ProofLogCheck write_checked_proof_logs(const ProofLogPlace& place, const study::Study& s,
                                       const std::vector<Evidence>& certificates,
                                       const certify::ProofRecorder& recorder, bool recheck, int threads) {
  const std::string& dir = place.logs_dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError("cannot create directory '" + dir + "': " + ec.message());
  const auto files = campaign::proof_log_files(dir, s, certificates, recorder);
  write_files_atomically(files);
  ProofLogCheck out;
  out.rechecked = recheck;
  out.prefix = place.prefix;
  for (std::size_t i = 0; i < certificates.size(); ++i) {
    ProofLogCitation c;
    c.id = certificates[i].id;
    c.file = place.prefix + c.id + ".json";
    c.hash = fnv1a64_hex(files[i].second);
    c.claimed = std::string(to_string(certificates[i].verdict)) + " " + to_string(certificates[i].strength);
    c.finding = "not re-checked";
    out.citations.push_back(c);
  }
  if (recheck) {
    check::CheckOptions options;
    options.threads = std::max(1, threads);
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::string> paths;
    for (const auto& f : files) paths.push_back(f.first);
    const std::vector<check::CertificateCheck> checks = check::check_files(paths, options);  // read back from disk
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t i = 0; i < checks.size(); ++i) {
      ProofLogCitation& c = out.citations[i];
      c.finding = check::to_string(checks[i].finding);
      c.runs = checks[i].runs;
      c.leaves = checks[i].leaves;
      c.subdivided = checks[i].subdivided;
      c.problems = checks[i].problems;
    }
  }
  write_files_atomically({{place.citation, proof_logs_markdown(out, fnv1a64_hex(study::to_toml(s)))}});
  return out;
}

std::string proof_logs_markdown(const ProofLogCheck& c, const std::string& config_hash) {
  std::string m = "# Proof logs\n\n";
  m += "Each certificate of `stability.md` with the proof log its branch-and-bound runs left: every leaf box and the "
       "bound proven on it (format: check/README.md). Study configuration hash " +
       md_code(config_hash) + ". ";
  m += c.rechecked ? "Each file was re-checked by the independent checker (`afsmc check-certificate`): every leaf "
                     "re-proven on Arb balls of " +
                         std::to_string(check::kPrecision) +
                         " bits with the definitional closed loop, the cover rebuilt, every figure re-derived from "
                         "proven bounds only, the certificates it rests on re-checked first.\n\n"
                   : "**Not re-checked in this run** (`--no-recheck`); re-check with " +
                         md_code("afsmc check-certificate " + c.prefix + "*.json") + ".\n\n";
  m += "| certificate | claimed | proof log | FNV-1a 64 of its bytes | runs | leaves | subdivided | re-checked on Arb "
       "|\n";
  m += "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const ProofLogCitation& x : c.citations) {
    const bool counted = c.rechecked;
    m += "| " + md_code(x.id) + " | " + x.claimed + " | " + md_code(x.file) + " | " + md_code(x.hash) + " | " +
         (counted ? std::to_string(x.runs) : "-") + " | " + (counted ? std::to_string(x.leaves) : "-") + " | " +
         (counted ? std::to_string(x.subdivided) : "-") + " | " + x.finding + " |\n";
  }
  for (const ProofLogCitation& x : c.citations) {
    if (x.problems.empty()) continue;
    m += "\n## " + x.id + (nothing_to_recheck(x) ? ": nothing certified to re-check" : " does not hold") + "\n\n";
    for (const std::string& p : x.problems) m += "- " + md_escape(p) + "\n";
  }
  return m;
}

// The gate case of the proof logs' re-check: PASS when every certificate's log holds.
GateCase proof_log_gate_case(const ProofLogCheck& c, const std::string& dir) {
  GateCase k;
  k.suite = "proof logs";
  k.name = "re-checked on Arb";
  k.strength = "certified (independent checker)";
  k.scope = "each certificate's own region and model";
  std::size_t holding = 0;
  std::string first;
  for (const ProofLogCitation& x : c.citations) {
    if (x.finding == "HOLDS") ++holding;
    else if (first.empty() && !nothing_to_recheck(x))
      first = x.id + " " + x.finding + (x.problems.empty() ? "" : ": " + x.problems.front());
    k.details += x.id + ": " + x.finding + " (" + x.file + ", FNV-1a 64 " + x.hash + ")\n";
    for (const std::string& p : x.problems) k.details += "  " + p + "\n";
  }
  k.verdict = c.all_hold() ? Verdict::Pass : Verdict::Fail;
  k.figure = std::to_string(holding) + " of " + std::to_string(c.citations.size()) + " proof logs in " + dir + " hold" +
             (first.empty() ? "" : "; " + first);
  return k;
}

}  // namespace afsmc::gate
