#include "common/evidence.hpp"

#include <cmath>

namespace afsmc {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "PASS";
    case Verdict::Fail: return "FAIL";
    case Verdict::Inconclusive: return "INCONCLUSIVE";
  }
  return "INCONCLUSIVE";
}

Verdict combine(Verdict a, Verdict b) {
  if (a == Verdict::Fail || b == Verdict::Fail) return Verdict::Fail;
  if (a == Verdict::Inconclusive || b == Verdict::Inconclusive) return Verdict::Inconclusive;
  return Verdict::Pass;
}

Evidence make_evidence(std::string id, std::string equation, std::string claim) {
  Evidence e;
  e.id = std::move(id);
  e.equation = std::move(equation);
  e.claim = std::move(claim);
  return e;
}

Verdict judge(double worst, double tolerance, std::size_t samples, bool larger_is_worse) {
  if (samples == 0 || !std::isfinite(worst) || !std::isfinite(tolerance)) return Verdict::Inconclusive;
  const bool bad = larger_is_worse ? worst > tolerance : worst < tolerance;
  return bad ? Verdict::Fail : Verdict::Pass;
}

Verdict overall(const std::vector<Evidence>& ev) {
  if (ev.empty()) return Verdict::Inconclusive;
  Verdict v = Verdict::Pass;
  for (const auto& e : ev) v = combine(v, e.verdict);
  return v;
}

}  // namespace afsmc
