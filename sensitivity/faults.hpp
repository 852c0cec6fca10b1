#pragma once
// The seeded controller faults of the sensitivity campaign, each a configuration change to a study (what a
// mistaken pull request could do to a controller), with what it breaks and what the gate is expected to do.
// The same base study and seed give the same faults (the seeded ones draw from derive_seed(seed, k)).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sensitivity/staged_gate.hpp"
#include "study/study.hpp"

namespace afsmc::sensitivity {

struct Fault {
  std::string id;      // "K.scaled_down", ...; "none" for the unmodified study
  std::string change;  // the configuration change, as keys and values
  std::string breaks;  // what it breaks: tracking, the stability argument, ...; "" for the unmodified study
  // The stage expected to reject it (the test requires rejection at that stage or earlier); nullopt for
  // the unmodified study (expected to pass) and for a documented limit.
  std::optional<Stage> expected_stage;
  std::string limit;      // a documented limit: why the gate without a baseline is not required to reject it
  bool harmless = false;  // a change that keeps tracking and the stability argument: must be accepted
  study::Study study;     // the faulted study
  bool control() const { return id == "none"; }
  // Must the gate accept it (the unmodified study and every harmless change)?
  bool must_pass() const { return control() || harmless; }
};

// The unmodified study first, then every fault, in a fixed order.
std::vector<Fault> fault_campaign(const study::Study& base, std::uint64_t seed);

}  // namespace afsmc::sensitivity
