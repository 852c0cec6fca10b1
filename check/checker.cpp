#include "check/checker.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "common/errors.hpp"
#include "common/file_io.hpp"
#include "common/json_input.hpp"

namespace afsmc::check {

std::vector<CertificateCheck> check_files(const std::vector<std::string>& paths, const CheckOptions& options) {
  std::vector<certify::CertificateFile> files;
  for (const std::string& path : paths) {
    const nlohmann::json j = read_json_file(path, "proof log", kMaxProofLogBytes, path);
    try {
      files.push_back(certify::certificate_file_from_json(j));
    } catch (const InputError& e) {
      throw InputError(path + ": " + e.field(), e.reason());
    } catch (const nlohmann::json::exception& e) {  // a field of another type: bad input, not exit 70
      throw InputError(path, std::string("a value of another type than expected (") + e.what() + ")");
    }
  }
  return check_logs(files, paths, options);
}

std::vector<CertificateCheck> check_logs(const std::vector<certify::CertificateFile>& files,
                                         const std::vector<std::string>& names, const CheckOptions& options) {
  std::set<std::string> ids;
  for (std::size_t i = 0; i < files.size(); ++i)
    if (!ids.insert(files[i].certificate).second)
      throw InputError(names.at(i), "a second proof log of " + files[i].certificate);
  // Dependency order: a certificate after the ones it rests on (inputs that are not among the files stay
  // missing: the rule then fails, naming them).
  std::vector<CertificateCheck> out(files.size());
  std::vector<bool> done(files.size(), false);
  std::map<std::string, Established> established;
  for (std::size_t pass = 0; pass <= files.size(); ++pass) {
    for (std::size_t i = 0; i < files.size(); ++i) {
      if (done[i]) continue;
      const std::vector<std::string> needs = rule_inputs(files[i]);
      const bool ready = std::all_of(needs.begin(), needs.end(),
                                     [&](const std::string& id) { return established.count(id) || !ids.count(id); });
      if (!ready && pass < files.size()) continue;
      try {
        out[i] = check_certificate(files[i], established, options);
      } catch (const InputError& e) {
        throw InputError(names.at(i) + ": " + e.field(), e.reason());
      }
      out[i].file = names.at(i);
      out[i].established.study_hash = files[i].config_hash;
      established[files[i].certificate] = out[i].established;
      done[i] = true;
    }
  }
  return out;
}

int exit_code(const std::vector<CertificateCheck>& checks) {
  for (const CertificateCheck& c : checks)
    if (c.finding != Finding::Holds) return 1;
  return checks.empty() ? 1 : 0;
}

std::string report_text(const std::vector<CertificateCheck>& checks) {
  std::ostringstream o;
  o.precision(4);
  for (const CertificateCheck& c : checks) {
    o << to_string(c.finding) << "  " << c.id << " (" << c.file << "): " << c.runs << " runs, " << c.leaves
      << " leaves re-proven on Arb balls of " << kPrecision << " bits (" << c.evaluations << " enclosures, "
      << c.subdivided << " subdivisions), " << c.seconds << " s\n";
    o << "    claim: " << c.claim << "\n";
    for (const std::string& n : c.notes) o << "    " << n << "\n";
    for (const std::string& p : c.problems) o << "    problem: " << p << "\n";
  }
  return o.str();
}

}  // namespace afsmc::check
