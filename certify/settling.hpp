#pragma once
// The settling-time bound of R.settling (certify/reaching.hpp), for a trajectory that starts in a
// certified forward-invariant set B on which the sliding condition s_i ṡ_i ≤ −η_i|s_i| holds outside the
// layer |s_i| ≤ φ_i. Per joint, with λ_i ≥ λ_lo:
//   reaching: d|s_i|/dt ≤ −η_i while |s_i| > φ_i, so |s_i| ≤ φ_i from t_r = max(0, (|s_i(0)| − φ_i)/η_i) on,
//             and |s_i| ≤ S := max(|s_i(0)|, φ_i) before (B is invariant, the layer too: its faces lie in
//             the reaching domain);
//   decay:    ė = s − λ∘e gives D⁺|e_i| ≤ |s_i| − λ_lo|e_i|, so by comparison
//             |e_i(t)| ≤ u(t) = S/λ_lo + (|e_i(0)| − S/λ_lo) e^{−λ_lo t}                 for t ≤ t_r,
//             |e_i(t)| ≤ φ_i/λ_lo + (u(t_r) − φ_i/λ_lo) e^{−λ_lo (t − t_r)}               for t ≥ t_r.
// The settling time to a band: the first time from which |e_i| ≤ band_i for good; bounded for
// band_i > φ_i/λ_lo (the ultimate bound), else +inf.
#include "common/scalar.hpp"

namespace afsmc::certify {

struct SettlingInputs {
  Vec3<double> eta;        // proven lower bounds of η_i (> 0)
  Vec3<double> phi;        // boundary layer φ_i
  Vec3<double> lambda_lo;  // λ_i ≥ this everywhere
};

// t_r per joint (time to reach the layer), from |s(0)|.
Vec3<double> reaching_time_bound(const SettlingInputs& in, const Vec3<double>& s0);
// The bound of |e_i(t)| above, from |e(0)|, |s(0)|.
Vec3<double> error_bound(const SettlingInputs& in, const Vec3<double>& e0, const Vec3<double>& s0, double t);
// max_i of the last time u_i exceeds band_i (0 if never; +inf when band_i ≤ φ_i/λ_lo).
double settling_time_bound(const SettlingInputs& in, const Vec3<double>& e0, const Vec3<double>& s0,
                           const Vec3<double>& band);

}  // namespace afsmc::certify
