#pragma once
// Data only, plus its range check: the operating region over which the stability argument is checked
// (eqs. 5-10) and the settings of the searches.
#include <cstdint>
#include <string>

#include "common/field_checks.hpp"
#include "common/limits.hpp"
#include "common/scalar.hpp"
#include "common/text.hpp"
#include "model/workspace.hpp"

namespace afsmc::proofs {

struct Region {
  Vec3<double> q_lo = model::workspace_q_lo();  // joint positions [rad, m, m]
  Vec3<double> q_hi = model::workspace_q_hi();
  Vec3<double> qd_max{2.0, 2.0, 2.0};       // |q̇_i| ≤
  Vec3<double> e_max{0.5, 0.5, 0.5};        // |e_i| ≤  (tracking errors the argument is asked to cover)
  Vec3<double> ed_max{1.0, 1.0, 1.0};       // |ė_i| ≤
  Vec3<double> qdd_des_max{2.0, 2.0, 2.0};  // |q̈_d,i| ≤
  Vec3<double> fext_max{0.0, 0.0, 0.0};     // |f_ext,i| ≤ (0: the nominal argument of the paper)
  double parameter_deviation = 0.0;         // plant parameters within ×(1 ± this) of the nominal
  bool outside_boundary_layer = true;       // for sat/tanh: check V̇ < 0 only where |s_i| ≥ φ_i for some i
};

struct ProofConfig {
  int starts = 8;  // Ipopt multi-starts per objective and sign orthant
  std::uint64_t seed = 11;
  int samples = 4096;                // random points for the sampled checks and the sampling baseline
  int max_iterations = 300;          // Ipopt max_iter
  double tolerance = 1e-8;           // Ipopt tol
  double orthant_margin = 1e-6;      // δ of the sign-orthant constraints σ_i s_i ≥ δ that keep sign(s) constant
  double identity_tolerance = 1e-9;  // relative residual allowed in the identities of eqs. (6)-(8)
  // true: λ̇ = ∂λ/∂e·ė + ∂λ/∂ė·ë with the ë the control produces (honest). false: ë = 0 in λ̇, the shortcut
  // that ignores that λ̇ depends on the control; O7/O8 then FAIL (used by tests to show they can).
  bool lambda_rate_with_control = true;
  bool extended_quasi_newton_system = true;  // SolverOptions::extended_quasi_newton_system
};

// Throw InputError naming the key (path + ".e_max[1]", ...) and the reason for a value out of range; the
// one check of these settings, whether they come from a study file or from code.
inline void validate(const Region& c, const std::string& path = "region") {
  checks::finite(c.q_lo, path + ".q_lo");
  checks::finite(c.q_hi, path + ".q_hi");
  for (int i = 0; i < 3; ++i)
    checks::require(c.q_lo[i] <= c.q_hi[i], checks::at(path + ".q_lo", i),
                    "must be <= " + checks::at(path + ".q_hi", i) + " (got " + format_number(c.q_lo[i]) + " > " +
                        format_number(c.q_hi[i]) + ")");
  checks::non_negative(c.qd_max, path + ".qd_max");
  checks::non_negative(c.e_max, path + ".e_max");
  checks::non_negative(c.ed_max, path + ".ed_max");
  checks::non_negative(c.qdd_des_max, path + ".qdd_des_max");
  checks::non_negative(c.fext_max, path + ".fext_max");
  checks::fraction(c.parameter_deviation, path + ".parameter_deviation");
}

inline void validate(const ProofConfig& c, const std::string& path = "proof") {
  checks::at_least(c.starts, 1, path + ".starts");
  checks::at_least(c.samples, 1, path + ".samples");
  checks::require(c.samples <= limits::kMaxBoxSamples, path + ".samples",
                  "must be <= " + std::to_string(limits::kMaxBoxSamples) + " (got " + std::to_string(c.samples) + ")");
  checks::at_least(c.max_iterations, 1, path + ".max_iterations");
  checks::positive(c.tolerance, path + ".tolerance");
  checks::positive(c.orthant_margin, path + ".orthant_margin");
  checks::positive(c.identity_tolerance, path + ".identity_tolerance");
}

}  // namespace afsmc::proofs
