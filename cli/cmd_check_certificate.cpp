// afsmc check-certificate FILE...: re-verifies proof logs (afsmc prove --certificates DIR) on Arb ball
// arithmetic, independently of the branch-and-bound that wrote them (check/README.md). Exit 0 when every
// certificate holds, 1 when one does not (its leaf, figure or premise named), 2 for a malformed file or a
// file of another format version, 4 when a file cannot be read.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "check/checker.hpp"
#include "cli/command.hpp"
#include "cli/common_options.hpp"
#include "cli/parse_vector.hpp"
#include "common/errors.hpp"

namespace afsmc::cli {
namespace {

struct CheckCertificateOptions {
  std::vector<std::string> files;
  std::optional<std::string> threads;
};

int run_check_certificate(const CheckCertificateOptions& o) {
  if (o.files.empty()) throw InputError("FILE", "name at least one proof log (afsmc prove --certificates DIR)");
  for (const std::string& f : o.files)
    if (f.empty()) throw InputError("FILE", "an empty file name");
  check::CheckOptions options;
  options.threads = recheck_threads(parse_threads(o.threads));
  const std::vector<check::CertificateCheck> checks = check::check_files(o.files, options);
  std::cout << check::report_text(checks);
  const int rc = check::exit_code(checks);
  std::cout << "afsmc check-certificate: " << (rc == 0 ? "every certificate holds" : "NOT every certificate holds")
            << " (" << checks.size() << " files)\n";
  return rc;
}

}  // namespace

void add_check_certificate_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_command(
      app, action, "check-certificate",
      "Re-verify proof logs (afsmc prove --certificates DIR) on Arb ball arithmetic, without the branch-and-bound: "
      "exit 0 all hold, 1 one does not, 2 a malformed file",
      run_check_certificate);
  sub->add_option("FILE", opts->files,
                  "proof logs DIR/<id>.json (the certificates a file rests on must be among them)");
  add_threads_option(*sub, opts->threads);
}

}  // namespace afsmc::cli
