#include "enclose/lohner.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace afsmc::enclose {
namespace {

using boost::numeric::median;
using boost::numeric::width;

Interval exact(double x) { return Interval(x, x); }

IMatX lift(const Eigen::MatrixXd& m) {
  IMatX r(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = exact(m(i, j));
  return r;
}
IVecX lift(const Eigen::VectorXd& v) {
  IVecX r(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) r[i] = exact(v[i]);
  return r;
}
// Interval products by explicit loops: one summation order, outward rounding in every term.
IMatX product(const IMatX& a, const IMatX& b) {
  IMatX r(a.rows(), b.cols());
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      Interval s = a(i, 0) * b(0, j);
      for (Eigen::Index k = 1; k < a.cols(); ++k) s += a(i, k) * b(k, j);
      r(i, j) = s;
    }
  return r;
}
IVecX product(const IMatX& a, const IVecX& v) {
  IVecX r(a.rows());
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    Interval s = a(i, 0) * v[0];
    for (Eigen::Index k = 1; k < a.cols(); ++k) s += a(i, k) * v[k];
    r[i] = s;
  }
  return r;
}

Eigen::MatrixXd qr_basis(const IMatX& m, const IVecX& r) {
  const Eigen::Index n = m.rows();
  Eigen::MatrixXd mm(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) mm(i, j) = median(m(i, j));
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::vector<double> key(static_cast<std::size_t>(n));
  for (Eigen::Index j = 0; j < n; ++j)
    key[static_cast<std::size_t>(j)] = mm.col(j).norm() * std::max(width(r[j]), 1e-300);
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return key[static_cast<std::size_t>(a)] > key[static_cast<std::size_t>(b)];
  });
  Eigen::MatrixXd p(n, n);
  for (Eigen::Index j = 0; j < n; ++j) p.col(j) = mm.col(order[static_cast<std::size_t>(j)]);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(p);
  return qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
}

}  // namespace

bool inverse_enclosure(const Eigen::MatrixXd& q, IMatX& inverse) {
  const Eigen::Index n = q.rows();
  const Eigen::MatrixXd b = q.transpose();
  const IMatX bq = product(lift(b), lift(q));
  Interval e_norm(0.0), b_norm(0.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    Interval row(0.0), brow(0.0);
    for (Eigen::Index j = 0; j < n; ++j) {
      row += boost::numeric::abs(Interval(i == j ? 1.0 : 0.0) - bq(i, j));
      brow += boost::numeric::abs(exact(b(i, j)));
    }
    e_norm = boost::numeric::max(e_norm, row);
    b_norm = boost::numeric::max(b_norm, brow);
  }
  if (!(e_norm.upper() < 0.5)) return false;
  const Interval e(e_norm.upper());
  const double rho = (e * b_norm / (1.0 - e)).upper();
  inverse = lift(b);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) inverse(i, j) += Interval(-rho, rho);
  return true;
}

LohnerSet lohner_start(const Eigen::VectorXd& centre, const Eigen::VectorXd& radius) {
  LohnerSet s;
  s.centre = centre;
  s.basis = Eigen::MatrixXd::Identity(centre.size(), centre.size());
  s.r.resize(centre.size());
  for (Eigen::Index i = 0; i < centre.size(); ++i) s.r[i] = Interval(-radius[i], radius[i]);
  s.generators = Eigen::MatrixXd::Zero(centre.size(), 0);
  s.box = lift(centre) + s.r;
  return s;
}

namespace {

// The step for J A given (an enclosure of M̄ A).
LohnerSet step_with(const LohnerSet& set, const IVecX& y, const IMatX& ja, long* qr_fallbacks) {
  const Eigen::Index n = y.size();
  LohnerSet next;
  next.generators = Eigen::MatrixXd::Zero(n, 0);
  next.centre.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) next.centre[i] = median(y[i]);
  next.basis = qr_basis(ja, set.r);
  IMatX q_inv;
  if (!inverse_enclosure(next.basis, q_inv)) {
    ++*qr_fallbacks;
    next.basis = Eigen::MatrixXd::Identity(n, n);
    q_inv = lift(next.basis);
  }
  IVecX offset(n);
  for (Eigen::Index i = 0; i < n; ++i) offset[i] = y[i] - exact(next.centre[i]);
  next.r = product(product(q_inv, ja), set.r) + product(q_inv, offset);
  const IVecX lohner = lift(next.centre) + product(lift(next.basis), next.r);
  const IVecX direct = y + product(ja, set.r);
  next.box.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Interval both = boost::numeric::intersect(lohner[i], direct[i]);
    next.box[i] = boost::numeric::empty(both) ? lohner[i] : both;  // sound sets cannot miss: fail wide
  }
  return next;
}

}  // namespace

LohnerSet lohner_step(const LohnerSet& set, const IVecX& y, const IMatX& jac, long* qr_fallbacks) {
  return step_with(set, y, product(jac, lift(set.basis)), qr_fallbacks);
}

namespace {

Interval symmetric(double r) { return Interval(-r, r); }

// Girard's reduction: while G has more than `max` columns, the least ones (by ‖g‖₁ − ‖g‖∞, the ones a box
// wraps least) are replaced by the diagonal of their box Σ|g| (rounded up).
Eigen::MatrixXd reduce_generators(const Eigen::MatrixXd& g, Eigen::Index max) {
  const Eigen::Index n = g.rows(), m = g.cols();
  if (m <= max) return g;
  std::vector<Eigen::Index> order(static_cast<std::size_t>(m));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::vector<double> key(static_cast<std::size_t>(m));
  for (Eigen::Index j = 0; j < m; ++j)
    key[static_cast<std::size_t>(j)] = g.col(j).lpNorm<1>() - g.col(j).lpNorm<Eigen::Infinity>();
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)];
  });
  const Eigen::Index joined = m - max + n;  // the box takes n columns
  IVecX box = IVecX::Constant(n, Interval(0.0));
  for (Eigen::Index k = 0; k < joined; ++k)
    for (Eigen::Index i = 0; i < n; ++i) box[i] += Interval(std::abs(g(i, order[static_cast<std::size_t>(k)])));
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(n, max);
  for (Eigen::Index k = joined; k < m; ++k) r.col(k - joined) = g.col(order[static_cast<std::size_t>(k)]);
  for (Eigen::Index i = 0; i < n; ++i) r(i, m - joined + i) = box[i].upper();
  return r;
}

// Σ_j |G_ij| per row, rounded up: the zonotope part's box is ±this.
IVecX generator_hull(const Eigen::MatrixXd& g) {
  IVecX h(g.rows());
  for (Eigen::Index i = 0; i < g.rows(); ++i) {
    Interval s(0.0);
    for (Eigen::Index j = 0; j < g.cols(); ++j) s += Interval(std::abs(g(i, j)));
    h[i] = symmetric(s.upper());
  }
  return h;
}

}  // namespace

LohnerSet lohner_step(const LohnerSet& set, const IVecX& y, const IMatX& jac, const IVecX& added,
                      Eigen::Index max_generators, long* qr_fallbacks) {
  // J G g ⊆ mid(J G) g + rad(J G) [−1, 1]: every point matrix J0 of J has J0 G in the interval product J G.
  return zonotope_step(set, y, product(jac, lift(set.basis)), product(jac, lift(set.generators)),
                       Eigen::MatrixXd(y.size(), 0), added, max_generators, qr_fallbacks);
}

LohnerSet zonotope_step(const LohnerSet& set, const IVecX& y, const IMatX& ja, const IMatX& jg,
                        const Eigen::MatrixXd& inputs, const IVecX& added, Eigen::Index max_generators,
                        long* qr_fallbacks) {
  const Eigen::Index n = y.size(), m = set.generators.cols(), p = inputs.cols();
  Eigen::MatrixXd g(n, m + p + n);
  IVecX y_shifted = y;
  for (Eigen::Index i = 0; i < n; ++i) {
    Interval spread(0.0);
    for (Eigen::Index j = 0; j < m; ++j) {
      g(i, j) = median(jg(i, j));
      spread += Interval(
          std::max((Interval(jg(i, j).upper()) - g(i, j)).upper(), (g(i, j) - Interval(jg(i, j).lower())).upper()));
    }
    // a ⊆ mid(a) + [−ρ, ρ], ρ rounded up
    const double mid = median(added[i]);
    spread +=
        Interval(std::max((Interval(added[i].upper()) - mid).upper(), (mid - Interval(added[i].lower())).upper()));
    y_shifted[i] += exact(mid);
    for (Eigen::Index k = 0; k < p; ++k) g(i, m + k) = inputs(i, k);
    for (Eigen::Index k = 0; k < n; ++k) g(i, m + p + k) = i == k ? spread.upper() : 0.0;
  }
  LohnerSet next = step_with(set, y_shifted, ja, qr_fallbacks);
  next.generators = reduce_generators(g, max_generators);
  const IVecX hull = generator_hull(next.generators);
  for (Eigen::Index i = 0; i < n; ++i) next.box[i] += hull[i];
  return next;
}

}  // namespace afsmc::enclose
