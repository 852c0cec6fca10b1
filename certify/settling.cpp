#include "certify/settling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/scalar.hpp"
#include "common/special_values.hpp"

namespace afsmc::certify {

namespace {

// The bounds are upper bounds: computed in outward-rounded interval arithmetic (common/scalar.hpp) and the
// upper end taken, so that no rounding makes a stated time shorter than the real bound (a proof log's
// checker found the settling bound 2 ulps below its own in plain double).
Interval iv(double x) { return Interval(x); }

// u(t) = a + (u0 − a) e^{−λt}: the comparison solution of u' = λ(a − u).
Interval decay(const Interval& a, const Interval& u0, const Interval& lambda, const Interval& t) {
  return a + (u0 - a) * boost::numeric::exp(-(lambda * t));
}
// The time u reaches b from u0 > b > a (b strictly between: finite).
Interval crossing(const Interval& a, const Interval& u0, const Interval& b, const Interval& lambda) {
  return boost::numeric::log((u0 - a) / (b - a)) / lambda;
}

Interval reaching_time(const SettlingInputs& in, const Vec3<double>& s0, int i) {
  return boost::numeric::max(iv(0.0), (iv(std::abs(s0[i])) - iv(in.phi[i])) / iv(in.eta[i]));
}

}  // namespace

Vec3<double> reaching_time_bound(const SettlingInputs& in, const Vec3<double>& s0) {
  Vec3<double> t;
  for (int i = 0; i < 3; ++i) t[i] = reaching_time(in, s0, i).upper();
  return t;
}

Vec3<double> error_bound(const SettlingInputs& in, const Vec3<double>& e0, const Vec3<double>& s0, double t) {
  Vec3<double> u;
  for (int i = 0; i < 3; ++i) {
    const Interval tr = reaching_time(in, s0, i);
    const Interval l = iv(in.lambda_lo[i]), S = iv(std::max(std::abs(s0[i]), in.phi[i]));
    const Interval at_tr = decay(S / l, iv(std::abs(e0[i])), l, tr);
    // Before t_r the reaching phase's decay, after it the layer's (t compared with t_r's upper end: the
    // larger of the two branches where they meet, as both bound |e_i| there).
    u[i] = t <= tr.lower()   ? decay(S / l, iv(std::abs(e0[i])), l, iv(t)).upper()
           : t >= tr.upper() ? decay(iv(in.phi[i]) / l, at_tr, l, iv(t) - tr).upper()
                             : std::max(decay(S / l, iv(std::abs(e0[i])), l, iv(t)).upper(), at_tr.upper());
  }
  return u;
}

double settling_time_bound(const SettlingInputs& in, const Vec3<double>& e0, const Vec3<double>& s0,
                           const Vec3<double>& band) {
  double worst = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Interval l = iv(in.lambda_lo[i]), S = iv(std::max(std::abs(s0[i]), in.phi[i])), a2 = iv(in.phi[i]) / l;
    const Interval b = iv(band[i]);
    if (!(b.lower() > a2.upper()) || !(in.eta[i] > 0) || !(in.lambda_lo[i] > 0)) return kInf;
    const Interval tr = reaching_time(in, s0, i), u0 = iv(std::abs(e0[i])), a1 = S / l;
    const Interval u_tr = decay(a1, u0, l, tr);
    double t = 0.0;
    if (u_tr.upper() > band[i]) {
      // Above the band at t_r: the layer's decay brings it down.
      t = (tr + crossing(a2, boost::numeric::max(u_tr, b), b, l)).upper();
    } else if (u0.upper() > band[i]) {
      // u decreasing in the reaching phase (u0 > u(t_r) ≥ a1): it crosses the band before t_r.
      t = std::min(crossing(a1, u0, b, l).upper(), tr.upper());
    }
    if (!std::isfinite(t)) return kInf;
    worst = std::max(worst, t);
  }
  return worst;
}

}  // namespace afsmc::certify
