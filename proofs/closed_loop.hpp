#pragma once
// The closed loop at one point of the region, on any scalar (double for re-evaluation and sampling,
// AutoDiff for Ipopt): the controller's torque from its NOMINAL model, the PLANT's acceleration, and
// V = ½ sᵀ M s with its derivative along the motion computed two ways:
//   - Vdot: by dual numbers, V(q + εq̇, e + εė, ė + εë) — no use of eqs. (6)-(8) or of a formula for ṡ;
//   - the paper's algebra (paper_terms.hpp), which the obligations compare against it.
// λ̇ depends on ë, hence on the control itself: it is computed with the ë the control produces.
#include "common/dual.hpp"
#include "control/compute_control.hpp"
#include "control/sliding_surface.hpp"
#include "control/switching.hpp"
#include "proofs/region_point.hpp"
#include "proofs/structured_loop.hpp"

namespace afsmc::proofs {

// What is being proved: the plant, the controller (with its own nominal model), the region, the settings.
struct ProofSystem {
  model::Model<double> plant;
  control::ControllerConfig controller;
  Region region;
  ProofConfig config;
};

template <class T>
struct ClosedLoopPoint {
  bool ok = false;  // the plant accepted M(q) for forward dynamics (finite, regular, positive definite)
  RegionPoint<T> x;
  control::ControlOutput<T> u;  // τ, e, ė, s, λ from the controller
  Mat3<T> M, Mdot;              // the plant's M(q) and Ṁ(q, q̇)
  Vec3<T> sw;                   // sw(s_i) of the switching term, without K
  Vec3<T> qdd, edd;             // plant q̈; ë = q̈_d − q̈
  Vec3<T> lambda_rate;          // λ̇ (fuzzy_lambda_rate with this ë; 0 for constant λ)
  Vec3<T> sdot;                 // ë + λ̇∘e + λ∘ė: the formula of eq. (7)
  Vec3<T> sdot_true;            // d/dt s along the motion (dual numbers)
  T V{0.0}, Vdot{0.0};          // V = ½ sᵀ M s and d/dt V along the motion (dual numbers)
  // Enclosures only (structured_loop.hpp): q̈ from the law's structure (plant ≡ nominal up to the deviated parameters),
  // and V̇ as drift − Σ K_i s_i sw(s_i) where M is also proven symmetric. Always false in double and AutoDiff.
  bool structured_qdd = false, structured_vdot = false;
  T Vdot_drift{0.0};                                // structured_vdot: V̇ + Σ K_i s_i sw(s_i)
  Vec3<T> disturbance = Vec3<T>::Constant(T(0.0));  // structured_qdd: f_ext (+ the plant's mismatch force)
};

// Enclosures take q̈ from the law's structure when the data allow it (structured_loop.hpp): the disturbance
// of its forms, f_ext or f_ext + the plant's mismatch force; nullopt for the direct forward dynamics.
template <class T>
std::optional<Vec3<T>> structured_force(const ProofSystem& sys, const RegionPoint<T>& x,
                                        const control::ControlOutput<T>& u) {
  if constexpr (uses_structured_forms_v<T>) {
    return structured_disturbance(sys.plant, control::nominal_model(sys.controller), x, u.offset_sign, u.accel_offset);
  } else {
    return std::nullopt;
  }
}

// The reference a point of the region stands for: q_d = q + e, q̇_d = q̇ + ė, q̈_d.
template <class T>
control::Reference<T> reference_at(const RegionPoint<T>& x) {
  control::Reference<T> ref;
  ref.q = x.q + x.e;
  ref.qd = x.qd + x.ed;
  ref.qdd = x.qdd_des;
  return ref;
}

// The controller's output at x, on its nominal model.
template <class T>
control::ControlOutput<T> law_at(const ProofSystem& sys, const RegionPoint<T>& x) {
  const model::Model<T> nominal = control::nominal_model(sys.controller).template cast<T>();
  return control::compute_control(sys.controller, nominal, x.q, x.qd, reference_at(x));
}

template <class T>
ClosedLoopPoint<T> closed_loop(const ProofSystem& sys, const RegionPoint<T>& x) {
  using D = Dual<T>;
  ClosedLoopPoint<T> c;
  c.x = x;
  const control::ControllerConfig& cfg = sys.controller;
  const model::Model<T> plant = deviated_plant(sys.plant, x.dev);
  c.u = law_at(sys, x);
  for (int i = 0; i < 3; ++i) c.sw[i] = control::switching_function(cfg.switching.kind, c.u.s[i], cfg.switching.phi[i]);

  const std::optional<Vec3<T>> force = structured_force(sys, x, c.u);
  c.structured_qdd = force.has_value();
  if (c.structured_qdd) {
    c.disturbance = *force;
    c.M = plant.M(x.q);
    c.ok = model::check_mass_matrix(value_of(c.M)).status == model::MassStatus::Ok;  // as forward_dynamics
    if (!c.ok) return c;
    c.edd = structured_edd(c.u, c.M, c.disturbance);  // eqs. (1), (3)
    c.qdd = x.qdd_des - c.edd;
  } else {
    const model::Acceleration<T> a = plant.forward_dynamics(x.q, x.qd, c.u.tau, x.fext);  // eq. (1)
    c.ok = a.ok();
    if (!c.ok) return c;
    c.qdd = a.qdd;
    c.edd = x.qdd_des - c.qdd;
    c.M = plant.M(x.q);
  }
  c.Mdot = plant.Mdot(x.q, x.qd);  // the dual part of M(q + εq̇), the same source as V below
  // V along the motion: q moves with q̇, e with ė, ė with ë.
  const Vec3<D> qD = make_dual(x.q, x.qd), eD = make_dual(x.e, x.ed), edD = make_dual(x.ed, c.edd);
  Vec3<D> lD;
  if constexpr (is_enclosure_v<T>) {
    // The same dual number λ + ε λ̇ from λ and fuzzy_lambda_rate, which keeps ë out of the fuzzy
    // system's interval arithmetic (see there).
    const bool fuzzy = cfg.kind == control::ControllerKind::Afsmc;
    const Vec3<T> rate =
        fuzzy ? control::fuzzy_lambda_rate(cfg.fuzzy, x.e, x.ed, c.edd) : Vec3<T>(Vec3<T>::Constant(T(0.0)));
    for (int i = 0; i < 3; ++i) lD[i] = D(c.u.lambda[i], rate[i]);
    c.structured_vdot = c.structured_qdd && proven_symmetric(c.M);
    if (c.structured_vdot) {
      // V̇ = drift − Σ K_i s_i sw(s_i) (structured_loop.hpp): no M⁻¹, no λ∘ė − λ∘ė left to cancel.
      c.Vdot_drift = structured_drift(c.u, c.M, c.Mdot, rate, c.disturbance);
      c.Vdot = T(c.Vdot_drift - switching_power_of(cfg.switching, c.u.s, c.sw));
      c.V = control::lyapunov_value(c.u.s, c.M);                                        // eq. (5)
      c.sdot_true = control::sliding_surface_rate(x.e, x.ed, c.edd, c.u.lambda, rate);  // the dual part of s below
    }
  } else {
    lD = control::controller_lambda(cfg, eD, edD);
  }
  if (!c.structured_vdot) {
    const Vec3<D> sD = control::sliding_surface(eD, edD, lD);
    const D V = control::lyapunov_value(sD, Mat3<D>(plant.template cast<D>().M(qD)));  // eq. (5)
    c.V = V.v;
    c.Vdot = V.d;
    c.sdot_true = dual_part(sD);
  }

  // λ̇ for the paper's algebra. In double (re-evaluation, sampled identities) from the controller's
  // fuzzy_lambda_rate, a separate code path; on other scalars (the optimiser's) from the dual part above,
  // which is the same derivative and saves a third evaluation of the fuzzy system.
  if (cfg.kind != control::ControllerKind::Afsmc) {
    c.lambda_rate = Vec3<T>::Constant(T(0.0));
  } else if (!sys.config.lambda_rate_with_control) {
    c.lambda_rate = control::fuzzy_lambda_rate(cfg.fuzzy, x.e, x.ed, Vec3<T>(Vec3<T>::Constant(T(0.0))));
  } else if constexpr (std::is_same_v<T, double>) {
    c.lambda_rate = control::fuzzy_lambda_rate(cfg.fuzzy, x.e, x.ed, c.edd);
  } else {
    c.lambda_rate = dual_part(lD);
  }
  c.sdot = control::sliding_surface_rate(x.e, x.ed, c.edd, c.u.lambda, c.lambda_rate);  // eq. (7)
  return c;
}

// Compiled once (closed_loop.cpp; the enclosure scalar in certify/region_enclosure.cpp) instead of in every
// file that evaluates the loop: each instantiation costs seconds of compilation.
extern template ClosedLoopPoint<double> closed_loop(const ProofSystem&, const RegionPoint<double>&);
extern template ClosedLoopPoint<AutoDiff> closed_loop(const ProofSystem&, const RegionPoint<AutoDiff>&);
extern template ClosedLoopPoint<NarrowAutoDiff> closed_loop(const ProofSystem&, const RegionPoint<NarrowAutoDiff>&);

}  // namespace afsmc::proofs
