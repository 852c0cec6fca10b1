#pragma once
// A study as every command reads it: study::load_study_or_default, with the ids of [gate] require_certified
// checked against the certificate registry (study/ is data only and does not know the registry).
#include <string>

#include "certify/certificate_registry.hpp"
#include "study/load.hpp"

namespace afsmc::cli {

inline study::Study load_study(const std::string& config) {
  return study::load_study_or_default(config, [](const study::Study& s) {
    certify::validate_certificate_ids(s.gate.require_certified, "gate.require_certified");
  });
}

}  // namespace afsmc::cli
