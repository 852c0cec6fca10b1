#pragma once
// What each certificate claims and how the checker re-derives it from its proof log (check/README.md). A rule
// rebuilds, from the study alone, the boxes its runs must cover and the functions they bound; re-verifies every
// run (check/verify_run.hpp); and recomputes every figure the certificate states from the leaves' proven bounds
// and from the figures of the certificates it uses (themselves re-checked first) — never from what the
// engine reported. A composition (C.O9.bound from the constants, C.O10.decrease from (9) and (10), the
// relaxation of (10) in s) is a lemma the checker trusts (stated there); its premises and numbers are
// re-derived.
#include <map>
#include <string>
#include <vector>

#include "certify/proof_log_json.hpp"
#include "check/verify_run.hpp"
#include "common/enum_names.hpp"

namespace afsmc::check {

enum class Finding {
  Holds,      // every claim of the certificate re-proven
  Fails,      // a claim is not supported: a leaf, a figure, a premise, a constant
  Unchecked,  // this checker has no rule for the certificate (said, never a pass)
};
inline constexpr EnumNames<Finding, 3> kFindingNames{
    {{Finding::Holds, "HOLDS"}, {Finding::Fails, "FAILS"}, {Finding::Unchecked, "UNCHECKED"}}};
static_assert(names_in_order(kFindingNames));
inline const char* to_string(Finding f) { return name_in(kFindingNames, f, "FAILS"); }

// What a re-checked certificate established, for the certificates that use it.
struct Established {
  bool holds = false;
  std::string study_hash;                 // the config_hash of its file: only the same study's figures are used
  std::map<std::string, double> figures;  // re-derived: "upper", "eta.joint1", "scale", ...
};

struct CertificateCheck {
  std::string id, file;
  Finding finding = Finding::Fails;
  std::string claim;                  // what the file claims, in a line
  std::vector<std::string> problems;  // each reason it does not hold (a leaf with its box and values, ...)
  std::vector<std::string> notes;     // what was re-derived
  Established established;
  std::size_t runs = 0, leaves = 0, evaluations = 0, subdivided = 0;
  double seconds = 0.0;
};

// The certificates a rule needs re-checked first (by id).
std::vector<std::string> rule_inputs(const certify::CertificateFile& f);

CertificateCheck check_certificate(const certify::CertificateFile& f, const std::map<std::string, Established>& inputs,
                                   const CheckOptions& options);

}  // namespace afsmc::check
