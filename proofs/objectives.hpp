#pragma once
// The objectives of the worst-case searches, each written once on a generic scalar and handed to the
// search (AutoDiff for Ipopt, double for re-evaluation and sampling). Spectral norms: the optimiser
// maximises the bilinear form uᵀAv over unit vectors u, v (uᵀu = vᵀv = 1, extra variables), which equals
// ‖A‖₂ at its maximum; the re-evaluation computes ‖A‖₂ exactly by SVD at the optimiser's state.
#include <Eigen/Eigenvalues>
#include <initializer_list>

#include "common/matrix_norms.hpp"
#include "proofs/paper_terms.hpp"
#include "proofs/search.hpp"

namespace afsmc::proofs {

namespace objective_detail {

// Random unit vectors u (and v) for the extra variables of a start.
inline void unit_vector_start(Rng& rng, std::vector<double>& x, int vectors) {
  for (int k = 0; k < vectors; ++k) {
    double n = 0.0;
    double u[3];
    do {
      n = 0.0;
      for (double& c : u) {
        c = rng.uniform(-1.0, 1.0);
        n += c * c;
      }
    } while (n < 1e-4 || n > 1.0);
    for (int i = 0; i < 3; ++i) x[kRegionVariables + 3 * k + i] = u[i] / std::sqrt(n);
  }
}

template <class T>
Vec3<T> extra_vector(const std::vector<T>& x, int k) {
  return Vec3<T>(x[kRegionVariables + 3 * k], x[kRegionVariables + 3 * k + 1], x[kRegionVariables + 3 * k + 2]);
}

// Unit-vector constraints and bounds for `vectors` extra vectors.
inline void add_unit_vectors(Objective& o, int vectors) {
  for (int k = 0; k < vectors; ++k) {
    for (int i = 0; i < 3; ++i) {
      o.extra_lo.push_back(-1.0);
      o.extra_hi.push_back(1.0);
    }
    o.g_lo.push_back(1.0);
    o.g_hi.push_back(1.0);
  }
  o.extra_start = [vectors](Rng& rng, std::vector<double>& x) { unit_vector_start(rng, x, vectors); };
}

}  // namespace objective_detail

// sup over the region of ‖A(x)‖₂ for a matrix function A (generic lambda on RegionPoint<T>, returning
// std::optional-like pair: ok flag and Mat3<T>). per_cell: search per cell of s (needed when A depends on
// the switching).
template <class MatrixOf>
Objective spectral_norm_objective(const ProofSystem& sys, std::string name, bool per_cell, MatrixOf matrix_of) {
  using namespace objective_detail;
  Objective o;
  o.name = std::move(name);
  o.sense = Sense::Maximize;
  o.per_cell = per_cell;
  add_unit_vectors(o, 2);
  const ProofSystem* sp = &sys;
  o.ad = [sp, matrix_of, per_cell](const std::vector<AutoDiff>& x, AutoDiff& f, std::vector<AutoDiff>& g) {
    const RegionPoint<AutoDiff> p = unpack_point(x);
    Mat3<AutoDiff> a;
    if (!matrix_of(*sp, p, a)) return false;
    const Vec3<AutoDiff> u = extra_vector(x, 0), v = extra_vector(x, 1);
    f = quad3(u, a, v);
    std::size_t k = 0;
    if (per_cell) {
      const Vec3<AutoDiff> s = sliding_variable(*sp, p);
      for (int i = 0; i < 3; ++i) g[k++] = s[i];
    }
    g[k++] = dot3(u, u);
    g[k++] = dot3(v, v);
    return true;
  };
  o.exact = [sp, matrix_of, per_cell](const std::vector<double>& x, double& f, std::vector<double>& g) {
    const RegionPoint<double> p = unpack_point(x);
    Mat3<double> a;
    if (!matrix_of(*sp, p, a)) return false;
    f = spectral_norm(a);
    std::size_t k = 0;
    if (per_cell) {
      const Vec3<double> s = sliding_variable(*sp, p);
      for (int i = 0; i < 3; ++i) g[k++] = s[i];
    }
    g[k++] = 1.0;  // the exact norm needs no unit vectors: the constraints hold by construction
    g[k++] = 1.0;
    return true;
  };
  return o;
}

// min over the region of the least eigenvalue of (M + Mᵀ)/2 of the plant: min uᵀ M u over uᵀu = 1.
inline Objective mass_min_eigenvalue_objective(const ProofSystem& sys) {
  using namespace objective_detail;
  Objective o;
  o.name = "min lambda_min((M + M^T)/2)";
  o.sense = Sense::Minimize;
  o.per_cell = false;
  add_unit_vectors(o, 1);
  const ProofSystem* sp = &sys;
  o.ad = [sp](const std::vector<AutoDiff>& x, AutoDiff& f, std::vector<AutoDiff>& g) {
    const RegionPoint<AutoDiff> p = unpack_point(x);
    const Mat3<AutoDiff> m = deviated_plant(sp->plant, p.dev).M(p.q);
    const Vec3<AutoDiff> u = extra_vector(x, 0);
    f = quad3(u, m, u);
    g[0] = dot3(u, u);
    return true;
  };
  o.exact = [sp](const std::vector<double>& x, double& f, std::vector<double>& g) {
    const RegionPoint<double> p = unpack_point(x);
    const Mat3<double> m = deviated_plant(sp->plant, p.dev).M(p.q);
    const Mat3<double> sym = 0.5 * (m + m.transpose());
    Eigen::SelfAdjointEigenSolver<Mat3<double>> es(sym, Eigen::EigenvaluesOnly);
    f = es.eigenvalues()(0);
    g[0] = 1.0;
    return true;
  };
  return o;
}

// The three matrices whose norms the obligations bound.
struct PlantMass {
  template <class T>
  bool operator()(const ProofSystem& sys, const RegionPoint<T>& p, Mat3<T>& a) const {
    a = deviated_plant(sys.plant, p.dev).M(p.q);
    return true;
  }
};
struct PlantMassAsymmetry {
  template <class T>
  bool operator()(const ProofSystem& sys, const RegionPoint<T>& p, Mat3<T>& a) const {
    const Mat3<T> m = deviated_plant(sys.plant, p.dev).M(p.q);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a(i, j) = T(m(i, j) - m(j, i));
    return true;
  }
};
struct PlantMassRate {
  template <class T>
  bool operator()(const ProofSystem& sys, const RegionPoint<T>& p, Mat3<T>& a) const {
    a = deviated_plant(sys.plant, p.dev).Mdot(p.q, p.qd);
    return true;
  }
};
// diag(λ̇) along the closed loop (λ̇ with the ë the control produces).
struct LambdaRate {
  template <class T>
  bool operator()(const ProofSystem& sys, const RegionPoint<T>& p, Mat3<T>& a) const {
    const ClosedLoopPoint<T> c = closed_loop(sys, p);
    if (!c.ok) return false;
    a = Mat3<T>::Constant(T(0.0));
    for (int i = 0; i < 3; ++i) a(i, i) = c.lambda_rate[i];
    return true;
  }
};

// An objective of the closed loop per cell of s: `value(sys, c, f, own)` sets f and the own constraints.
template <class Value>
Objective closed_loop_objective(const ProofSystem& sys, std::string name, Sense sense, std::vector<double> g_lo,
                                std::vector<double> g_hi, Value value) {
  Objective o;
  o.name = std::move(name);
  o.sense = sense;
  o.per_cell = true;
  o.g_lo = std::move(g_lo);
  o.g_hi = std::move(g_hi);
  const ProofSystem* sp = &sys;
  set_functions(o, [sp, value](const auto& x, auto& f, auto& g) {
    using T = std::decay_t<decltype(f)>;
    const RegionPoint<T> p = unpack_point(x);
    const ClosedLoopPoint<T> c = closed_loop(*sp, p);
    if (!c.ok) return false;
    for (int i = 0; i < 3; ++i) g[kCellConstraints[i]] = c.u.s[i];
    return value(*sp, c, f, g);
  });
  return o;
}

// `o` with `more` inputs: results of earlier steps that decide whether the search runs at all (a search
// the final chain would not run must wait for them too, search_ledger.hpp).
inline Objective depending_on(Objective o, std::initializer_list<double> more) {
  o.inputs.insert(o.inputs.end(), more.begin(), more.end());
  return o;
}

// An objective built from the constants k and `more` numbers, with those as its inputs (search.hpp).
inline Objective with_inputs(Objective o, const Constants& k, std::initializer_list<double> more = {}) {
  o.inputs = {k.beta1, k.beta2, k.mu, k.e_smoothing};
  o.inputs.insert(o.inputs.end(), more.begin(), more.end());
  return o;
}

// (LHS − RHS)/(LHS + RHS) of (10): dimensionless, > 0 exactly where (10) holds.
template <class T>
T eq10_margin(const ProofSystem& s, const Constants& k, const ClosedLoopPoint<T>& c) {
  const T lhs = switching_power(s, c), rhs = rhs_eq10(k, c);
  return T((lhs - rhs) / (lhs + rhs + 1e-300));
}

// diag(λ̇(K) − λ̇(K = 0)): the part of λ̇ that the switching term causes, per unit scale of K (λ̇ is affine
// in the scale: ë is affine in τ and λ does not depend on K).
struct LambdaRateFromGain {
  const ProofSystem* zero_gain;
  template <class T>
  bool operator()(const ProofSystem& sys, const RegionPoint<T>& p, Mat3<T>& a) const {
    const ClosedLoopPoint<T> c1 = closed_loop(sys, p), c0 = closed_loop(*zero_gain, p);
    if (!c1.ok || !c0.ok) return false;
    a = Mat3<T>::Constant(T(0.0));
    for (int i = 0; i < 3; ++i) a(i, i) = T(c1.lambda_rate[i] - c0.lambda_rate[i]);
    return true;
  }
};

// sup over the region of ‖D(x)‖₂ = max_i |D_ii(x)| for a diagonal matrix function D (called like the
// matrix_of of spectral_norm_objective, per cell of s): six smooth searches, max σ·D_ii for each i and
// σ = ±1, merged. Used for λ̇, diagonal by construction: the bilinear form uᵀDv of a diagonal D has
// saddles where u, v mix entries, and Ipopt did not converge there (23 of 56 starts hit max_iter 300).
// `inputs`: what the search depends on beyond the system (Objective::inputs).
template <class DiagonalOf>
SearchOutcome diagonal_norm_search(const ProofSystem& sys, const std::string& name, DiagonalOf diagonal_of,
                                   const SearchSettings& search, const std::vector<double>& inputs = {}) {
  std::vector<SearchOutcome> parts;
  const ProofSystem* sp = &sys;
  for (int i = 0; i < 3; ++i) {
    for (double sigma : {1.0, -1.0}) {
      Objective o;
      o.name = name + " [" + (sigma > 0 ? "+" : "-") + "entry " + std::to_string(i + 1) + "]";
      o.sense = Sense::Maximize;
      o.per_cell = true;
      o.inputs = inputs;
      set_functions(o, [sp, diagonal_of, i, sigma](const auto& x, auto& f, auto& g) {
        using T = std::decay_t<decltype(f)>;
        const RegionPoint<T> p = unpack_point(x);
        Mat3<T> a;
        if (!diagonal_of(*sp, p, a)) return false;
        f = T(sigma * a(i, i));
        const Vec3<T> s = sliding_variable(*sp, p);
        for (int k = 0; k < 3; ++k) g[kCellConstraints[k]] = s[k];
        return true;
      });
      parts.push_back(worst_case_search(sys, o, search));
    }
  }
  return merge_outcomes(parts);
}

// max V̇ (the decrease the paper concludes).
inline Objective vdot_objective(const ProofSystem& sys) {
  return closed_loop_objective(sys, "max dV/dt", Sense::Maximize, {}, {},
                               [](const ProofSystem&, const auto& c, auto& f, auto&) {
                                 f = c.Vdot;
                                 return true;
                               });
}

// (V̇ − RHS(9)) / (‖s‖² + ‖s‖‖e‖): the sign of V̇ − RHS(9), homogeneous of degree 0 in (s, e) for the
// terms of (9). V̇ − RHS(9) itself tends to 0 as s, e → 0 when the bound holds, a supremum Ipopt cannot
// converge to; the ratio has its supremum at an interior direction. Disturbance and mismatch terms
// (degree 1 in s) make it grow as s → 0, which only makes a violation easier to find.
template <class T>
T eq9_gap_ratio(const ProofSystem& s, const Constants& k, const ClosedLoopPoint<T>& c) {
  const T ns = norm3(c.u.s);
  return T((c.Vdot - rhs_eq9(s, k, c)) / (ns * ns + ns * norm3(c.u.e, k.e_smoothing)));
}
// max (V̇ − RHS(9)) / (‖s‖² + ‖s‖‖e‖): the bound (9) is unsound where positive.
inline Objective vdot_minus_rhs9_objective(const ProofSystem& sys, const Constants& k) {
  return with_inputs(closed_loop_objective(sys, "max (dV/dt - RHS(9)) / (|s|^2 + |s||e|)", Sense::Maximize, {}, {},
                                           [k](const ProofSystem& s, const auto& c, auto& f, auto&) {
                                             f = eq9_gap_ratio(s, k, c);
                                             return true;
                                           }),
                     k);
}

// max RHS(10) − LHS(10): K is inadequate where positive.
inline Objective eq10_gap_objective(const ProofSystem& sys, const Constants& k) {
  return with_inputs(closed_loop_objective(sys, "max RHS(10) - LHS(10)", Sense::Maximize, {}, {},
                                           [k](const ProofSystem& s, const auto& c, auto& f, auto&) {
                                             using T = std::decay_t<decltype(f)>;
                                             f = T(rhs_eq10(k, c) - switching_power(s, c));
                                             return true;
                                           }),
                     k);
}

// max V̇ subject to (10) holding (margin ≥ 1e-6): the argument is unsound where V̇ ≥ 0.
inline Objective soundness_objective(const ProofSystem& sys, const Constants& k) {
  return with_inputs(closed_loop_objective(sys, "max dV/dt where (10) holds", Sense::Maximize, {1e-6}, {1e19},
                                           [k](const ProofSystem& s, const auto& c, auto& f, auto& g) {
                                             f = c.Vdot;
                                             g[own_constraint(true, 0)] = eq10_margin(s, k, c);
                                             return true;
                                           }),
                     k);
}

// max b μ‖s‖‖e‖ − LHS(10): where positive, β2(cK) ≈ c b makes (10) fail for every large c.
inline Objective growth_objective(const ProofSystem& sys, const Constants& k, double b) {
  return with_inputs(
      closed_loop_objective(sys, "max b mu ||s|| ||e|| - LHS(10)", Sense::Maximize, {}, {},
                            [k, b](const ProofSystem& s, const auto& c, auto& f, auto&) {
                              using T = std::decay_t<decltype(f)>;
                              f = T(b * k.mu * norm3(c.u.s) * norm3(c.u.e, k.e_smoothing) - switching_power(s, c));
                              return true;
                            }),
      k, {b});
}

// max (β2(0) P + Q)/(LHS − b P), P = μ‖s‖‖e‖, Q = ½β1‖s‖², where LHS > b P: a sufficient scale of K.
inline Objective sufficient_scale_objective(const ProofSystem& sys, const Constants& k, double b, double beta2_0) {
  return with_inputs(closed_loop_objective(sys, "max (beta2(0) P + Q)/(LHS - b P)", Sense::Maximize, {1e-9}, {1e19},
                                           [k, b, beta2_0](const ProofSystem& s, const auto& c, auto& f, auto& g) {
                                             using T = std::decay_t<decltype(f)>;
                                             const T P = T(k.mu * norm3(c.u.s) * norm3(c.u.e, k.e_smoothing)),
                                                     Q = T(0.5 * k.beta1 * norm3(c.u.s) * norm3(c.u.s));
                                             const T den = T(switching_power(s, c) - b * P);
                                             g[own_constraint(true, 0)] = T(den / (switching_power(s, c) + 1e-300));
                                             f = T((beta2_0 * P + Q) / den);
                                             return true;
                                           }),
                     k, {b, beta2_0});
}

// min ρ = max_i(|e_i|/e_max_i, |ė_i|/ed_max_i) where (10) fails, with ρ an extra variable t and the
// constraints t ≥ ±e_i/e_max_i, t ≥ ±ė_i/ed_max_i (smooth); the least such ρ bounds the error box where
// the configured K suffices.
inline Objective coverage_objective(const ProofSystem& sys, const Constants& k) {
  Objective c;
  c.name = "min error-box scale where (10) fails";
  c.sense = Sense::Minimize;
  c.per_cell = true;
  c.extra_lo = {0.0};
  c.extra_hi = {1.0};
  std::vector<int> idx;  // which of e, ė enter ρ (a zero bound fixes that coordinate at 0)
  const Region R = sys.region;
  for (int i = 0; i < 3; ++i) {
    if (R.e_max[i] > 0) idx.push_back(6 + i);
    if (R.ed_max[i] > 0) idx.push_back(9 + i);
  }
  c.g_lo = {1e-6};
  c.g_hi = {1e19};
  for (std::size_t j = 0; j < 2 * idx.size(); ++j) {
    c.g_lo.push_back(0.0);
    c.g_hi.push_back(1e19);
  }
  auto scale_of = [R](int var) { return var < 9 ? R.e_max[var - 6] : R.ed_max[var - 9]; };
  const ProofSystem* sp = &sys;
  const auto smooth = [sp, k, idx, scale_of](const auto& x, auto& f, auto& g) {
    using AD = std::decay_t<decltype(f)>;
    const ClosedLoopPoint<AD> cl = closed_loop(*sp, unpack_point(x));
    if (!cl.ok) return false;
    for (int i = 0; i < 3; ++i) g[kCellConstraints[i]] = cl.u.s[i];
    g[own_constraint(true, 0)] = AD(-eq10_margin(*sp, k, cl));
    const AD t = x[kRegionVariables];
    std::size_t n = 4;
    for (int var : idx) {
      g[n++] = AD(t - x[var] / scale_of(var));
      g[n++] = AD(t + x[var] / scale_of(var));
    }
    f = t;
    return true;
  };
  c.ad = smooth;
  c.ad_narrow = smooth;
  c.exact = [sp, k, idx, scale_of](const std::vector<double>& x, double& f, std::vector<double>& g) {
    const ClosedLoopPoint<double> cl = closed_loop(*sp, unpack_point(x));
    if (!cl.ok) return false;
    for (int i = 0; i < 3; ++i) g[kCellConstraints[i]] = cl.u.s[i];
    g[own_constraint(true, 0)] = -eq10_margin(*sp, k, cl);
    double t = 0.0;
    for (int var : idx) t = std::max(t, std::abs(x[var]) / scale_of(var));
    std::size_t n = 4;
    for (int var : idx) {
      g[n++] = t - x[var] / scale_of(var);
      g[n++] = t + x[var] / scale_of(var);
    }
    f = t;
    return true;
  };
  c.extra_start = [](Rng& rng, std::vector<double>& x) { x[kRegionVariables] = rng.uniform(0.5, 1.0); };
  return with_inputs(std::move(c), k);
}

}  // namespace afsmc::proofs
