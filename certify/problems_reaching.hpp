#pragma once
// The branch-and-bound problems of the trajectory certificates (certify/reaching.hpp), on the structured
// closed loop of certify/sliding_rate.hpp, each over a given box of region variables.
#include "certify/branch_bound.hpp"
#include "proofs/closed_loop.hpp"

namespace afsmc::certify {

// sign(s_i)·ṡ_i = s_i ṡ_i/|s_i| over box ∩ {|s_i| ≥ t}: the sliding condition s_i ṡ_i ≤ −η_i|s_i| holds
// there with η_i = −sup (R.reaching with t = φ_i). `on_face`: point values (attained values,
// counterexamples) are taken at face_point(x), on |s_i| = t, so that a counterexample lies on that face
// of B (R.invariant); the enclosures still cover the whole of box ∩ {|s_i| ≥ t} ⊇ the face.
Problem sliding_rate_problem(const proofs::ProofSystem& sys, int joint, const Box& box, double t, bool on_face);

// x moved along ė_i (the only other coordinate s_i depends on besides e_i: λ_i = λ_i(e_i, ė_i)) onto
// s_i = ±t, the sign of s_i(x) (+ at 0), within the box's ė_i range by bisection; empty when no root.
std::vector<double> face_point(const proofs::ProofSystem& sys, int joint, const Box& box, double t,
                               const std::vector<double>& x);

// e_i ė_i on the face e_i = side·ε_i of B, over {|s_i| ≤ σ_i}: the field points inward there where < 0.
// Exact parametrisation: e_i is fixed, ė_i spans the box's range and the domain cuts it to |s_i| ≤ σ_i;
// every other variable is fixed at the box centre, because neither e_i ė_i nor s_i = ė_i + λ_i(e_i, ė_i) e_i
// depends on it (one fuzzy tuner per joint).
Problem error_face_problem(const proofs::ProofSystem& sys, int joint, const Box& box, double side_epsilon,
                           double sigma);

}  // namespace afsmc::certify
