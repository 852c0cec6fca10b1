#pragma once
// The closed loop as the checker evaluates it, on its own scalars: the law (control/, on the controller's
// nominal model), the plant's motion, λ̇ from the fuzzy tuner, and ṡ and V̇ = d/dt ½ sᵀM(q)s by dual numbers
// along (q̇, ė, ë): proofs/closed_loop.hpp's definitional branch, with none of the structured or factored
// forms of proofs/structured_loop.hpp or certify/sliding_rate.hpp.
//
// One lemma, stated here and applied only when the study's data make it exact: when the plant is the
// controller's nominal model (the same variant, the same parameters, no parameter deviation), the law's
// torque is τ = M(q̈_d + a) + h + F + G + τ_sw with a = σ λ∘ė (control/sliding_mode_law.hpp builds it so, from
// its outputs a and τ_sw), so eq. (1), M q̈ = τ − h − F − G − f_ext, gives ë = −a − M⁻¹(τ_sw − f_ext) and
// ṡ = ë + λ̇∘e + λ∘ė = (1 − σ) λ∘ė + λ̇∘e − M⁻¹(τ_sw − f_ext), without forming M⁻¹M or λ∘ė − λ∘ė, whose
// cancellations no interval arithmetic keeps (the checker would have to cut every leaf along q, q̇, q̈_d and
// ė as well; check/README.md). λ̇ stays the tuner's own rate with this ë. A plant that differs from the nominal
// model only in the deviated parameters adds its mismatch force to f_ext (lemma_force). Otherwise ë comes from
// the plant's forward dynamics and ṡ from dual numbers.
#include <optional>

#include "check/centred.hpp"
#include "common/dual.hpp"
#include "common/special_values.hpp"
#include "control/compute_control.hpp"
#include "control/sliding_mode_law.hpp"
#include "control/switching.hpp"
#include "proofs/closed_loop.hpp"
#include "proofs/law_rate.hpp"
#include "proofs/region_point.hpp"

namespace afsmc::check {

inline constexpr int kVars = proofs::kRegionVariables;
using Region22 = Centred<kVars>;

// The plant and the controller's nominal model are the same functions at every point of the region.
inline bool plant_is_nominal(const proofs::ProofSystem& sys) {
  const model::Model<double> nominal = control::nominal_model(sys.controller);
  return sys.plant.variant() == nominal.variant() && sys.plant.parameters() == nominal.parameters() &&
         sys.region.parameter_deviation == 0.0;
}

// M⁻¹: entry by entry where M is proven diagonal (every off-diagonal entry exactly 0: the inverse of a diagonal
// matrix, no cofactors that would carry M11 into the other joints), else Eigen's cofactor inverse.
template <class T>
Mat3<T> inverse_of(const Mat3<T>& M) {
  bool diagonal = true;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j) {
        const Interval r = value_range(M(i, j));
        diagonal = diagonal && r.lower() == 0.0 && r.upper() == 0.0;
      }
  if (!diagonal) return M.inverse();
  Mat3<T> r = Mat3<T>::Constant(T(0.0));
  for (int i = 0; i < 3; ++i) r(i, i) = T(T(1.0) / M(i, i));
  return r;
}

// The mismatch lemma's premise on the data: the plant is the nominal model up to m1, m2, m3, Iz.
inline bool mismatch_lemma_applies(const proofs::ProofSystem& sys) {
  const model::Model<double> nominal = control::nominal_model(sys.controller);
  return sys.plant.variant() == nominal.variant() &&
         model::differs_only_in_deviated(sys.plant.parameters(), nominal.parameters());
}

// The lemma for a plant that differs from the nominal model only in m1, m2, m3, Iz (model/parameters.hpp: M, h
// and G are linear in them, so X_p − X_n is X of the differences Δ): with τ as above, M_p q̈ = M_p(q̈_d + a) +
// τ_sw − (f_ext + w), w = M_Δ(q̈_d + a) + h_Δ + G_Δ, and the lemma holds with M_p and f_ext + w. The force the
// lemma takes: f_ext, + w for such a plant; nullopt where it does not apply.
template <class T>
std::optional<Vec3<T>> lemma_force(const proofs::ProofSystem& sys, const proofs::RegionPoint<T>& x,
                                   const control::ControlOutput<T>& u) {
  if (u.offset_sign == 0.0) return std::nullopt;
  if (plant_is_nominal(sys)) return x.fext;
  if (!mismatch_lemma_applies(sys)) return std::nullopt;
  const model::Model<double> nominal = control::nominal_model(sys.controller);
  const model::Model<T> delta(sys.plant.variant(),
                              model::deviation_difference(sys.plant.parameters(), nominal.parameters(), x.dev));
  const Vec3<T> acc = x.qdd_des + u.accel_offset;
  return Vec3<T>(x.fext + delta.M(x.q) * acc + delta.h(x.q, x.qd) + delta.G(x.q));
}

// The feedback lemma (a registered law with τ_x = τ_sw + C_c s + K_D∘s beyond its acceleration command,
// control/controller.hpp): with the lemma above, Mṡ = M(λ̇∘e + (1 − σ)λ∘ė) − τ_x + f, so
//   V̇ = sᵀMṡ + ½sᵀṀs = sᵀM(λ̇∘e + (1 − σ)λ∘ė) − Σ K_i s_i sw(s_i) + sᵀf + Σ_i N_ii s_i²
//       + Σ_{i<j} (N_ij + N_ji) s_i s_j − Σ K_D,i s_i²,   N = ½Ṁ − C_c,
// the quadratic part summed by pairs so that a skew Ṁ − 2C_c (Slotine–Li) shows as pairs near 0, which M M⁻¹ and
// the separate ½sᵀṀs of the dual numbers do not. The checker's own code for it (proofs/structured_loop.hpp is
// the engine's).
// Returns the drift, V̇ + Σ K_i s_i sw(s_i); the switching power is the caller's (K_i |s_i| |sw(s_i)|).
template <class T>
T feedback_lemma_drift(const proofs::ClosedLoopPoint<T>& c, const Vec3<T>& force) {
  const control::ControlOutput<T>& u = c.u;
  Vec3<T> w;
  for (int i = 0; i < 3; ++i) {
    w[i] = T(c.lambda_rate[i] * u.e[i]);
    if (u.offset_sign != 1.0) w[i] += T((1.0 - u.offset_sign) * (u.lambda[i] * u.ed[i]));
  }
  const Vec3<T> Mw = c.M * w;
  T v(0.0);
  for (int i = 0; i < 3; ++i) {
    v += T(u.s[i] * (Mw[i] + force[i]));
    v += T((0.5 * c.Mdot(i, i) - u.coupling(i, i) - u.damping[i]) * enclosure_square(u.s[i]));
    for (int j = i + 1; j < 3; ++j)
      v += T((0.5 * (c.Mdot(i, j) + c.Mdot(j, i)) - (u.coupling(i, j) + u.coupling(j, i))) * (u.s[i] * u.s[j]));
  }
  return v;
}

// The point as proofs::ClosedLoopPoint (so that proofs/paper_terms.hpp's terms apply): u, sw, M, Mdot, qdd, edd,
// lambda_rate, sdot_true (dual numbers), V, Vdot (dual numbers; the feedback lemma's where it applies, with
// structured_vdot and Vdot_drift set; the other structured fields unset).
template <class T>
proofs::ClosedLoopPoint<T> checker_loop(const proofs::ProofSystem& sys, const proofs::RegionPoint<T>& x) {
  using D = Dual<T>;
  proofs::ClosedLoopPoint<T> c;
  c.x = x;
  const control::ControllerConfig& cfg = sys.controller;
  const model::Model<T> plant = proofs::deviated_plant(sys.plant, x.dev);
  c.u = proofs::law_at(sys, x);  // eq. (3) on the nominal model
  for (int i = 0; i < 3; ++i) c.sw[i] = control::switching_function(cfg.switching.kind, c.u.s[i], cfg.switching.phi[i]);
  c.M = plant.M(x.q);
  c.Mdot = plant.Mdot(x.q, x.qd);
  const std::optional<Vec3<T>> force = lemma_force(sys, x, c.u);
  const bool lemma = force.has_value();
  Vec3<T> r;  // the lemma's M⁻¹(τ_sw − f), f = f_ext (+ w)
  if (lemma) {
    // ë = q̈_d − q̈ = −a − M⁻¹(τ_sw − f) (neither M⁻¹M nor q̈_d − q̈_d is formed).
    r = inverse_of(c.M) * Vec3<T>(control::torque_beyond_command(c.u) - *force);
    for (int i = 0; i < 3; ++i) c.edd[i] = T(-(c.u.accel_offset[i] + r[i]));
    c.qdd = x.qdd_des - c.edd;
  } else {
    c.qdd = c.M.inverse() * plant.unbalanced_force(x.q, x.qd, c.u.tau, x.fext);  // eq. (1)
    c.edd = x.qdd_des - c.qdd;
  }
  // λ̇ from the tuner's partials (fuzzy_tuner.hpp).
  const bool fuzzy = cfg.kind == control::ControllerKind::Afsmc;
  c.lambda_rate = fuzzy ? control::fuzzy_lambda_rate(cfg.fuzzy, x.e, x.ed, c.edd) : Vec3<T>(Vec3<T>::Constant(T(0.0)));
  // ṡ = ë + λ̇∘e + λ∘ė (the dual part of s = ė + λ∘e along the motion). With the lemma, ë's −a = −σ λ∘ė and the
  // + λ∘ė are added as (1 − σ) λ∘ė: 0 for the derived law, which interval arithmetic would keep as ±|λė|.
  Vec3<D> sD;
  if (lemma) {
    for (int i = 0; i < 3; ++i) {
      T sdot = T(c.lambda_rate[i] * x.e[i] - r[i]);
      if (c.u.offset_sign != 1.0) sdot += T((1.0 - c.u.offset_sign) * (c.u.lambda[i] * x.ed[i]));
      sD[i] = D(c.u.s[i], sdot);
    }
  } else {
    const Vec3<D> eD = make_dual(x.e, x.ed), edD = make_dual(x.ed, c.edd);
    Vec3<D> lD;
    for (int i = 0; i < 3; ++i) lD[i] = D(c.u.lambda[i], c.lambda_rate[i]);
    sD = control::sliding_surface(eD, edD, lD);
  }
  const D V = control::lyapunov_value(sD, Mat3<D>(plant.template cast<D>().M(make_dual(x.q, x.qd))));  // eq. (5)
  c.sdot_true = dual_part(sD);
  c.V = V.v;
  c.Vdot = V.d;
  if (lemma && c.u.has_feedback) {
    // The feedback lemma's V̇ = drift − Σ K_i |s_i| |sw(s_i)| (sw odd and non-decreasing: s sw(s) = |s| |sw(s)|).
    c.structured_vdot = true;
    c.Vdot_drift = feedback_lemma_drift(c, *force);
    T power(0.0);
    for (int i = 0; i < 3; ++i) power += T(cfg.switching.K[i] * enclosure_abs(c.u.s[i]) * enclosure_abs(c.sw[i]));
    c.Vdot = T(c.Vdot_drift - power);
  }
  c.ok = true;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      c.ok = c.ok && value_range(c.M(i, j)).upper() < kInf && value_range(c.qdd[i]).upper() < kInf;
  return c;
}

// The rates of R.sampled's bound at a point of B under the zero-order hold: the applied torque is τ + Δτ
// (|Δτ_j| ≤ hold_j, a set without derivatives), so eq. (1) with the lemmas above gives
//   ë = −a − M⁻¹(τ_sw + Δτ − f),   ṡ = (1 − σ) λ∘ė + λ̇∘e − M⁻¹(τ_sw + Δτ − f)   (λ̇ with this ë),
// f = f_ext (+ the mismatch force), and τ̇_eq by proofs/law_rate.hpp with this q̈ and λ̇ (the law's torque is
// computed on the nominal model whatever the plant: only q̈ is the plant's). Needs the lemmas' premises.
template <class T>
struct SampledRates {
  bool ok = false;
  Vec3<T> scaled_eq;  // M⁻¹ τ̇_eq
  Vec3<T> sdot;       // ṡ under the hold
  Vec3<T> slope;      // ∂λ_i/∂ė_i
};

// Which of the rates a run bounds: a run reads one, and the others (τ̇_eq above all) are not computed for it.
// Each is computed by the same operations whether or not the others are, so its bits do not depend on this.
enum class SampledQuantity { All, ScaledEq, Sdot, Slope };

template <class T>
SampledRates<T> checker_sampled(const proofs::ProofSystem& sys, const proofs::RegionPoint<T>& x, const Vec3<T>& hold,
                                SampledQuantity want = SampledQuantity::All) {
  SampledRates<T> out;
  const control::ControllerConfig& cfg = sys.controller;
  const control::ControlOutput<T> u = proofs::law_at(sys, x);
  const std::optional<Vec3<T>> force = lemma_force(sys, x, u);
  if (!force) return out;  // the lemmas' premise, for every quantity alike
  const auto wanted = [want](SampledQuantity q) { return want == SampledQuantity::All || want == q; };
  if (wanted(SampledQuantity::Slope))
    for (int i = 0; i < 3; ++i) out.slope[i] = proofs::lambda_slope(cfg, i, x);
  out.ok = true;
  if (!wanted(SampledQuantity::ScaledEq) && !wanted(SampledQuantity::Sdot)) return out;
  const model::Model<T> plant = proofs::deviated_plant(sys.plant, x.dev);
  const Mat3<T> M = plant.M(x.q), Minv = inverse_of(M);
  const Vec3<T> r = Minv * Vec3<T>(control::torque_beyond_command(u) + hold - *force);
  Vec3<T> edd;
  for (int i = 0; i < 3; ++i) edd[i] = T(-(u.accel_offset[i] + r[i]));
  const Vec3<T> qdd = x.qdd_des - edd;
  const bool fuzzy = cfg.kind == control::ControllerKind::Afsmc;
  const Vec3<T> zero = Vec3<T>::Constant(T(0.0));
  const Vec3<T> rate = fuzzy ? control::fuzzy_lambda_rate(cfg.fuzzy, x.e, x.ed, edd) : zero;
  if (wanted(SampledQuantity::Sdot))
    for (int i = 0; i < 3; ++i) {
      out.sdot[i] = T(rate[i] * x.e[i] - r[i]);
      if (u.offset_sign != 1.0) out.sdot[i] += T((1.0 - u.offset_sign) * (u.lambda[i] * x.ed[i]));
    }
  if (wanted(SampledQuantity::ScaledEq))
    out.scaled_eq = Minv * proofs::equivalent_torque_rate(sys, x, qdd, u.lambda, rate);
  return out;
}

}  // namespace afsmc::check
