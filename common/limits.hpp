#pragma once
// Sizes the tools refuse to go beyond, checked where the input is read (the message names the key or
// option). Each bounds memory that is reserved up front; none is near what a real study needs.
#include <cstddef>

namespace afsmc::limits {

// Samples of one closed-loop run, duration / sample_time: the series is kept (≈ 232 bytes a sample), six
// runs at a time in a report. 1000 s at the paper's 1 ms.
inline constexpr long kMaxSamplesPerRun = 1'000'000;
// Random points of a structural-check box (proof.samples, `afsmc model --box --samples`): ≈ 100 bytes each.
inline constexpr long kMaxBoxSamples = 1'000'000;
// Monte Carlo runs of one campaign (a result of ≈ 600 bytes each is kept per run).
inline constexpr long kMaxMonteCarloRuns = 100'000;
// A configuration or baseline file: the shipped ones are a few kilobytes.
inline constexpr std::size_t kMaxInputFileBytes = 1u << 20;
// Parts of a dotted key or table header, and nesting of arrays and inline tables, in a TOML file. The
// schema is three levels deep; the TOML library recurses once per level and has no limit of its own.
inline constexpr int kMaxTomlKeyParts = 16;
inline constexpr int kMaxTomlNesting = 16;

}  // namespace afsmc::limits
