#pragma once
// The objectives of the worst-case searches, each written once on a generic scalar and handed to the
// search (AutoDiff for Ipopt, double for re-evaluation and sampling). Spectral norms: the optimiser
// maximises the bilinear form uᵀAv over unit vectors u, v (uᵀu = vᵀv = 1, extra variables), which equals
// ‖A‖₂ at its maximum; the re-evaluation computes ‖A‖₂ exactly by SVD at the optimiser's state.
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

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

template <class T> Vec3<T> extra_vector(const std::vector<T>& x, int k) {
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

inline double spectral_norm(const Mat3<double>& a) {
  Eigen::JacobiSVD<Mat3<double>> svd(a);
  return svd.singularValues()(0);
}

}  // namespace objective_detail

// sup over the region of ‖A(x)‖₂ for a matrix function A (generic lambda on RegionPoint<T>, returning
// std::optional-like pair: ok flag and Mat3<T>). per_cell: search per cell of s (needed when A depends on
// the switching).
template <class MatrixOf> Objective spectral_norm_objective(const ProofSystem& sys, std::string name, bool per_cell,
                                                            MatrixOf matrix_of) {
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
  template <class T> bool operator()(const ProofSystem& sys, const RegionPoint<T>& p, Mat3<T>& a) const {
    a = deviated_plant(sys.plant, p.dev).M(p.q);
    return true;
  }
};
struct PlantMassAsymmetry {
  template <class T> bool operator()(const ProofSystem& sys, const RegionPoint<T>& p, Mat3<T>& a) const {
    const Mat3<T> m = deviated_plant(sys.plant, p.dev).M(p.q);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a(i, j) = T(m(i, j) - m(j, i));
    return true;
  }
};
struct PlantMassRate {
  template <class T> bool operator()(const ProofSystem& sys, const RegionPoint<T>& p, Mat3<T>& a) const {
    a = deviated_plant(sys.plant, p.dev).Mdot(p.q, p.qd);
    return true;
  }
};
// diag(λ̇) along the closed loop (λ̇ with the ë the control produces).
struct LambdaRate {
  template <class T> bool operator()(const ProofSystem& sys, const RegionPoint<T>& p, Mat3<T>& a) const {
    const ClosedLoop<T> c = closed_loop(sys, p);
    if (!c.ok) return false;
    a = Mat3<T>::Constant(T(0.0));
    for (int i = 0; i < 3; ++i) a(i, i) = c.lambda_rate[i];
    return true;
  }
};

// An objective of the closed loop per cell of s: `value(sys, c, f, own)` sets f and the own constraints.
template <class Value> Objective closed_loop_objective(const ProofSystem& sys, std::string name, Sense sense,
                                                       std::vector<double> g_lo, std::vector<double> g_hi,
                                                       Value value) {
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
    const ClosedLoop<T> c = closed_loop(*sp, p);
    if (!c.ok) return false;
    for (int i = 0; i < 3; ++i) g[i] = c.u.s[i];
    return value(*sp, c, f, g);
  });
  return o;
}

}  // namespace afsmc::proofs
