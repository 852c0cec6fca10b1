#pragma once
// The functions that the certificates' branch-and-bound runs bound, rebuilt by the checker from a run's kind
// and parameters (certify/proof_log.hpp Definition) and the study alone, on the checker's arithmetic
// (check/ball.hpp, check/centred.hpp). Each is the definitional form: the templated model, law and closed
// loop of proofs/ evaluated as they are written (the closed loop's forward dynamics and V̇ by dual numbers,
// never a structured or factored form), so a factoring that drops a term cannot certify itself.
//
// Kinds (parameters in brackets):
//   matrix.norm.M, matrix.norm.Mdot   ‖M(q)‖₂, ‖Ṁ(q, q̇)‖₂ of the plant over the whole box
//   matrix.neg_lambda_min.M           −λ_min((M + Mᵀ)/2) over the whole box
//   loop.abs_lambda_rate [joint]      |λ̇_joint| along the closed loop, over the whole box (D only for points)
//   loop.eq10_gap [β1 β2 μ ε]         RHS(10) − LHS(10) over box ∩ D
//   loop.vdot                         V̇ over box ∩ D
//   loop.vdot_minus_rhs9 [β1 β2 μ ε]  V̇ − RHS(9) over box ∩ D
//   surface [joint sign]              sign · s_joint (the law's s = ė + λ∘e), whole box
//   reduced.eq10_gap [β1 β2 μ ε e*]   RHS(10) − LHS(10) at (s, e*) over a box of s ∩ D (3 variables)
//   sliding_rate [joint t on_face]    sign(s_joint) ṡ_joint (ṡ along the motion) over box ∩ {|s_joint| ≥ t}
//   error_face [joint ±ε σ]           e_joint ė_joint over box ∩ {|s_joint| ≤ σ}
//   sampled.rate [q joint sign h0 h1 h2]  sign · (M⁻¹τ̇_eq)_joint (q 0), ṡ_joint (q 1) or ∂λ_joint/∂ė_joint (q 2)
//                                     under a zero-order hold |Δτ_j| ≤ h_j (check/loop.hpp checker_sampled)
// D: some |s_i| ≥ t_i, t_i = φ_i outside the boundary layer (sat, tanh with region.outside_boundary_layer),
// else proof.orthant_margin.
#include <functional>
#include <string>
#include <vector>

#include "certify/box.hpp"
#include "certify/proof_log.hpp"
#include "check/ball.hpp"
#include "check/centred.hpp"
#include "proofs/closed_loop.hpp"

namespace afsmc::check {

// The box's variables as centred forms over it; `frame` must outlive them (they point at it).
template <int N>
struct BoxVariables {
  Frame<N> frame;
  std::vector<Centred<N>> x;
  explicit BoxVariables(const certify::Box& b) {
    const std::vector<double> c = b.centre();
    for (int j = 0; j < N; ++j) {
      frame.offset[j] = Ball::between(b.lo[j], b.hi[j]) - Ball(c[j]);
      if (b.hi[j] > b.lo[j]) frame.wide |= Dependence{1} << j;
    }
    x.resize(N);
    for (int j = 0; j < N; ++j) x[j] = Centred<N>::variable(Ball::between(b.lo[j], b.hi[j]), c[j], j, &frame);
  }
  BoxVariables(const BoxVariables&) = delete;
  BoxVariables& operator=(const BoxVariables&) = delete;
};

enum class Side { Inside, Partial, Outside };  // a box against the run's domain D

struct Enclosed {
  bool ok = false;            // every value finite over the box
  Ball value;                 // f over the box
  std::vector<Ball> slope;    // ∂f/∂x_j over the box (one per variable; empty: not available)
  std::vector<double> smear;  // how much f may vary along each side (for choosing a cut; empty: the slopes')
  Side side = Side::Inside;   // where D is the whole box: Inside
};

struct AtPoint {
  bool ok = false;
  bool in_domain = false;
  Ball value;
};

struct Function {
  std::string kind;
  std::size_t variables = 0;
  std::function<Enclosed(const certify::Box&)> over;      // thread-safe
  std::function<AtPoint(const std::vector<double>&)> at;  // thread-safe
};

// InputError naming `path` for an unknown kind or a wrong number of parameters.
Function function_of(const proofs::ProofSystem& sys, const certify::Definition& d, const std::string& path);

// The thresholds t_i of D (see above).
Vec3<double> domain_thresholds(const proofs::ProofSystem& sys);

// Sound bounds of an interval matrix (every matrix with entries in the balls), the checker's own:
// ‖A‖₂ ≤ sqrt(ρ(BᵀB)), B = entrywise magnitudes, ρ by Collatz–Wielandt; λ_min of the symmetric part by
// Gershgorin (lower) and the least diagonal entry (upper).
double norm_upper(const Mat3<Ball>& a);
double lambda_min_lower(const Mat3<Ball>& a);
double lambda_min_upper(const Mat3<Ball>& a);

}  // namespace afsmc::check
