#pragma once
// Problem::inputs (certify/branch_bound.hpp) of a problem of `sys`: the gains K (a campaign's study is
// fixed but for K, which the gain searches scale) and the values the problem is built from besides.
#include <initializer_list>
#include <vector>

#include "proofs/closed_loop.hpp"
#include "proofs/paper_terms.hpp"

namespace afsmc::certify {

inline std::vector<double> problem_inputs(const proofs::ProofSystem& sys, std::initializer_list<double> more = {}) {
  const auto& K = sys.controller.switching.K;
  std::vector<double> v{K[0], K[1], K[2]};
  v.insert(v.end(), more.begin(), more.end());
  return v;
}

inline std::vector<double> constants_inputs(const proofs::ProofSystem& sys, const proofs::Constants& k) {
  return problem_inputs(sys, {k.beta1, k.beta2, k.mu, k.e_smoothing});
}

}  // namespace afsmc::certify
