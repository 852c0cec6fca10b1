#pragma once
// Enclosures of functions of the proof region's variables (proofs/region_point.hpp), evaluated by the
// one templated implementation (model, controller, closed loop) on two scalars:
//   GradInterval over the box  → the value at the centre, the range over the box, the gradient's range;
//   double                      → point values (attained values and counterexamples).
// The enclosure returned is the natural extension intersected with the centred form
// f(c) + Σ_j ∂_j f(X)(X_j − c_j), at every intermediate step; both contain the range, so their
// intersection does.
#include <array>
#include <limits>
#include <vector>

#include "certify/box.hpp"
#include "certify/branch_bound.hpp"
#include "certify/grad_interval.hpp"
#include "proofs/closed_loop.hpp"

namespace afsmc::certify {

inline constexpr int kVars = proofs::kRegionVariables;
using Grad = GradInterval<kVars>;

template <std::size_t K>
struct Enclosures {
  bool ok = false;
  std::array<Interval, K> centre;  // at the box centre
  std::array<Interval, K> value;
  std::array<std::array<Interval, kVars>, K> gradient;
};

// The root box of the region (proofs::region_bounds).
Box region_box(const proofs::Region& r);

// f(x, out) -> bool for x a std::vector<T> of the region variables; out: K values. One pass on Grad: every
// value is already the natural extension tightened by the centred form at each step (grad_interval.hpp).
template <std::size_t K, class F>
Enclosures<K> enclose_outputs(const Box& box, const F& f) {
  Enclosures<K> r;
  const std::vector<double> c = box.centre();
  Deviations<kVars> dev;
  for (int j = 0; j < kVars; ++j) dev.set(j, box.side(j), c[j]);
  std::vector<Grad> xg(kVars);
  for (int j = 0; j < kVars; ++j) xg[j] = Grad::variable(box.side(j), c[j], j, &dev);
  std::array<Grad, K> og;
  if (!f(xg, og)) return r;
  for (std::size_t k = 0; k < K; ++k) {
    if (!bounded(og[k].v)) return r;
    r.centre[k] = og[k].c;
    r.value[k] = og[k].v;
    r.gradient[k] = og[k].g;
    for (int j = 0; j < kVars; ++j)
      if (box.width(j) <= 0) r.gradient[k][j] = Interval(0.0);
  }
  r.ok = true;
  return r;
}

// The set D of the conditions: some |s_i| ≥ t_i, t_i = φ_i outside the boundary layer (sat, tanh with
// region.outside_boundary_layer), otherwise t_i = proof.orthant_margin (s ≠ 0 up to δ).
struct SlidingDomain {
  std::array<double, 3> t{};
  std::array<double, 3> weight{1.0, 1.0, 1.0};  // how much a width of s_i costs: K_i/φ_i (sat, tanh), K_i (sign)
};
SlidingDomain sliding_domain(const proofs::ProofSystem& sys);
bool in_domain(const SlidingDomain& d, const Vec3<double>& s);
Domain classify(const SlidingDomain& d, const std::array<Interval, 3>& s);
// The variable to split first when some s_i straddles 0 or a band edge ±t_i (variable −1: none): for the
// straddling s_i of largest weight_i·width, the variable with the largest |∂s_i/∂x_j|·w_j, cut where the
// linearisation of s_i at the centre crosses the straddled edge nearest to s_i(c) (so that each part keeps
// one side of it, as far as the linearisation goes).
struct SlidingSplit {
  int variable = -1;
  double at = std::numeric_limits<double>::quiet_NaN();
};
SlidingSplit sliding_split(const SlidingDomain& d, const Box& box, const std::array<Interval, 3>& s,
                           const std::array<Interval, 3>& s_centre,
                           const std::array<std::array<Interval, kVars>, 3>& ds);

// Split scores |∂f/∂x_j|·w_j.
std::vector<double> smear_of(const Box& box, const std::array<Interval, kVars>& g);

// Output 0 of e as a problem's enclosure over the box, whose domain there is `domain` (the gradient kept
// only Inside, where it may decide monotonicity); not ok when e is not.
template <std::size_t K>
BoxEnclosure first_output(const Box& box, const Enclosures<K>& e, Domain domain = Domain::Inside) {
  BoxEnclosure out;
  if (!e.ok) return out;
  out.ok = true;
  out.domain = domain;
  out.value = e.value[0];
  if (domain == Domain::Inside) out.gradient.assign(e.gradient[0].begin(), e.gradient[0].end());
  out.smear = smear_of(box, e.gradient[0]);
  return out;
}

}  // namespace afsmc::certify

namespace afsmc::proofs {
// The closed loop on the enclosure scalar, compiled once (region_enclosure.cpp).
extern template ClosedLoopPoint<certify::Grad> closed_loop(const ProofSystem&, const RegionPoint<certify::Grad>&);
}  // namespace afsmc::proofs
