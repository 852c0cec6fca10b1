#pragma once
// The harmless side of the sensitivity campaign: controller changes that keep tracking and the stability
// argument, which the gate must accept (a gate that rejects a gain increase is switched off). The set is
// fixed by ranges, independently of the gate it measures, not case by case:
//   gains K up to 2x (uniform x1.5, x2, and a seeded factor in [1, 2) per joint): (10) only gains margin
//     on its left side, and beta2's growth with K is what the obligations measure;
//   boundary layer phi x [0.8, 1.5];
//   singletons pulled towards the middle one (the paper's example [4.5, 6.5, 8, 9.5, 11], and a seeded
//     common factor in [0.8, 1]): every slope of lambda shrinks, so beta2 cannot grow;
//   Gaussian width in [0.22, 0.3], e_universe x [1, 1.25] (flatter in e), ed_universe x [0.8, 1.25], at
//     the range ends and once drawn together;
//   sample time 0.8 ms and 1.1 ms (R.sampled certifies the default study up to 1.154 ms);
//   the comparison baselines' gains (the controller under test untouched).
// Seeded draws use derive_seed(seed, 100 + k): the faults' streams are untouched.
#include <cstdint>
#include <vector>

#include "sensitivity/faults.hpp"

namespace afsmc::sensitivity {

std::vector<Fault> harmless_changes(const study::Study& base, std::uint64_t seed);

}  // namespace afsmc::sensitivity
