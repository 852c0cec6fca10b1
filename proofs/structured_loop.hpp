#pragma once
// The closed loop by the structure of the law (eq. 3), for enclosures. Exact algebra: when the plant is
// the controller's nominal model and τ = M(q̈_d + a) + h + F + G + τ_sw (the sliding mode laws, a = σ λ∘ė),
// eq. (1) gives M q̈ = τ − f − h − F − G = M(q̈_d + a) + τ_sw − f, so
//   q̈ = q̈_d + a + M⁻¹(τ_sw − f),   ë = q̈_d − q̈ = −a − M⁻¹(τ_sw − f),
// and with ṡ = ë + λ̇∘e + λ∘ė (eq. 7, corrected) Mṡ = M(λ̇∘e + (1 − σ) λ∘ė) − τ_sw + f. For symmetric M,
// V̇ = sᵀMṡ + ½ sᵀṀs (eq. 6, corrected):
//   V̇ = drift − Σ K_i s_i sw(s_i),   drift = sᵀM(λ̇∘e + (1 − σ) λ∘ė) + sᵀf + ½ sᵀṀs.
// Interval arithmetic cannot cancel M⁻¹M or λ∘ė − λ∘ė (it keeps both widths); these forms have nothing left
// to cancel. The conditions are decided on the data (plant_is_nominal, proven_symmetric), never assumed;
// double and AutoDiff keep the direct forward dynamics, and tests compare the two in double.
#include <optional>

#include "control/controller.hpp"
#include "control/controller_config.hpp"
#include "model/model.hpp"
#include "proofs/region_point.hpp"

namespace afsmc::proofs {

// The set a scalar stands for is exactly {0} (double: the value is 0).
template <class T>
bool exactly_zero(const T& x) {
  if constexpr (is_enclosure_v<T>) {
    const Interval r = value_range(x);
    return r.lower() == 0.0 && r.upper() == 0.0;
  } else {
    return value_of(x) == 0.0;
  }
}

// The plant at this point is the controller's nominal model: the same variant, the same parameter doubles,
// and every plant deviation exactly 0 (over the whole box for an enclosure).
template <class T>
bool plant_is_nominal(const model::Model<double>& plant, const model::Model<double>& nominal,
                      const std::array<T, kDeviations>& dev) {
  if (plant.variant() != nominal.variant() || !(plant.parameters() == nominal.parameters())) return false;
  for (const T& d : dev)
    if (!exactly_zero(d)) return false;
  return true;
}

// A plant that is not the nominal model, eq. (1) with eq. (3) (ΔX = X_plant − X_nominal): when the two differ
// only in the deviated parameters (model/parameters.hpp), M_p q̈ = τ − f − h_p − F − G_p with the law's
// τ = M_n(q̈_d + a) + h_n + F + G_n + τ_sw gives M_p q̈ = M_p(q̈_d + a) + τ_sw − (f + w),
//   w = ΔM(q̈_d + a) + Δh + ΔG,
// so the plant moves as the nominal one would under the disturbance f + w, and every structured form below
// holds with f + w for f (M the plant's). ΔM, Δh, ΔG are M, h, G of the parameter differences alone (linear in
// them), not differences of enclosures. The model of those differences; nullopt when anything else differs.
// Whether the structured forms can hold for this plant at all: the controller's nominal model up to the
// deviated parameters, the same variant (structured_disturbance decides per point).
inline bool structured_plant(const model::Model<double>& plant, const model::Model<double>& nominal) {
  return plant.variant() == nominal.variant() &&
         model::differs_only_in_deviated(plant.parameters(), nominal.parameters());
}

template <class T>
std::optional<model::Model<T>> mismatch_model(const model::Model<double>& plant, const model::Model<double>& nominal,
                                              const std::array<T, kDeviations>& dev) {
  if (!structured_plant(plant, nominal)) return std::nullopt;
  return model::Model<T>(plant.variant(), model::deviation_difference(plant.parameters(), nominal.parameters(), dev));
}

// w above at x, for the law's acceleration offset a.
template <class T>
Vec3<T> mismatch_force(const model::Model<T>& delta, const RegionPoint<T>& x, const Vec3<T>& accel_offset) {
  const Vec3<T> acc = x.qdd_des + accel_offset;
  return Vec3<T>(mat_vec(delta.M(x.q), acc) + delta.h(x.q, x.qd) + delta.G(x.q));
}

// The disturbance the structured forms take at x: f_ext for the nominal plant (the same doubles as before the
// mismatch was admitted), f_ext + w for a plant that differs only in the deviated parameters; nullopt for a
// law without the structure (a offset_sign of 0) or another plant.
template <class T>
std::optional<Vec3<T>> structured_disturbance(const model::Model<double>& plant, const model::Model<double>& nominal,
                                              const RegionPoint<T>& x, double offset_sign,
                                              const Vec3<T>& accel_offset) {
  if (offset_sign == 0.0) return std::nullopt;
  if (plant_is_nominal(plant, nominal, x.dev)) return x.fext;
  const std::optional<model::Model<T>> delta = mismatch_model(plant, nominal, x.dev);
  if (!delta) return std::nullopt;
  return Vec3<T>(x.fext + mismatch_force(*delta, x, accel_offset));
}

// M is proven symmetric on the whole box: each pair M_ij, M_ji is one and the same point (e.g. the constant
// 0 of a diagonal M). A difference M_ij − M_ji would not do: outward rounding widens 0 − 0 to ±2⁻¹⁰⁷⁴.
template <class T>
bool proven_symmetric(const Mat3<T>& M) {
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      if constexpr (is_enclosure_v<T>) {
        const Interval a = value_range(M(i, j)), b = value_range(M(j, i));
        if (!(a.lower() == a.upper() && b.lower() == b.upper() && a.lower() == b.lower())) return false;
      } else {
        if (!(value_of(M(i, j)) == value_of(M(j, i)))) return false;
      }
    }
  return true;
}

// M proven diagonal on the box: every off-diagonal entry exactly 0 (as the Lagrangian model's are).
template <class T>
bool proven_diagonal(const Mat3<T>& M) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j && !exactly_zero(M(i, j))) return false;
  return true;
}

// M⁻¹v. Where M is proven diagonal, dividing by M_ii keeps each joint's own inertia only: the cofactor
// inverse would carry M11(q3) into joints 2 and 3 through det M (measured: η2, η3 proven 4.3 of 8.2 attained).
// Elsewhere Eigen's 3×3 inverse, the cofactor formula as in Model::forward_dynamics.
template <class T>
Vec3<T> solve_mass(const Mat3<T>& M, const Vec3<T>& v) {
  if (!proven_diagonal(M)) return M.inverse() * v;
  Vec3<T> r;
  for (int i = 0; i < 3; ++i) r[i] = T(v[i] / M(i, i));
  return r;
}

// M⁻¹, diagonal-aware as solve_mass.
template <class T>
Mat3<T> inverse_mass(const Mat3<T>& M) {
  if (!proven_diagonal(M)) return M.inverse();
  Mat3<T> r = Mat3<T>::Constant(T(0.0));
  for (int i = 0; i < 3; ++i) r(i, i) = T(T(1.0) / M(i, i));
  return r;
}

// The one place eq. (1) meets the law's structure: M q̈ = M(q̈_d + a) + τ_sw − f leaves
//   q̈ − q̈_d − a = M⁻¹(τ_sw − f),
// with τ_sw the torque beyond the command (K∘sw(s) for the sliding mode laws) and f the structured disturbance.
template <class T>
Vec3<T> structured_accel(const Mat3<T>& M, const Vec3<T>& beyond_command, const Vec3<T>& f) {
  return solve_mass(M, Vec3<T>(beyond_command - f));
}

// ë = −a − M⁻¹(τ_sw − f)  (eq. 1 with eq. 3, plant ≡ nominal; u.offset_sign ≠ 0).
template <class T>
Vec3<T> structured_edd(const control::ControlOutput<T>& u, const Mat3<T>& M, const Vec3<T>& fext) {
  const Vec3<T> r = structured_accel(M, control::torque_beyond_command(u), fext);
  Vec3<T> edd;
  for (int i = 0; i < 3; ++i) edd[i] = T(-(u.accel_offset[i] + r[i]));
  return edd;
}

// Σ K_i s_i sw(s_i), written K_i |s_i| |sw(s_i)|: sw is odd and non-decreasing for every kind, so
// s sw(s) = |s| |sw(s)| (the same doubles), and an enclosure keeps the sign that the interval product s·sw
// loses where s_i changes sign within a box. The one source of eq. (8)'s switching term (paper_terms.hpp).
template <class T>
T switching_power_of(const control::SwitchingConfig& cfg, const Vec3<T>& s, const Vec3<T>& sw) {
  T p(0.0);
  for (int i = 0; i < 3; ++i) p += T(cfg.K[i] * sabs(s[i]) * sabs(sw[i]));
  return p;
}

// ½ sᵀṀs − sᵀC_c s − Σ K_D,i s_i² of a law with feedback, as Σ_i N_ii s_i² + Σ_{i<j} (N_ij + N_ji) s_i s_j with
// N = ½Ṁ − C_c: the same number, but an enclosure forms each N_ij + N_ji before multiplying by s (Slotine–Li's
// skew Ṁ − 2C makes them 0 up to the box's width, which s_i s_j of each term alone would not show) and keeps
// the squares non-negative.
template <class T>
T feedback_power(const control::ControlOutput<T>& u, const Mat3<T>& Mdot) {
  T p(0.0);
  for (int i = 0; i < 3; ++i) {
    p += T((0.5 * Mdot(i, i) - u.coupling(i, i) - u.damping[i]) * ssquare(u.s[i]));
    for (int j = i + 1; j < 3; ++j)
      p += T((0.5 * (Mdot(i, j) + Mdot(j, i)) - (u.coupling(i, j) + u.coupling(j, i))) * (u.s[i] * u.s[j]));
  }
  return p;
}

// The drift of V̇ above (symmetric M): sᵀM(λ̇∘e + (1 − σ) λ∘ė) + sᵀf + ½ sᵀṀs (− sᵀτ_c − Σ K_D,i s_i² for a
// law with feedback, control/controller.hpp); λ̇ the true rate (with ë).
template <class T>
T structured_drift(const control::ControlOutput<T>& u, const Mat3<T>& M, const Mat3<T>& Mdot,
                   const Vec3<T>& lambda_rate, const Vec3<T>& fext) {
  Vec3<T> w;
  for (int i = 0; i < 3; ++i) {
    w[i] = T(lambda_rate[i] * u.e[i]);
    // λ∘ė − a = (1 − σ) λ∘ė: nothing for the derived law (σ = 1), 2 λ∘ė for the printed one.
    if (u.offset_sign != 1.0) w[i] += T((1.0 - u.offset_sign) * (u.lambda[i] * u.ed[i]));
  }
  const Vec3<T> Mw = mat_vec(M, w);
  T d(0.0);
  if (!u.has_feedback) {
    const Vec3<T> Mdots = mat_vec(Mdot, u.s);
    for (int i = 0; i < 3; ++i) d += T(u.s[i] * Mw[i] + u.s[i] * fext[i] + 0.5 * (u.s[i] * Mdots[i]));
    return d;
  }
  for (int i = 0; i < 3; ++i) d += T(u.s[i] * Mw[i] + u.s[i] * fext[i]);
  return T(d + feedback_power(u, Mdot));
}

}  // namespace afsmc::proofs
