#pragma once
// Certified margins of the stability chain: how far the study's disturbance bound, its plant
// deviation and its switching gains can move before the chain stops closing, each as a bracket of evaluated
// values (certify/margin_bisection.hpp). The chain closes at a value when, with the study changed to it, the
// decrease is certified by composition ((9) and (10), or (9′) and (10′) where the region has a force) and
// R.reaching, R.invariant, R.settling and R.sampled are certified. A value where it does not close is "not
// closed" — refuted or beyond the budget, the bracket does not say which. Evidence ids:
//   M.disturbance_scale  the largest α with |f_ext| ≤ α × the scenarios' bound, at the study's K and deviation
//   M.deviation          the largest δ of the plant's m1, m2, m3, Iz, at the study's K and |f_ext| bound
//   M.gain_scale         the least κ with K = κ × the study's K, at the scenarios' bound and the deviation
//                        max(study's, gain_deviation)
// Each also brackets every certificate of the chain from the same evaluations (figures certified.<id>,
// open.<id>): those ends are evaluated values too, but were not bisected for that certificate.
#include <string>
#include <vector>

#include "certify/certify.hpp"
#include "certify/reaching.hpp"

namespace afsmc::certify {

struct MarginOptions {
  Vec3<double> disturbance_bound = Vec3<double>::Zero();  // the scenarios' |f_ext| bound: α = 1
  double gain_deviation = 0.1;                            // M.gain_scale's deviation (at least)
  int expansions = 3;                                     // factor-2 moves from the start, per margin
  int bisections = 3;                                     // midpoints once both ends are found
  std::vector<std::string> only;                          // margin ids; empty: all three
};

// The ids above, in order.
const std::vector<std::string>& margin_ids();
// The certificates whose certified PASS makes the chain close (C.O10.decrease by composition only).
const std::vector<std::string>& margin_chain_ids();

// Throws InputError for an unknown id in options.only or an option out of range.
std::vector<Evidence> certified_margins(const proofs::ProofSystem& sys, const CertifyConfig& config,
                                        const TrajectoryOptions& trajectory, const MarginOptions& options,
                                        const Progress& progress = {});

}  // namespace afsmc::certify
