#pragma once
// Certified verdicts of the Section 4 claims on an enclosed run (enclose/sampled_enclosure.hpp): the same
// metrics as simulation/metrics.hpp (2 % settling, overshoot in % of the step, mean |e| over the last 10 %,
// peak |τ|), each bracketed by the enclosure's bounds, so a claim is PASS or FAIL *certified* where the
// bracket decides it and INCONCLUSIVE where it straddles the threshold or the enclosure stopped early.
#include <string>
#include <vector>

#include "certify/trajectory_set.hpp"
#include "common/evidence.hpp"
#include "enclose/sampled_enclosure.hpp"
#include "proofs/region.hpp"

namespace afsmc::enclose {

// Per joint: the paper's claims (one number for every joint) or a scenario's requirements ([requirements]).
struct ClaimThresholds {
  Vec3<double> settling_limit{0.5, 0.5, 0.5};       // [s] "errors approaching zero in under 0.5 seconds"
  Vec3<double> overshoot_limit_pct{0.1, 0.1, 0.1};  // "There is no overshoot" (numerical floor, % of the step)
  Vec3<double> error_bound{1e-3, 1e-3, 1e-3};       // "low error": mean |e_i| over the last 10 % ≤ this
  Vec3<double> peak_torque{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity()};  // requirements.peak_torque
};

// The certified set B the enclosure may meet, with whether its certificates cover this run (R.invariant and
// R.sampled certified for the region, and the run inside their scope: reference at rest, plant, f_ext).
struct SetToMeet {
  bool applies = false;
  std::string why_not;         // when !applies
  certify::TrajectorySet set;  // B = {|e_i| ≤ ε_i, |s_i| ≤ σ_i}
  IVec6 region_box;            // the region's q and q̇ bounds, which B's certificates also assume
};

// B and whether its certificates cover a run with these options: R.invariant and R.sampled certified on
// `region`, a reference at rest, the run's |f_ext| and parameter box within the region's.
SetToMeet set_to_meet(const certify::TrajectorySet& set, bool invariant_certified, bool sampled_certified,
                      const proofs::Region& region, const LoopSpec& loop, const EnclosureOptions& o);

// `scope`: the sentence saying what the enclosure covers (enclosure_scope).
// `paper_items`: the paper's items the run stands for (its Section 4 figures), carried by the evidence of the
// claims (settling, overshoot, final error), not by the enclosure's own, the torque's or B's; `equation`
// names them in text (the scenario's figures).
std::vector<Evidence> judge_enclosed_run(const EnclosureResult& run, const LoopSpec& loop, const ClaimThresholds& c,
                                         const SetToMeet& b, const std::string& scope,
                                         const PaperItems& paper_items = {}, const std::string& equation = "Section 4");

std::string enclosure_scope(const LoopSpec& loop, const EnclosureOptions& o);

// Per joint [certified lower, certified upper] of the 2 % settling time (+inf upper: not certified to settle).
struct Bracket {
  double lo = 0.0, hi = 0.0;
};
Bracket settling_bracket(const EnclosureResult& run, const LoopSpec& loop, int joint);

}  // namespace afsmc::enclose
