#pragma once
// Certificates about trajectories on the branch-and-bound engine of certify/branch_bound.hpp.
// Evidence ids, in this order:
//   R.reaching   per joint, s_i ṡ_i ≤ −η_i|s_i| where |s_i| ≥ φ_i over the proof region: η_i bracketed,
//                [proven lower, attained] (figures eta_proven.jointN, eta_attained.jointN)
//   R.invariant  B = {|e_i| ≤ ε_i, |s_i| ≤ σ_i} (certify/trajectory_set.hpp) forward invariant: on each face
//                the field points inward (s_i ṡ_i < 0 on |s_i| = σ_i, e_i ė_i < 0 on |e_i| = ε_i), for the
//                largest scale found by bisection; q, q̇, q̈_d range over the region's box
//   R.settling   for initial states in B: the layer is reached by max_i (σ_i − φ_i)/η_i^B (η^B: the
//                sliding condition over B), then |e| decays (certify/settling.hpp) to the band 2·φ/λ_lo
//   R.sampled    the sliding condition over B with the margin the controller's zero-order hold needs
//                (certify/sampled_data.hpp); the largest Ts for which it holds
// Strength::Certified only when every box of every run closed; budget or time cap: INCONCLUSIVE (searched).
// A FAIL at a double point (a face point of B where the field points outward) is Searched.
#include <limits>
#include <string>
#include <vector>

#include "certify/certify.hpp"
#include "certify/settling.hpp"
#include "certify/trajectory_set.hpp"

namespace afsmc::certify {

struct TrajectorySets {
  std::vector<Evidence> evidence;            // R.reaching, R.invariant, R.settling, R.sampled
  bool set_certified = false;                // R.invariant PASS, certified
  TrajectorySet set;                         // the largest certified set (scale 0 when none)
  SettlingInputs settling;                   // η over B, φ, λ_lo (η NaN when not certified)
  Vec3<double> band = Vec3<double>::Zero();  // the settling band of R.settling
  double settling_bound = 0.0;               // sup over B of the settling-time bound [s] (+inf/NaN when none)
};

struct TrajectoryOptions {
  int bisection_steps = 4;    // scale bisections between 1 and largest_scale (each: 9 face runs)
  double sample_time = 1e-3;  // the controller's Ts (R.sampled)
  bool continuous = false;    // the controller has no hold (R.sampled then needs no margin)
};

// Throws InputError (validate) for a budget out of range. `progress`: the certificate being made; `boxes`: the
// boxes of each branch-and-bound run (both may be empty; neither changes a result).
// `ledger`: a campaign shared by N shards (certify/shared_run.hpp); while any of its runs is pending the
// evidence is incomplete (each step that depends on a pending run is not walked) and only the ledger's new
// entries count.
// `recorder`: every run's proof log under its certificate (certify/proof_log.hpp; R.invariant's scale attempts
// under "R.invariant@<scale>", the certified one also under "R.invariant").
TrajectorySets certify_trajectory_sets(const proofs::ProofSystem& sys, const CertifyConfig& config,
                                       const Progress& progress = {}, const TrajectoryOptions& options = {},
                                       const ProgressFn& boxes = {}, proofs::SearchLedger* ledger = nullptr,
                                       ProofRecorder* recorder = nullptr);

// R.invariant for one given set: the 9 face runs (s-face per joint, e-faces ± per joint); `boxes` as above.
Evidence invariance_certificate(const proofs::ProofSystem& sys, const CertifyConfig& config, const TrajectorySet& set,
                                const ProgressFn& boxes = {}, proofs::SearchLedger* ledger = nullptr,
                                ProofRecorder* recorder = nullptr, const std::string& section = "R.invariant");

// R.settling for a certified set B: η_i^B bracketed over B's covering box, then the bounds of settling.hpp.
// `context`: what the bound is compared with, for the note; `bound` receives η^B, the band and the bound.
struct SettlingBound {
  SettlingInputs inputs;
  Vec3<double> band = Vec3<double>::Zero();
  double bound = std::numeric_limits<double>::quiet_NaN();  // sup over B [s]; NaN when not certified
};
Evidence settling_certificate(const proofs::ProofSystem& sys, const CertifyConfig& config, const TrajectorySet& set,
                              const std::string& context, SettlingBound& bound, const ProgressFn& boxes = {},
                              proofs::SearchLedger* ledger = nullptr, ProofRecorder* recorder = nullptr);

// The proof recorder's section of R.invariant's attempt at `scale` (the certificate is the attempt whose scale
// its figure "scale" names).
std::string invariance_section(double scale);

}  // namespace afsmc::certify
