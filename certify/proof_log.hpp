#pragma once
// Proof logs: what a branch-and-bound run proved, as data an independent checker re-verifies (check/).
// A run's log is its search tree: the root box, every cut (variable and cut point: the two children are
// the halves, sharing the cut, so the leaves tile the root by construction), and every leaf with what the
// run claims on it:
//   closed   f ≤ bound over the leaf (∩ D for problems over a domain); with a `face` when the engine shrank
//            the leaf to a face first (∂f/∂x_j of one sign over the leaf: the sup lies on that face; a split
//            node may carry one too, and its halves are then halves of the face),
//   outside  the leaf misses the domain D,
//   open     the run stopped before deciding the leaf; `bound` is the best the run knows for it (the
//            enclosure of the leaf or of its parent), +inf when nothing is known.
// A run below a threshold c is certified only when every leaf is closed below c or outside D; a sup's
// proven upper end is the largest bound of its leaves. The checker recomputes both from the leaves.
// Written for unsharded runs only (a shared campaign's runs come from other processes without their trees).
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "certify/box.hpp"

namespace afsmc::certify {

// What a problem's function is, for the checker to rebuild it from the study alone: a kind and the numbers
// it is built from (certify/problems*.hpp set them; check/definitions.hpp reads them).
struct Definition {
  std::string kind;
  std::vector<double> params;
};

struct TreeNode {
  // Missing: read from a file whose tree ends before a split's child (a gap in the cover; never written).
  enum class Kind { Split, Closed, Outside, Open, Missing };
  Kind kind = Kind::Open;
  int variable = -1;  // Split: the variable cut, at `at`; children `left` (≤ at) and `right` (≥ at)
  double at = 0.0;
  int left = -1, right = -1;
  double bound = std::numeric_limits<double>::infinity();  // Closed, Open
  // Closed, Outside, Split: variables the engine fixed at their upper (+j+1) or lower (−j−1) end first
  // (monotonicity: ∂f/∂x_j of one sign over the node, which lies inside D); a Split's halves are then
  // halves of that face, not of the node's box.
  std::vector<int> face;
};

struct RunLog {
  std::string role;     // what the run is for within its certificate ("bracket", "face s_1", ...)
  std::string problem;  // Problem::name
  Definition definition;
  bool below = false;  // below a threshold (else a sup)
  double threshold = std::numeric_limits<double>::quiet_NaN();
  double tolerance = std::numeric_limits<double>::quiet_NaN();
  double floor = -std::numeric_limits<double>::infinity();
  Box root;
  // What the run's claim covers: `root`, or a larger box whose other variables `root` fixes at its centre, the
  // claim then being f ≤ (the run's bound) + slack over it (certify/branch_bound.hpp Problem::covers).
  Box covers;
  double slack = 0.0;
  std::vector<TreeNode> nodes;  // nodes[0] is the root
  // The run's result as the engine reported it (the checker recomputes and compares).
  std::string outcome;
  double upper = std::numeric_limits<double>::infinity();
  double attained = -std::numeric_limits<double>::infinity();
  std::vector<double> best_point, counterexample;
  std::vector<double> violation_lo, violation_hi;
  std::size_t boxes = 0;
};

// Collects the logs of every run made with a Budget that points to it (Budget::recorder), under the
// certificate the budget names (Budget::certificate). Thread-safe: the C.* and R.* certificates may be made
// in parallel threads; within one certificate the runs are sequential, so each list is in run order.
class ProofRecorder {
 public:
  struct Section {
    std::string certificate;
    std::vector<RunLog> runs;
  };
  void add(const std::string& certificate, RunLog log);
  // The runs of `certificate` (empty when it made none).
  std::vector<RunLog> runs_of(const std::string& certificate) const;
  std::vector<Section> sections() const;

 private:
  mutable std::mutex mutex_;
  std::vector<Section> sections_;
};

}  // namespace afsmc::certify
