#include "campaign/proof_logs.hpp"

#include <filesystem>
#include <system_error>

#include "campaign/provenance.hpp"
#include "certify/reaching.hpp"
#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "common/file_io.hpp"
#include "common/text_format.hpp"
#include "study/load.hpp"

namespace afsmc::campaign {

namespace {

double log_figure(const Evidence& e, const std::string& key) {
  const auto it = e.figures.find(key);
  return it == e.figures.end() ? std::nan("") : it->second;
}

}  // namespace

std::vector<std::string> certificate_uses(const Evidence& c) {
  if (c.id == "C.O9.bound" || c.id == "C.O10.adequacy") return {"C.O5.mu", "C.O9.beta1", "C.O9.beta2"};
  if (c.id == "C.O9.bound.robust") return {"C.O5.mu", "C.O9.beta1", "C.O9.beta2", "C.O9.force"};
  if (c.id == "C.O10.adequacy.robust") return {"C.O5.mu", "C.O9.beta1", "C.O9.beta2"};
  if (c.id == "C.O10.decrease" && log_figure(c, "composition") == 1.0)
    return log_figure(c, "composition.robust") == 1.0
               ? std::vector<std::string>{"C.O9.bound.robust", "C.O10.adequacy.robust"}
               : std::vector<std::string>{"C.O9.bound", "C.O10.adequacy"};
  if (c.id == "R.settling") return {"R.invariant"};
  if (c.id == "R.sampled") return {"R.invariant", "R.settling"};
  return {};
}

certify::CertificateFile proof_log_of(const study::Study& s, const Evidence& c, const certify::ProofRecorder& rec) {
  certify::CertificateFile f;
  f.certificate = c.id;
  f.afsmc_version = afsmc_version();
  f.study = study::to_toml(s);
  f.config_hash = fnv1a64_hex(f.study);
  f.evidence = evidence_lossless(c);
  f.uses = certificate_uses(c);
  // R.invariant's runs are those of the attempt at the scale it certifies (certify/reaching.hpp).
  const double scale = log_figure(c, "scale");
  f.runs = rec.runs_of(c.id == "R.invariant" && std::isfinite(scale) ? certify::invariance_section(scale) : c.id);
  return f;
}

std::vector<std::pair<std::string, std::string>> proof_log_files(const std::string& dir, const study::Study& s,
                                                                 const std::vector<Evidence>& certificates,
                                                                 const certify::ProofRecorder& recorder) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const Evidence& c : certificates)
    files.emplace_back((std::filesystem::path(dir) / (c.id + ".json")).string(),
                       to_json(proof_log_of(s, c, recorder)).dump() + "\n");
  return files;
}

std::vector<std::string> write_proof_logs(const std::string& dir, const study::Study& s,
                                          const std::vector<Evidence>& certificates,
                                          const certify::ProofRecorder& recorder) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError("cannot create directory '" + dir + "': " + ec.message());
  const auto files = proof_log_files(dir, s, certificates, recorder);
  write_files_atomically(files);
  std::vector<std::string> paths;
  for (const auto& f : files) paths.push_back(f.first);
  return paths;
}

}  // namespace afsmc::campaign
