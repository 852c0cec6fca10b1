#pragma once
// Structural identities every mechanical model must satisfy, checked by sampling a box of states.
// Templated on the model type so that tests can feed deliberately broken models: ModelT<double> must
// offer M, h, C (optional), G, F, Mdot, dM_dq, kinetic_energy, potential_energy, inverse_dynamics,
// forward_dynamics and cast<Dual<double>>(), as model::Model does.
#include <Eigen/Eigenvalues>
#include <cstdint>
#include <optional>
#include <sstream>
#include <vector>

#include "common/dual.hpp"
#include "common/matrix_norms.hpp"
#include "common/rng.hpp"
#include "common/worst_tracker.hpp"
#include "model/model.hpp"
#include "model/workspace.hpp"

namespace afsmc::model {

struct StateBox {
  Vec3<double> q_lo = workspace_q_lo();
  Vec3<double> q_hi = workspace_q_hi();
  Vec3<double> qd_max{3.0, 3.0, 3.0};         // |q̇_i| ≤
  Vec3<double> qdd_max{10.0, 10.0, 10.0};     // |q̈_i| ≤ (round trip)
  Vec3<double> tau_max{200.0, 600.0, 200.0};  // |τ_i| ≤ (energy balance)
  std::string describe() const;
};

struct SampleSpec {
  std::size_t samples = 4096;  // random points, after the 64 corners of the (q, q̇) box
  std::uint64_t seed = 1;
};

// One sampled state: q, q̇, and the q̈ (round trip) and τ (energy balance) used there.
struct BoxSample {
  Vec3<double> q, qd, qdd, tau;
};

// The points a check runs over, with what they cover.
struct SampleSet {
  std::vector<BoxSample> points;
  std::string region;
  std::optional<std::uint64_t> seed;
};

// The 2^6 corners of the (q, q̇) box first (extremes are where bounds break), then seeded uniform points.
SampleSet sample_box(const StateBox& box, const SampleSpec& spec);
// One state; q̈ = [1, 1, 1] and τ = G(q) + [1, 1, 1] for the checks that need them.
SampleSet single_point(const Vec3<double>& q, const Vec3<double>& qd, const Vec3<double>& G);

namespace detail {
inline std::vector<double> vec(const Vec3<double>& v) { return {v[0], v[1], v[2]}; }
inline double scale_of(const Mat3<double>& m) { return std::max(1.0, m.cwiseAbs().maxCoeff()); }
// The tracker's findings, what the set covers, and how many points the forward dynamics refused.
inline void finish(Evidence& e, const WorstTracker& w, const SampleSet& set, std::size_t refused = 0) {
  w.fill(e);
  e.region = set.region;
  e.seed = set.seed;
  if (refused) e.notes.push_back(std::to_string(refused) + " points not evaluated: forward dynamics refused M");
}
// q̈ = FD(q, q̇, τ), or nothing when the forward dynamics refuses M: the point is counted in `refused` and
// skipped by the tracker, so that the check says how much of the set it covers.
template <class ModelT>
std::optional<Vec3<double>> forward_or_skip(const ModelT& model, const Vec3<double>& q, const Vec3<double>& qd,
                                            const Vec3<double>& tau, WorstTracker& w, std::size_t& refused) {
  const auto a = model.forward_dynamics(q, qd, tau);
  if (a.ok()) return a.qdd;
  ++refused;
  w.skip();
  return std::nullopt;
}
}  // namespace detail

// M(q) = M(q)ᵀ. Worst: max |M − Mᵀ| relative to max |M|.
template <class ModelT>
Evidence check_symmetry(const ModelT& model, const SampleSet& set) {
  Evidence e =
      make_evidence("model.symmetry", "eq. (1): M(q) symmetric", {PaperItem::Eq1}, "M(q) = M(q)^T over the box");
  e.worst_label = "max |M - M^T| / max(1, max |M|)";
  WorstTracker w(1e-12);
  for (const auto& s : set.points) {
    const Mat3<double> M = model.M(s.q);
    w.offer((M - M.transpose()).cwiseAbs().maxCoeff() / detail::scale_of(M), [&] {
      return std::map<std::string, std::vector<double>>{{"q", detail::vec(s.q)}};
    });
  }
  detail::finish(e, w, set);
  return e;
}

// (M + Mᵀ)/2 positive definite. Worst: the least eigenvalue found (FAIL when ≤ 0).
template <class ModelT>
Evidence check_positive_definite(const ModelT& model, const SampleSet& set) {
  Evidence e = make_evidence("model.positive_definite", "eq. (1), eq. (5): M(q) positive definite",
                             {PaperItem::Eq1, PaperItem::Eq5}, "least eigenvalue of (M + M^T)/2 > 0 over the box");
  e.worst_label = "min eigenvalue of (M + M^T)/2";
  WorstTracker w(1e-12, /*larger_is_worse=*/false);
  double sup_norm = 0.0;
  std::size_t indefinite = 0, n = 0;
  bool have_sign_change = false;
  for (const auto& s : set.points) {
    const Mat3<double> M = model.M(s.q);
    Eigen::SelfAdjointEigenSolver<Mat3<double>> es;
    es.computeDirect(0.5 * (M + M.transpose()), Eigen::EigenvaluesOnly);
    const double lmin = es.eigenvalues()[0];
    ++n;
    if (!(lmin > 0)) {
      ++indefinite;
      if (!have_sign_change) {
        have_sign_change = true;
        e.notes.push_back("first indefinite point sampled: q = [" + std::to_string(s.q[0]) + ", " +
                          std::to_string(s.q[1]) + ", " + std::to_string(s.q[2]) + "]");
      }
    }
    if (M.allFinite()) sup_norm = std::max(sup_norm, spectral_norm(M));
    w.offer(lmin, [&] { return std::map<std::string, std::vector<double>>{{"q", detail::vec(s.q)}}; });
  }
  detail::finish(e, w, set);
  e.figures["indefinite_fraction"] = n ? static_cast<double>(indefinite) / static_cast<double>(n) : 0.0;
  e.figures["sup_spectral_norm_M"] = sup_norm;
  return e;
}

// xᵀ(Ṁ − 2C)x = 0 for all x, i.e. N + Nᵀ = 0 with N = Ṁ − 2C. INCONCLUSIVE where C is not defined.
template <class ModelT>
Evidence check_skew_symmetry(const ModelT& model, const SampleSet& set) {
  Evidence e = make_evidence("model.skew_symmetry", "eq. (1): Mdot - 2C skew-symmetric", {PaperItem::Eq1},
                             "(Mdot - 2C) + (Mdot - 2C)^T = 0 over the box");
  e.worst_label = "max |N + N^T| / max(1, max |Mdot|), N = Mdot - 2C";
  WorstTracker w(1e-10);
  for (const auto& s : set.points) {
    const auto C = model.C(s.q, s.qd);
    if (!C) {
      w.skip();
      continue;
    }
    const Mat3<double> Md = model.Mdot(s.q, s.qd);
    const Mat3<double> N = Md - 2.0 * (*C);
    w.offer((N + N.transpose()).cwiseAbs().maxCoeff() / detail::scale_of(Md), [&] {
      return std::map<std::string, std::vector<double>>{{"q", detail::vec(s.q)}, {"qd", detail::vec(s.qd)}};
    });
  }
  detail::finish(e, w, set);
  if (w.evaluated() == 0) e.notes.push_back("the model defines no Christoffel matrix C(q, qd): nothing to check");
  return e;
}

// h(q, q̇) = Σ_jk c_ijk q̇_j q̇_k with c_ijk = ½(∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i); and C q̇ = h where C exists.
template <class ModelT>
Evidence check_christoffel(const ModelT& model, const SampleSet& set) {
  Evidence e =
      make_evidence("model.christoffel", "eq. (1)-(2): velocity terms from M", {PaperItem::Eq1, PaperItem::Eq2},
                    "velocity terms h(q,qd) equal those built from the Christoffel symbols of M");
  e.worst_label = "max |h - h_christoffel| / max(1, max|M| |qd|^2)";
  WorstTracker w(1e-10);
  for (const auto& s : set.points) {
    Mat3<double> dM[3];
    for (int k = 0; k < 3; ++k) dM[k] = model.dM_dq(s.q, k);
    Vec3<double> hc = Vec3<double>::Zero();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) hc[i] += 0.5 * (dM[k](i, j) + dM[j](i, k) - dM[i](j, k)) * s.qd[j] * s.qd[k];
    const Vec3<double> h = model.h(s.q, s.qd);
    double r = (h - hc).cwiseAbs().maxCoeff();
    if (const auto C = model.C(s.q, s.qd)) r = std::max(r, ((*C) * s.qd - h).cwiseAbs().maxCoeff());
    const double scale = std::max(1.0, detail::scale_of(model.M(s.q)) * s.qd.squaredNorm());
    w.offer(r / scale, [&] {
      return std::map<std::string, std::vector<double>>{{"q", detail::vec(s.q)},
                                                        {"qd", detail::vec(s.qd)},
                                                        {"h", detail::vec(h)},
                                                        {"h_christoffel", detail::vec(hc)}};
    });
  }
  detail::finish(e, w, set);
  return e;
}

// d/dt (T + U) = q̇ᵀ(τ − f_ext − F) along the forward dynamics (f_ext = 0 here). The left side is the
// derivative of the energy functions along (q̇, q̈), by dual numbers: independent of h, G and the solve.
template <class ModelT>
Evidence check_energy_balance(const ModelT& model, const SampleSet& set) {
  Evidence e = make_evidence("model.energy_balance", "eq. (1): d/dt(T+U) = qd^T (tau - f_ext - F)", {PaperItem::Eq1},
                             "power balance holds along the forward dynamics over the box");
  e.worst_label = "|dE/dt - qd^T(tau - F)| / max(1, |qd| |tau|)";
  WorstTracker w(1e-9);
  const auto dual_model = model.template cast<Dual<double>>();
  std::size_t refused = 0;
  for (const auto& s : set.points) {
    const auto qdd = detail::forward_or_skip(model, s.q, s.qd, s.tau, w, refused);
    if (!qdd) continue;
    const auto qx = make_dual(s.q, s.qd);
    const auto vx = make_dual(s.qd, *qdd);
    const double dE = (dual_model.kinetic_energy(qx, vx) + dual_model.potential_energy(qx)).d;
    const double power = s.qd.dot(s.tau - model.F(s.qd));
    w.offer(std::abs(dE - power) / std::max(1.0, s.qd.norm() * s.tau.norm()), [&] {
      return std::map<std::string, std::vector<double>>{
          {"q", detail::vec(s.q)}, {"qd", detail::vec(s.qd)}, {"tau", detail::vec(s.tau)}, {"qdd", detail::vec(*qdd)}};
    });
  }
  detail::finish(e, w, set, refused);
  return e;
}

// Forward dynamics inverts inverse dynamics: FD(q, q̇, ID(q, q̇, q̈)) = q̈.
template <class ModelT>
Evidence check_round_trip(const ModelT& model, const SampleSet& set) {
  Evidence e = make_evidence("model.round_trip", "eq. (1): forward/inverse dynamics", {PaperItem::Eq1},
                             "FD(q, qd, ID(q, qd, qdd)) = qdd over the box");
  e.worst_label = "max |qdd - FD(ID(qdd))| / max(1, |qdd|)";
  WorstTracker w(1e-9);
  std::size_t refused = 0;
  for (const auto& s : set.points) {
    const Vec3<double> tau = model.inverse_dynamics(s.q, s.qd, s.qdd);
    const auto qdd = detail::forward_or_skip(model, s.q, s.qd, tau, w, refused);
    if (!qdd) continue;
    w.offer((*qdd - s.qdd).cwiseAbs().maxCoeff() / std::max(1.0, s.qdd.norm()), [&] {
      return std::map<std::string, std::vector<double>>{
          {"q", detail::vec(s.q)}, {"qd", detail::vec(s.qd)}, {"qdd", detail::vec(s.qdd)}};
    });
  }
  detail::finish(e, w, set, refused);
  return e;
}

template <class ModelT>
std::vector<Evidence> run_structural_checks(const ModelT& model, const SampleSet& set) {
  return {check_symmetry(model, set),    check_positive_definite(model, set), check_skew_symmetry(model, set),
          check_christoffel(model, set), check_energy_balance(model, set),    check_round_trip(model, set)};
}

// Over a box (the library entry point for model::Model).
std::vector<Evidence> run_structural_checks(const Model<double>& model, const StateBox& box, const SampleSpec& spec);
// At one state, as `afsmc model` prints them.
std::vector<Evidence> pointwise_checks(const Model<double>& model, const Vec3<double>& q, const Vec3<double>& qd);

}  // namespace afsmc::model
