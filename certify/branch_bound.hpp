#pragma once
// Interval branch-and-bound over a box for sup f over box ∩ D (D: a constraint set the problem decides per
// box, e.g. "outside the boundary layer").
//
//   below c:  CERTIFIED when every leaf's enclosure is < c (or the leaf provably misses D); FAIL at a point
//             of D where f ≥ c in double (then a box around it is sought whose enclosure is ≥ c: a
//             certified violation); FAIL with a box that lies in D and whose enclosure is entirely ≥ c;
//             otherwise, at the budget, INCONCLUSIVE with the proven upper bound and the volume fraction
//             closed.
//   sup:      the bracket [best value attained at a point of D, proven upper bound], best-first on the upper
//             bound, until its relative width is within the tolerance or the budget ends.
//
// Order: a sup best-first (largest bound first); below a threshold the largest boxes first (all must close,
// and at a given budget this closes the most volume).
// Determinism: boxes are taken from the work list in rounds of a fixed size, in that order (ties by id),
// enclosed in parallel into their own slots, then processed in that order; so the result does not depend
// on the thread count. The budget counts enclosures. A wall-clock cap, when set, can only end a run early
// as INCONCLUSIVE (flagged `time_capped`), never change a verdict reached within it.
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "certify/box.hpp"
#include "certify/proof_log.hpp"
#include "common/progress.hpp"

namespace afsmc::proofs {
class SearchLedger;
}

namespace afsmc::certify {

enum class Domain { Outside, Partial, Inside };  // the box against the constraint set D

// What a problem says about one box.
struct BoxEnclosure {
  bool ok = false;  // every enclosure finite (the model could be evaluated on the whole box)
  Domain domain = Domain::Inside;
  Interval value{0.0};  // encloses f over the box (over box ∩ D at least)
  // Encloses ∂f/∂x_j over the box (empty: none); used for monotonicity. Only when domain == Inside.
  std::vector<Interval> gradient;
  std::vector<double> smear;  // split score per variable (e.g. |∂f/∂x_j| w_j); empty: widest side
  int split_first = -1;       // a variable to split before the smear decides (sign of s, bands)
  double split_at = std::numeric_limits<double>::quiet_NaN();  // where to cut split_first (NaN: midpoint)
};

struct PointValue {
  bool ok = false;         // evaluable in double
  bool in_domain = false;  // the point lies in D
  double value = std::numeric_limits<double>::quiet_NaN();
};

struct Problem {
  std::string name;
  Box box;
  // The values the problem is built from besides the study (joint, thresholds, proven constants, ...): with
  // the name and the box they identify a run in a shared campaign (certify/shared_run.hpp), so a problem
  // built from other values is never taken for this one.
  std::vector<double> inputs;
  std::function<BoxEnclosure(const Box&)> enclose;              // thread-safe
  std::function<PointValue(const std::vector<double>&)> point;  // thread-safe
  Definition definition;  // what f is, for a proof log's checker (certify/proof_log.hpp)
  // A box with some variables fixed at the centre of `covers` (where f hardly depends on them), f varying by at
  // most `slack` along them: a bound over `box` plus `slack` holds over `covers` (empty: covers = box).
  std::optional<Box> covers;
  double slack = 0.0;
};

struct Budget {
  std::size_t max_boxes = 100000;  // enclosures evaluated
  double max_seconds = 0.0;        // wall-clock cap (0: none); reaching it makes the result INCONCLUSIVE
  int threads = 1;                 // ≥ 1
  std::size_t round = 64;          // boxes per deterministic round
  bool monotonicity = true;        // fix a variable at its worst end where ∂f/∂x_j has one sign
  ProgressFn progress;             // after each round: boxes enclosed / max_boxes, at the end boxes / boxes
                                   // (may be empty; never a result)
  // A campaign shared by N processes in rounds (certify/shared_run.hpp): runs are taken from it or computed
  // as this shard's share; null: every run computed here.
  proofs::SearchLedger* ledger = nullptr;
  // The box cut into this many pieces (pieces_of), each run on its own with this budget (up to `pieces`
  // times the work of one run, for as many processes to share), the results combined: below c, CERTIFIED
  // when every piece is, FAIL as the first failing piece (in piece order); sup, the bracket [max attained,
  // max proven upper], closed when within the tolerance of the best value attained (or the floor). 1: one
  // run over the box.
  std::size_t pieces = 1;
  // Proof logs (certify/proof_log.hpp): every run's tree goes to `recorder` under `certificate`, with its
  // `role`; null: none kept. Only for one-piece runs computed here (not from a ledger).
  ProofRecorder* recorder = nullptr;
  std::string certificate, role;
};

// `b` recording under `certificate` (and `role`) when it has a recorder.
inline Budget recording(Budget b, std::string certificate, std::string role = "") {
  b.certificate = std::move(certificate);
  b.role = std::move(role);
  return b;
}
inline Budget with_role(Budget b, std::string role) {
  b.role = std::move(role);
  return b;
}

enum class Outcome {
  Certified,       // below: every leaf closed; sup: bracket within the tolerance
  Counterexample,  // below: a point of D with f ≥ c (double)
  ViolationBox,    // below: a box in D whose enclosure is ≥ c everywhere (certified violation)
  Inconclusive     // budget, time cap, or a box that could not be evaluated or split
};
const char* to_string(Outcome o);

struct Result {
  Outcome outcome = Outcome::Inconclusive;
  double upper = std::numeric_limits<double>::infinity();      // proven: sup over box ∩ D ≤ upper
  double attained = -std::numeric_limits<double>::infinity();  // f at best_point (a point of D), double
  std::vector<double> best_point;      // where `attained` was reached (empty: no point of D evaluated)
  std::vector<double> counterexample;  // Counterexample / ViolationBox: the point
  std::optional<Box> violation_box;    // ViolationBox: the box
  double proven_fraction = 0.0;        // volume fraction of the box closed (below mode; 1 when certified)
  std::size_t boxes = 0;               // enclosures evaluated
  std::size_t open_boxes = 0;          // leaves left open at the end
  std::size_t unevaluable_boxes = 0;   // leaves whose enclosure was not finite and could not be split
  bool time_capped = false;
  bool budget_exhausted = false;
  // With Budget::ledger: the run is not known yet (another shard's or a later round's); every figure NaN.
  bool pending = false;
  double seconds = 0.0;  // wall clock (not part of the verdict)
};

// Proves sup over box ∩ D of f < c.
Result prove_below(const Problem& p, double c, const Budget& b);
// Brackets sup over box ∩ D of f to a relative width `tolerance` ((upper − attained) ≤ tolerance·|attained|).
// `floor`: a value known to be attained elsewhere (e.g. by a search, or by another part of a max); boxes
// whose bound is within the tolerance of it are not refined. It never enters `upper`, which stays the
// maximum of the leaves' proven bounds; Result::attained is this run's own.
Result bracket_sup(const Problem& p, double tolerance, const Budget& b,
                   double floor = -std::numeric_limits<double>::infinity());

// (upper − attained)/|attained| (infinite when nothing was attained or attained is 0).
double relative_width(double attained, double upper);

// The box cut into n pieces: breadth-first, each piece halved across its widest side relative to the box's
// (the lowest index on ties; zero-width sides never), in that order; fewer when no side can be cut.
std::vector<Box> pieces_of(const Box& box, std::size_t n);

}  // namespace afsmc::certify
