#include "certify/settling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/special_values.hpp"

namespace afsmc::certify {

namespace {

// u(t) = a + (u0 − a) e^{−λt}: the comparison solution of u' = λ(a − u).
double decay(double a, double u0, double lambda, double t) { return a + (u0 - a) * std::exp(-lambda * t); }
// The time u reaches b from u0 > b > a (b strictly between: finite).
double crossing(double a, double u0, double b, double lambda) { return std::log((u0 - a) / (b - a)) / lambda; }

}  // namespace

Vec3<double> reaching_time_bound(const SettlingInputs& in, const Vec3<double>& s0) {
  Vec3<double> t;
  for (int i = 0; i < 3; ++i) t[i] = std::max(0.0, (std::abs(s0[i]) - in.phi[i]) / in.eta[i]);
  return t;
}

Vec3<double> error_bound(const SettlingInputs& in, const Vec3<double>& e0, const Vec3<double>& s0, double t) {
  const Vec3<double> tr = reaching_time_bound(in, s0);
  Vec3<double> u;
  for (int i = 0; i < 3; ++i) {
    const double l = in.lambda_lo[i], S = std::max(std::abs(s0[i]), in.phi[i]);
    const double at_tr = decay(S / l, std::abs(e0[i]), l, tr[i]);
    u[i] = t <= tr[i] ? decay(S / l, std::abs(e0[i]), l, t) : decay(in.phi[i] / l, at_tr, l, t - tr[i]);
  }
  return u;
}

double settling_time_bound(const SettlingInputs& in, const Vec3<double>& e0, const Vec3<double>& s0,
                           const Vec3<double>& band) {
  const Vec3<double> tr = reaching_time_bound(in, s0);
  double worst = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double l = in.lambda_lo[i], S = std::max(std::abs(s0[i]), in.phi[i]), a2 = in.phi[i] / l;
    if (!(band[i] > a2) || !(in.eta[i] > 0) || !(l > 0)) return kInf;
    const double u0 = std::abs(e0[i]), a1 = S / l;
    const double u_tr = decay(a1, u0, l, tr[i]);
    double t = 0.0;
    if (u_tr > band[i]) {
      t = tr[i] + crossing(a2, u_tr, band[i], l);  // above the band at t_r: the layer's decay brings it down
    } else if (u0 > band[i]) {
      t = crossing(a1, u0, band[i], l);  // u decreasing in the reaching phase (u0 > u(t_r) ≥ a1), crosses before t_r
    }
    worst = std::max(worst, t);
  }
  return worst;
}

}  // namespace afsmc::certify
