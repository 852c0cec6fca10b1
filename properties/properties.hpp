#pragma once
// The property-based suite: every property of every layer for one configuration, and running
// them into Evidence. Layers and ids:
//   P.model.*     structural identities of the plant model          (model_properties.hpp)
//   P.fuzzy.*     the λ tuner of eq. (4)                             (fuzzy_properties.hpp)
//   P.law.*       eqs. (8)-(10) at random points of the region       (law_properties.hpp)
//   P.loop.*      closed-loop simulations on short horizons          (loop_properties.hpp)
//   P.numerics.*  CVODE against fixed-step RK4                       (numerics_properties.hpp)
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/evidence.hpp"
#include "properties/property.hpp"
#include "properties/suite_config.hpp"

namespace afsmc::study {
struct Study;
}

namespace afsmc::properties {

// Every property for the configuration, in layer order.
std::vector<Property> make_suite(const SuiteConfig& c);

// The ids of the suite, for --only and error messages.
std::vector<std::string> property_ids(const std::vector<Property>& suite);

// Runs the selected properties (all when `only` is empty; InputError on field "--only" for an id that is
// not in the suite) with `cases` cases each (InputError on "--cases" unless ≥ 1). Deterministic.
struct SuiteRun {
  std::vector<Property> properties;  // those that ran, in order
  std::vector<PropertyRun> runs;     // one per property
  std::vector<Evidence> evidence;    // one per property
};
// `progress` (optional) is told which property starts, e.g. for a terminal status line (one call at a
// time, `index` counting the starts). `threads` properties run at once (0 = hardware concurrency;
// InputError on "--threads" below 0); the results do not depend on it.
using SuiteProgress = std::function<void(std::size_t index, std::size_t count, const std::string& id)>;
SuiteRun run_suite(const SuiteConfig& c, int cases, std::uint64_t seed, const std::vector<std::string>& only = {},
                   const SuiteProgress& progress = {}, int threads = 0);

// The verdict of the gating properties (Property::gating): the suite's verdict, `afsmc check`'s exit code.
Verdict suite_verdict(const SuiteRun& run);

// The suite of a study as Evidence (ids "P.<layer>.<name>"), for reports: the gating properties and the
// paper's comparison claims apart.
struct SuiteEvidence {
  std::vector<Evidence> gating, claims;
};
SuiteEvidence run_property_suite(const study::Study& s, int cases, std::uint64_t seed, int threads = 0,
                                 const SuiteProgress& progress = {});

}  // namespace afsmc::properties
