#pragma once
// What the certificates of certify/certificate_registry.hpp share while they run, in registry order: the
// inputs of the run and what each certificate passes to the ones that rest on it (the constants' brackets to
// (9) and (10), (9) and (10) to the decrease, the certified set B to R.settling and R.sampled).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "certify/branch_bound.hpp"
#include "certify/budget.hpp"
#include "certify/certify.hpp"
#include "certify/reaching.hpp"
#include "common/evidence.hpp"
#include "common/progress.hpp"
#include "common/special_values.hpp"
#include "proofs/paper_terms.hpp"

namespace afsmc::certify {

inline bool certified_pass(const Evidence& e) {
  return e.verdict == Verdict::Pass && e.strength == Strength::Certified;
}

// The constants of (9) as brackets (C.O5.mu, C.O9.beta1, C.O9.beta2): proven upper ends and attained lower ends.
struct ProvenConstants {
  std::vector<Evidence> evidence;
  // proven: the brackets' upper ends; upper: × (1 + constant_slack), the constants the conditions use.
  proofs::Constants proven{kNaN, kNaN, kNaN, 0.0}, upper{kNaN, kNaN, kNaN, 0.0}, attained{kNaN, kNaN, kNaN, 0.0};
  bool ok() const { return std::isfinite(upper.beta1) && std::isfinite(upper.beta2) && std::isfinite(upper.mu); }
  // The constants' certificates that are not PASS certified (an inverted bracket, a budget stop, ...): a
  // condition built on them is certified no more than they are.
  std::vector<std::string> uncertified() const {
    std::vector<std::string> ids;
    for (const Evidence& e : evidence)
      if (!certified_pass(e)) ids.push_back(e.id);
    return ids;
  }
};

// F_i ≥ sup |f_i| over the region, f = f_ext + w the structured loop's force (C.O9.force): per joint the
// larger of the sups of f_i and −f_i, bracketed; `used` = the proven ends × (1 + constant_slack), as the
// constants of (9).
struct ProvenForce {
  Evidence evidence;
  Vec3<double> proven = Vec3<double>::Constant(kNaN), used = Vec3<double>::Constant(kNaN),
               attained = Vec3<double>::Constant(kNaN);
  bool ok() const { return used.allFinite(); }
  std::vector<std::string> uncertified() const {
    if (certified_pass(evidence)) return {};
    return {evidence.id};
  }
};

// The pair (9), (10) or (9′), (10′) a decrease is composed from.
struct ConditionPair {
  std::optional<Evidence> bound, adequacy;
  bool certified() const { return bound && adequacy && certified_pass(*bound) && certified_pass(*adequacy); }
  // Why not certified (empty: it is); `ran`: its text when they were not run.
  std::string why(const std::string& ran) const {
    if (!bound || !adequacy) return ran;
    if (!certified_pass(*bound)) return bound->id + " is not certified";
    if (!certified_pass(*adequacy)) return adequacy->id + " is not certified";
    return "";
  }
};

struct CertifyContext {
  // Validates `c` (InputError); every run's boxes go to `boxes` and its progress line to `progress`, both
  // prefixed "certify: "; `ledger`, `recorder` as in certify_obligations.
  CertifyContext(const proofs::ProofSystem& s, const CertifyConfig& c, const SearchedConstants& k,
                 const TrajectoryOptions& t, const Progress& progress, const ProgressFn& boxes,
                 proofs::SearchLedger* ledger, ProofRecorder* recorder)
      : sys(s), config(c), searched(k), trajectory(t), runs(prefixed(boxes, "certify: ")) {
    validate(c);
    budget = budget_of(c, runs, ledger);
    budget.recorder = recorder;
    step = [progress](const std::string& what) {
      if (progress) progress("certify: " + what);
    };
    constants.attained = proofs::Constants{k.beta1, k.beta2, k.mu, 0.0};  // the searches' until a bracket's
  }
  const proofs::ProofSystem& sys;
  const CertifyConfig& config;
  const SearchedConstants& searched;
  const TrajectoryOptions& trajectory;
  Budget budget;                                 // every run's: boxes, ledger, recorder
  ProgressFn runs;                               // the boxes of each run, prefixed
  std::function<void(const std::string&)> step;  // the progress line of a step
  // Passed along in registry order.
  ProvenConstants constants;
  ConditionPair paper, corrected;  // (9), (10) and (9′), (10′)
  std::optional<ProvenForce> force;
  TrajectorySets sets;
};

}  // namespace afsmc::certify
