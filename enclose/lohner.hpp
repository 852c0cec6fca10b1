#pragma once
// Lohner's coordinate change for a sequence of mean-value steps x_{k+1} ∈ y_k + J_k (x_k − x̂_k): the set is
// kept as x̂ + A r (A an orthogonal matrix, r an interval vector) instead of a box, and A_{k+1} is the Q of a
// QR factorisation of mid(J_k A_k) with its columns ordered by length times the set's extent along them, so
// a set that the map rotates and shears is not re-wrapped into a bigger box at every step (the wrapping
// effect); the box of the set is still computed each step, for the next evaluation.
#include <Eigen/Core>

#include "common/scalar.hpp"

namespace afsmc::enclose {

using IVecX = Eigen::Matrix<Interval, Eigen::Dynamic, 1>;
using IMatX = Eigen::Matrix<Interval, Eigen::Dynamic, Eigen::Dynamic>;

struct LohnerSet {
  Eigen::VectorXd centre;  // x̂
  Eigen::MatrixXd basis;   // A
  IVecX r;
  // G: the set is x̂ + A r + G g, g ∈ [−1, 1]^m (a zonotope part, m = 0 without a bounded disturbance). What an
  // unknown input adds at every step is kept here, mapped by mid(J) exactly instead of wrapped into r through A⁻¹.
  Eigen::MatrixXd generators;
  IVecX box;  // x̂ + A r (intersected with the step's direct form y + J A r) + G [−1, 1]^m
};

// The set centre + [−radius, radius] componentwise (A = I).
LohnerSet lohner_start(const Eigen::VectorXd& centre, const Eigen::VectorXd& radius);

// The next set from x_{k+1} ∈ y + J (x_k − x̂_k) for x_k in `set` (y and J enclosures). `qr_fallbacks` counts
// the steps whose Q failed its inverse check (then A = I: the plain box form, still sound).
LohnerSet lohner_step(const LohnerSet& set, const IVecX& y, const IMatX& jac, long* qr_fallbacks);

// The same with x_{k+1} ∈ y + J (x_k − x̂_k) + a, `a` a box (an input's effect within the step): G_{k+1} =
// [mid(J G_k), diag(ρ + rad a)] with ρ the radius of J G_k [−1, 1] around mid(J G_k) g, mid(a) added to y, and
// the least generators (Girard's ‖·‖₁ − ‖·‖∞) joined into one box while there are more than `max_generators`.
LohnerSet lohner_step(const LohnerSet& set, const IVecX& y, const IMatX& jac, const IVecX& added,
                      Eigen::Index max_generators, long* qr_fallbacks);

// The same with J A and J G given (enclosures of M̄ A and M̄ G, n × n and n × m), and `inputs`, point generators
// of what else the step adds besides `added`: G_{k+1} = [mid(J G), inputs, diag(ρ + rad a)].
LohnerSet zonotope_step(const LohnerSet& set, const IVecX& y, const IMatX& ja, const IMatX& jg,
                        const Eigen::MatrixXd& inputs, const IVecX& added, Eigen::Index max_generators,
                        long* qr_fallbacks);

// An enclosure of Q⁻¹ for a point matrix Q that is orthogonal in floating point (B = Qᵀ, E = I − BQ, and
// ‖Q⁻¹ − B‖∞ ≤ ‖E‖‖B‖/(1 − ‖E‖)); false when ‖E‖∞ ≥ ½.
bool inverse_enclosure(const Eigen::MatrixXd& q, IMatX& inverse);

}  // namespace afsmc::enclose
