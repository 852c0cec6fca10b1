#pragma once
// Physical parameters of the cylindrical arm (Table 1 and the text under eq. 2), on any scalar so that
// parameter deviations can be search variables.
#include <array>
#include <string>

#include "common/scalar.hpp"

namespace afsmc::model {

template <class T>
struct Parameters {
  T m1{36.367405};  // Table 1, joint 1 (θ1). Note m1 = m2 + m3: the mass the column carries.
  T m2{12.632222};  // Table 1, joint 2 (q2)
  T m3{23.735183};  // Table 1, joint 3 (q3)
  T g{9.8};         // text under eq. (2)
  T Iz{1.0};        // the paper's I3 = 1 "kg/m²" (unit is kg·m²): rotational inertia about the column
  T c3{0.0};        // arm centre-of-mass offset along q3 (consistent model only)
  Vec3<T> viscous = Vec3<T>::Constant(T(0.0));  // friction F(q̇) = viscous∘q̇ + coulomb∘tanh(q̇/ε)
  Vec3<T> coulomb = Vec3<T>::Constant(T(0.0));
  double coulomb_smoothing = 1e-3;  // ε [rad/s or m/s]: tanh keeps F smooth for the searches

  template <class U>
  Parameters<U> cast() const {
    Parameters<U> p;
    p.m1 = U(m1);
    p.m2 = U(m2);
    p.m3 = U(m3);
    p.g = U(g);
    p.Iz = U(Iz);
    p.c3 = U(c3);
    for (int i = 0; i < 3; ++i) {
      p.viscous[i] = U(viscous[i]);
      p.coulomb[i] = U(coulomb[i]);
    }
    p.coulomb_smoothing = coulomb_smoothing;
    return p;
  }
  bool operator==(const Parameters&) const = default;
};

// The parameters a model deviation scales, in this order: m1, m2, m3, Iz. Every deviated plant (the proof
// region's δ, the property generators, the Monte Carlo draws) is made here.
inline constexpr int kDeviatedParameters = 4;
// p with m1, m2, m3, Iz multiplied by factor[0..3].
template <class T, class F>
Parameters<T> scale_deviated(Parameters<T> p, const std::array<F, kDeviatedParameters>& factor) {
  p.m1 = T(p.m1 * factor[0]);
  p.m2 = T(p.m2 * factor[1]);
  p.m3 = T(p.m3 * factor[2]);
  p.Iz = T(p.Iz * factor[3]);
  return p;
}
// p with m1, m2, m3, Iz multiplied by (1 + δ_k).
template <class T, class D>
Parameters<T> deviate(const Parameters<T>& p, const std::array<D, kDeviatedParameters>& delta) {
  std::array<D, kDeviatedParameters> factor;
  for (int k = 0; k < kDeviatedParameters; ++k)
    factor[static_cast<std::size_t>(k)] = D(1.0 + delta[static_cast<std::size_t>(k)]);
  return scale_deviated(p, factor);
}

// Whether p and n differ at most in the deviated parameters (m1, m2, m3, Iz): g, c3 and the friction the same
// doubles. M, h and G of both variants are linear in m1, m2, m3, Iz at fixed g and c3 (lagrangian_model.hpp,
// printed_model.hpp; tests/test_model_dynamics.cpp checks it), so then X(p(1 + δ)) − X(n) = X(Δ) for each of
// them, Δ = deviation_difference(p, n, δ), and the friction cancels.
inline bool differs_only_in_deviated(const Parameters<double>& p, const Parameters<double>& n) {
  return p.g == n.g && p.c3 == n.c3 && p.viscous == n.viscous && p.coulomb == n.coulomb &&
         p.coulomb_smoothing == n.coulomb_smoothing;
}
// The parameters Δ above: each deviated one p_k(1 + δ_k) − n_k (n_k δ_k where p_k = n_k: nothing to cancel in
// an enclosure), g and c3 of n, no friction.
template <class T>
Parameters<T> deviation_difference(const Parameters<double>& p, const Parameters<double>& n,
                                   const std::array<T, kDeviatedParameters>& delta) {
  const auto diff = [](double pk, double nk, const T& d) {
    if (pk == nk) return T(nk * d);
    return T(T(T(pk) - T(nk)) + pk * d);
  };
  Parameters<T> r = n.template cast<T>();
  r.m1 = diff(p.m1, n.m1, delta[0]);
  r.m2 = diff(p.m2, n.m2, delta[1]);
  r.m3 = diff(p.m3, n.m3, delta[2]);
  r.Iz = diff(p.Iz, n.Iz, delta[3]);
  r.viscous = Vec3<T>::Constant(T(0.0));
  r.coulomb = Vec3<T>::Constant(T(0.0));
  return r;
}

// Throws InputError naming the parameter (prefixed by `path`, e.g. "plant.m2") when it is not finite,
// or not positive where it must be.
void validate(const Parameters<double>& p, const std::string& path = "parameters");

}  // namespace afsmc::model
