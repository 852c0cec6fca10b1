#pragma once
// Re-verification of one branch-and-bound run's proof log (certify/proof_log.hpp) by the checker's own
// evaluation of its function (check/definitions.hpp): the tree's boxes are rebuilt from the root and the
// cuts (so the leaves tile the root, with no gap and no box outside it), and each leaf is proven again to
// miss D (outside) or to have f ≤ the run's proven upper end, the largest bound its leaves claim (closed and
// open alike), which is what the certificate rests on. Below a threshold every closed leaf's bound must be
// below it, strictly, and no leaf may be open. Where
// the checker's enclosure of a leaf is not tight enough it subdivides the leaf itself; where the engine
// shrank a leaf to a face it re-proves the monotonicity over the leaf before using the face. Nothing of the
// branch-and-bound or of its interval type is called.
#include <cstddef>
#include <string>
#include <vector>

#include "certify/proof_log.hpp"
#include "check/definitions.hpp"

namespace afsmc::check {

struct CheckOptions {
  int threads = 1;                // leaves re-verified in parallel (results do not depend on it)
  int max_parts_per_leaf = 256;   // subdivisions of one leaf before it counts as not re-proven
  std::size_t max_failures = 20;  // leaves found not re-proven before a run's remaining leaves are skipped
  // For tests of the rules alone: each leaf's claim taken as proven instead of re-proven (the tree, its cover
  // and every rule's re-derivation still checked), so that a rule's figures can be tested where re-proving
  // the leaves would take too long. Never set by the command line or the report: a finding made with it rests
  // on the engine's leaves, not on the checker.
  bool trust_leaves_for_rule_tests = false;
};

struct LeafFailure {
  std::size_t node = 0;  // index in the pre-order of the file's tree
  certify::Box box;
  std::string claim;  // "f <= 0.123 over the leaf", "outside D", ...
  std::string found;  // what the checker's enclosure gives
};

struct RunCheck {
  bool well_formed = true;  // the tree, its cuts and the root agree with the run's definition
  std::string problem;      // what is wrong with it
  std::size_t leaves = 0, closed = 0, outside = 0, open = 0;
  std::size_t evaluations = 0, subdivided = 0, monotone = 0;
  std::vector<LeafFailure> failures;  // leaves whose claim the checker could not prove
  // Every leaf's claim re-proven (and, below a threshold, every leaf closed below it or outside D).
  bool all_proven() const { return well_formed && failures.empty(); }
  // The largest bound claimed by a leaf (closed or open; −inf when every leaf misses D), plus the run's slack:
  // a sup's proven upper end over the covered box, once all_proven().
  double upper = -std::numeric_limits<double>::infinity();
  bool certified_below = false;  // below: all_proven, no open leaf and every bound < threshold
  double seconds = 0.0;
};

// `expected_covers`: the box the certificate's rule says the run must cover (compared side by side, exactly,
// with the run's `covers`); the run's root is that box, some variables possibly fixed at its centre, which
// the checker lets span their range again (and adds the run's slack to its claim).
RunCheck verify_run(const certify::RunLog& run, const Function& f, const certify::Box& expected_covers,
                    const CheckOptions& options);

// A box as text for messages.
std::string box_text(const certify::Box& b);

}  // namespace afsmc::check
