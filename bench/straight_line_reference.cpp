#include "bench/straight_line_reference.hpp"

#include <algorithm>
#include <cmath>

namespace afsmc::bench {

namespace {

constexpr double kCentres[5] = {-1.0, -0.5, 0.0, 0.5, 1.0};

// sclamp(x, −1, 1) of common/scalar.hpp: smax then smin, with its comparisons.
double clamp_unit(double x) {
  const double lo = x >= -1.0 ? x : -1.0;
  return lo <= 1.0 ? lo : 1.0;
}

struct Fuzzy {
  const StraightLineParams& p;
  bool reduced;
  double two_s2;  // 2σ², as (2σ)σ like the tool
  double g1, g2;  // exp(−c²/(2σ²)) for |c| = ½ and 1: the factors left after the common one cancels

  void memberships(double x, double* mu) const {
    if (!reduced) {
      for (int a = 0; a < 5; ++a) {
        const double d = x - kCentres[a];
        mu[a] = std::exp(-(d * d) / two_s2);
      }
      return;
    }
    // exp(−(x−c)²/(2σ²)) = exp(−x²/(2σ²)) · r^(2c) · exp(−c²/(2σ²)), r = exp(x/(2σ²)).
    const double r = std::exp(x / two_s2), ir = 1.0 / r;
    mu[0] = g2 * (ir * ir);
    mu[1] = g1 * ir;
    mu[2] = 1.0;
    mu[3] = g1 * r;
    mu[4] = g2 * (r * r);
  }

  // eq. (4) for joint i.
  double lambda(int i, double e, double ed) const {
    double mx[5], my[5];
    memberships(clamp_unit(e / p.e_universe[i]), mx);
    memberships(clamp_unit(ed / p.ed_universe[i]), my);
    double num = 0.0, den = 0.0;
    for (int a = 0; a < 5; ++a) {
      for (int b = 0; b < 5; ++b) {
        const double w = mx[a] * my[b];
        num += w * p.rule_output[a][b];
        den += w;
      }
    }
    return num / den;
  }
};

// The lagrangian model's nonzero entries: M = diag(m00, m11, m22), h = C(q, q̇)q̇, F, G = (0, g1, 0).
struct Terms {
  double m00, m11, m22, h0, h2, f[3], g1;
};

Terms model_terms(const StraightLineModel& m, const double* q, const double* qd) {
  Terms t;
  const double r = q[2] + m.c3;
  t.m00 = m.Iz + m.m3 * (r * r);
  t.m11 = m.m2 + m.m3;
  t.m22 = m.m3;
  // C11 = m3 r q̇3, C13 = m3 r θ̇1, C31 = −m3 r θ̇1.
  t.h0 = m.m3 * r * qd[2] * qd[0] + m.m3 * r * qd[0] * qd[2];
  t.h2 = -m.m3 * r * qd[0] * qd[0];
  for (int i = 0; i < 3; ++i) t.f[i] = m.viscous[i] * qd[i] + m.coulomb[i] * std::tanh(qd[i] / m.coulomb_smoothing);
  t.g1 = (m.m2 + m.m3) * m.g;
  return t;
}

// y' = [q̇, M⁻¹(τ − h − F − G)], M⁻¹ by Eigen's 3×3 cofactor formula (its bits, not 1/M_ii).
void rhs(const StraightLineModel& m, const double* tau, const double* y, double* dy) {
  const Terms t = model_terms(m, y, y + 3);
  const double f0 = tau[0] - t.h0 - t.f[0], f1 = tau[1] - t.f[1] - t.g1, f2 = tau[2] - t.h2 - t.f[2];
  const double c00 = t.m11 * t.m22;
  const double invdet = 1.0 / (c00 * t.m00);
  dy[0] = y[3];
  dy[1] = y[4];
  dy[2] = y[5];
  dy[3] = c00 * invdet * f0;
  dy[4] = t.m22 * t.m00 * invdet * f1;
  dy[5] = t.m00 * t.m11 * invdet * f2;
}

// The derived law of eq. (3): τ = M(q)(q̈_d + λ∘ė) + h + F + G + K∘sat(s/φ), q̇_d = q̈_d = 0.
void control(const StraightLineParams& p, const Fuzzy& fuzzy, const double* y, double* tau) {
  double e[3], ed[3], v[3], sw[3];
  for (int i = 0; i < 3; ++i) {
    e[i] = p.target[i] - y[i];
    ed[i] = 0.0 - y[3 + i];
  }
  for (int i = 0; i < 3; ++i) {
    const double lambda = fuzzy.lambda(i, e[i], ed[i]);
    const double s = ed[i] + lambda * e[i];
    v[i] = 0.0 + lambda * ed[i];
    sw[i] = p.K[i] * clamp_unit(s / p.phi[i]);
  }
  const Terms t = model_terms(p.nominal, y, y + 3);
  tau[0] = t.m00 * v[0] + t.h0 + t.f[0] + sw[0];
  tau[1] = t.m11 * v[1] + t.f[1] + t.g1 + sw[1];
  tau[2] = t.m22 * v[2] + t.h2 + t.f[2] + sw[2];
}

}  // namespace

long straight_line_intervals(const StraightLineParams& p) {
  return static_cast<long>(std::ceil(p.duration / p.sample_time - 1e-9));
}

StraightLineState run_straight_line(const StraightLineParams& p, bool cancel_common_factor, double* trace) {
  const double two_s2 = 2.0 * p.sigma * p.sigma;
  const Fuzzy fuzzy{p, cancel_common_factor, two_s2, std::exp(-0.25 / two_s2), std::exp(-1.0 / two_s2)};
  double y[6] = {p.q0[0], p.q0[1], p.q0[2], p.qd0[0], p.qd0[1], p.qd0[2]};
  double tau[3], k1[6], k2[6], k3[6], k4[6], tmp[6];
  // The tool's sample times: t_k = k·Ts, the last one the duration itself; h = t_k+1 − t_k.
  const long n = straight_line_intervals(p);
  for (long k = 0; k < n; ++k) {
    if (trace != nullptr) std::copy(y, y + 6, trace + 6 * k);
    const double t = static_cast<double>(k) * p.sample_time;
    const double h = (k + 1 == n ? p.duration : static_cast<double>(k + 1) * p.sample_time) - t;
    control(p, fuzzy, y, tau);
    rhs(p.plant, tau, y, k1);
    for (int i = 0; i < 6; ++i) tmp[i] = y[i] + 0.5 * h * k1[i];
    rhs(p.plant, tau, tmp, k2);
    for (int i = 0; i < 6; ++i) tmp[i] = y[i] + 0.5 * h * k2[i];
    rhs(p.plant, tau, tmp, k3);
    for (int i = 0; i < 6; ++i) tmp[i] = y[i] + h * k3[i];
    rhs(p.plant, tau, tmp, k4);
    for (int i = 0; i < 6; ++i) y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  if (trace != nullptr) std::copy(y, y + 6, trace + 6 * n);
  StraightLineState s;
  for (int i = 0; i < 3; ++i) {
    s.q[i] = y[i];
    s.qd[i] = y[3 + i];
  }
  return s;
}

int straight_line_exp_per_sample(bool cancel_common_factor) { return cancel_common_factor ? 6 : 30; }

}  // namespace afsmc::bench
