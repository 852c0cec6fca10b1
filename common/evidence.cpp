#include "common/evidence.hpp"

#include <cmath>

namespace afsmc {

Strength weakest(Strength a, Strength b) {
  // Certified > Searched > Sampled; Identity, Simulated and Fact are of another kind: a mix is as weak as
  // sampling unless both agree.
  if (a == b) return a;
  auto rank = [](Strength s) {
    switch (s) {
      case Strength::Certified: return 0;
      case Strength::Fact: return 0;
      case Strength::Searched: return 1;
      case Strength::Identity: return 2;
      case Strength::Sampled: return 3;
      case Strength::Simulated: return 4;
    }
    return 4;
  };
  return rank(a) >= rank(b) ? a : b;
}

Verdict combine(Verdict a, Verdict b) {
  if (a == Verdict::Fail || b == Verdict::Fail) return Verdict::Fail;
  if (a == Verdict::Inconclusive || b == Verdict::Inconclusive) return Verdict::Inconclusive;
  return Verdict::Pass;
}

Evidence make_evidence(std::string id, std::string equation, PaperItems paper_items, std::string claim) {
  Evidence e;
  e.id = std::move(id);
  e.equation = std::move(equation);
  e.paper_items = std::move(paper_items);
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
