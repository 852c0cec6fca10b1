#include <string>

#include "common/field_checks.hpp"
#include "common/limits.hpp"
#include "common/text.hpp"
#include "proofs/region.hpp"

namespace afsmc::proofs {

using checks::at;

void validate(const Region& c, const std::string& path) {
  checks::finite(c.q_lo, path + ".q_lo");
  checks::finite(c.q_hi, path + ".q_hi");
  for (int i = 0; i < 3; ++i)
    checks::require(c.q_lo[i] <= c.q_hi[i], at(path + ".q_lo", i),
                    "must be <= " + at(path + ".q_hi", i) + " (got " + format_number(c.q_lo[i]) + " > " +
                        format_number(c.q_hi[i]) + ")");
  checks::non_negative(c.qd_max, path + ".qd_max");
  checks::non_negative(c.e_max, path + ".e_max");
  checks::non_negative(c.ed_max, path + ".ed_max");
  checks::non_negative(c.qdd_des_max, path + ".qdd_des_max");
  checks::non_negative(c.fext_max, path + ".fext_max");
  checks::fraction(c.parameter_deviation, path + ".parameter_deviation");
}

void validate(const ProofConfig& c, const std::string& path) {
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
