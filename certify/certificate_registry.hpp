#pragma once
// The certificates: one entry each, with its id, the equations its evidence checks, the certificates it rests
// on, the systems it applies to and the function that runs it. A new certificate is a file with its run() and
// one line in certificate_registry() (certificate_registry.cpp); `afsmc prove`, the report, the gate's
// require_certified and the proof logs read the ids from here.
#include <string>
#include <string_view>
#include <vector>

#include "certify/certificate_context.hpp"

namespace afsmc::certify {

enum class CertificateFamily {
  Stability,   // the Lyapunov argument's steps over the proof region (certify_obligations)
  Trajectory,  // the trajectory sets R.* (certify_trajectory_sets)
};

struct Certificate {
  std::string id;        // e.g. "C.O5.mu"
  std::string equation;  // the equations its evidence checks, e.g. "eq. (5), (9)"
  CertificateFamily family;
  std::vector<std::string> premises;  // certificates whose results its run uses: run first, and a run of theirs
                                      // still pending in a shared campaign stops the walk here
  std::vector<Evidence> (*run)(const Certificate& self, CertifyContext& context);
  bool (*applies)(const proofs::ProofSystem& sys) = nullptr;  // nullptr: every system of its family
};

// In dependency order (a certificate after its premises); the drivers run them so.
const std::vector<Certificate>& certificate_registry();

// What is wrong with a registry (empty: nothing): an entry without id, equation or run, an id twice, a premise
// not registered before its certificate or of another family. certificate_registry() throws std::logic_error
// on the first.
std::vector<std::string> registry_inconsistencies(const std::vector<Certificate>& registry);

// The entry of `id`, or nullptr.
const Certificate* find_certificate(std::string_view id);

// The ids of a family (or of all), in registry order.
std::vector<std::string> certificate_ids(CertificateFamily family);
std::vector<std::string> all_certificate_ids();

// Each id a registered certificate, none twice; InputError names path[i] and lists the allowed ids.
void validate_certificate_ids(const std::vector<std::string>& ids, const std::string& path);

// Runs the family's certificates that apply to context.sys, in registry order: those in `only` (all when
// empty) and their premises, returning the evidence of those in `only`. A walk stops at a certificate whose
// premise left a run pending (certify/shared_run.hpp). Throws InputError for an id of `only` not in the family.
std::vector<Evidence> run_certificates(CertifyContext& context, CertificateFamily family,
                                       const std::vector<std::string>& only = {});

}  // namespace afsmc::certify
