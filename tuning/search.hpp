#pragma once
// The derivative-free search of `afsmc tune` for one controller kind (settling time is not smooth):
//   1. the study's own point (clamped into the ranges);
//   2. a seeded Latin hypercube of tuning.latin_hypercube points over the unit cube (log-scaled ranges);
//   3. a compass pattern search from the best point so far: poll ±Δ along each coordinate, move to the best
//      improvement, else halve Δ (from 1/8 down to 1/256, then restart from the next-best hypercube point),
//      until tuning.evaluations evaluations in all.
// Deterministic from tuning.seed: each point depends on the seed and the earlier evaluations only, and
// evaluations run in parallel batches whose results are used in their fixed order, so `threads` changes the
// wall time, never the result.
#include <cstdint>
#include <optional>
#include <vector>

#include "tuning/evaluate.hpp"
#include "tuning/parameter_space.hpp"

namespace afsmc::tuning {

struct SearchOptions {
  Requirements requirements;
  int evaluations = 0;  // total budget (from tuning.evaluations unless overridden)
  int latin_hypercube = 0;
  std::uint64_t seed = 0;
  int threads = 0;         // 0 = hardware concurrency
  bool screen_rk4 = true;  // screen with RK4 at one step per sample, verify the best with the study's integrator
  int verify = 3;          // feasible candidates (cheapest first) re-run with the study's integrator
};

SearchOptions search_options(const study::Study& s, const Requirements& req);  // the [tuning] budget and seed

struct SearchResult {
  ParameterSpace space;
  std::vector<Evaluation> evaluations;  // in the order evaluated (the screening runs)
  int feasible = 0, infeasible = 0, unknown = 0;
  // The cheapest feasible screening evaluation that the study's integrator confirmed, and its verification run;
  // empty when none was found or none confirmed.
  std::optional<int> best;
  std::optional<Evaluation> best_verified;
  int verifications = 0, verification_failures = 0;  // candidates re-run, and those the re-run did not confirm
  std::optional<int> closest;                        // without a feasible one: the least cost (the least violation)
  std::uint64_t seed = 0;
};

// Evaluates `points` (unit coordinates) in parallel; results in the order of `points`.
std::vector<Evaluation> evaluate_batch(const study::Study& base, const ParameterSpace& space,
                                       const std::vector<std::vector<double>>& points, const std::string& stage,
                                       const Requirements& req, bool screen_rk4, int threads);

// Throws InputError for a study the components refuse (validated first).
SearchResult search(const study::Study& s, control::ControllerKind kind, const SearchOptions& o);

}  // namespace afsmc::tuning
