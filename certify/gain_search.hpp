#pragma once
// "How far can it reach?": the least switching gains K whose certified forward-invariant set
// contains a given initial state, for a constant target (evidence R.gain_search).
//
// The set B* = {|e_i| ≤ ε_i, |s_i| ≤ σ_i} (certify/trajectory_set.hpp) is fixed by the initial state:
//   σ_i = m |s_i(0)|,  ε_i = m max(|e_i(0)|, σ_i / λ_lo)   (m = margin > 1, s(0) = ė(0) + λ(e(0), ė(0)) e(0)),
// so (e(0), s(0)) lies inside, and on e_i = ±ε_i, ė_i = s_i − λ_i e_i points inward for every K (σ_i < λ_lo ε_i).
// The region is the set's own: q = q_d − e over q_d ± ε, q̇ = −ė over ±(σ + λ_hi ε) (the target at rest),
// q̈_d = 0, |f_ext| ≤ the given bound; plant, controller and budget are the study's.
// Search: per joint, K_i by doubling or halving from the study's K_i until its s-face certificate changes,
// then geometric bisection (the s-face of joint i, the other gains at the study's). The verdict rests on
// invariance_certificate (all nine faces) at the K found, and again at the least uniform scale c·K_study
// that covers it; R.settling then bounds the settling time from anywhere in B*, and R.sampled says whether
// the zero-order hold at the study's Ts keeps the certificate (the search itself is continuous-time). A joint not
// certified at the cap is named, with the term of ṡ_i that dominates at its counterexample, and the largest fraction of
// B* certified at the cap.
#include <string>

#include "certify/reaching.hpp"

namespace afsmc::certify {

struct GainSearchOptions {
  double margin = 1.05;     // m above
  double cap = 1e5;         // K_i searched up to cap × the study's K_i
  double floor = 1e-3;      // and down to floor × the study's K_i
  int bisection_steps = 6;  // geometric bisections per joint after the bracket (ratio 2^(1/64) ≈ 1.1 %)
  // Enclosures per branch-and-bound run, in place of certify.max_boxes: B* spans q3 across 0, where joint
  // 1's K_1/M11 varies 3000-fold (measured on the default study: 20 000 boxes certify no K_1 up to 3e6;
  // 400 000 certify K_1 = 3.8e5).
  long max_boxes = 400000;
  double sample_time = 1e-3;  // the controller's Ts, for R.sampled at the K found
  bool continuous = false;    // the controller has no hold
};

struct GainSearch {
  Evidence evidence;                          // R.gain_search
  bool found = false;                         // every face certified at `gains`
  TrajectorySet set;                          // B*
  proofs::Region region;                      // B*'s region (above)
  Vec3<double> gains = Vec3<double>::Zero();  // least per-joint K found (certified), or the cap where not
  double uniform_scale = 0.0;                 // least c with c·K_study certified (0 when none)
  bool uniform_found = false;
  SettlingBound settling;  // from B* at `gains`
};

// B* for an initial error e0, ė0 (e = q_d − q) under the study's controller.
TrajectorySet containing_set(const control::ControllerConfig& c, const Vec3<double>& e0, const Vec3<double>& ed0,
                             double margin);

// `target`: the constant q_d; `q0`, `qd0`: the initial state; `fext_max`: the disturbance bound the set must
// withstand. Throws InputError for options out of range (names the option).
GainSearch search_gains(const proofs::ProofSystem& sys, const CertifyConfig& config, const Vec3<double>& target,
                        const Vec3<double>& q0, const Vec3<double>& qd0, const Vec3<double>& fext_max,
                        const GainSearchOptions& options = {}, const Progress& progress = {},
                        const ProgressFn& boxes = {});

}  // namespace afsmc::certify
