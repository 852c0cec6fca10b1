#include "certify/composition.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "certify/region_enclosure.hpp"

namespace afsmc::certify {

namespace {

// What the closed loop on the whole region box says about the structure of V̇.
struct RootStructure {
  bool evaluated = false;       // the plant accepted M over the box
  bool structured = false;      // V̇ = drift − Σ K s sw (structured_loop.hpp)
  bool derived_law = false;     // σ = 1: no (1 − σ) λ∘ė term in the drift
  bool no_disturbance = false;  // f_ext is exactly 0 over the box
};

RootStructure root_structure(const proofs::ProofSystem& sys) {
  RootStructure r;
  enclose_outputs<1>(region_box(sys.region), [&](const auto& x, auto& o) {
    using T = std::decay_t<decltype(o[0])>;
    const proofs::RegionPoint<T> p = proofs::unpack_point(x);
    const auto c = proofs::closed_loop(sys, p);
    r.evaluated = c.ok;
    if (!c.ok) return false;
    r.structured = c.structured_vdot;
    r.derived_law = c.u.offset_sign == 1.0;
    // f_ext and a deviated plant's mismatch force alike (the structured forms' disturbance): either puts a
    // s^T f term in the drift that the composition does not bound.
    const auto& f = c.structured_qdd ? c.disturbance : p.fext;
    r.no_disturbance = std::all_of(f.begin(), f.end(), [](const T& fi) { return proofs::exactly_zero(fi); });
    o[0] = c.V;
    return true;
  });
  return r;
}

std::string below(const char* name, double used, double proven) {
  std::ostringstream o;
  o.precision(10);
  o << name << " = " << used << " is not >= its proven upper end " << proven;
  return o.str();
}

double t_min(const proofs::ProofSystem& sys) {
  const SlidingDomain d = sliding_domain(sys);
  return *std::min_element(d.t.begin(), d.t.end());
}

}  // namespace

std::vector<std::string> bound_premises_unmet(const proofs::ProofSystem& sys, const proofs::Constants& used,
                                              const proofs::Constants& proven, bool robust) {
  std::vector<std::string> unmet;
  const RootStructure r = root_structure(sys);
  if (!r.evaluated) {
    unmet.push_back("the closed loop cannot be enclosed on the region box");
    return unmet;
  }
  if (!r.structured)
    unmet.push_back(
        "V-dot is not of the structured form drift - sum K_i s_i sw(s_i) over the box (plant differs "
        "from the nominal model beyond m1, m2, m3, Iz, or M is not proven symmetric)");
  if (!r.derived_law) unmet.push_back("the law is not the derived one (sigma != 1): the drift has a lambda e_dot term");
  if (!r.no_disturbance && !robust)
    unmet.push_back(
        "f_ext (or a deviated plant's mismatch force) is not exactly 0 over the region: the drift has a s^T f term");
  if (sys.controller.kind == control::ControllerKind::Afsmc && !sys.config.lambda_rate_with_control)
    unmet.push_back(
        "beta2 bounds lambda-dot without the control's e_dd (proof.lambda_rate_with_control = false), "
        "not the rate in dV/dt");
  const bool finite = std::isfinite(proven.mu) && std::isfinite(proven.beta1) && std::isfinite(proven.beta2) &&
                      std::isfinite(used.mu) && std::isfinite(used.beta1) && std::isfinite(used.beta2);
  if (!finite) {
    unmet.push_back("a constant has no finite proven bound");
    return unmet;
  }
  // Componentwise ≥ on non-negative doubles: exact, so μβ2 ≥ μ_p β2_p holds in the reals.
  if (!(used.mu >= proven.mu)) unmet.push_back(below("mu", used.mu, proven.mu));
  if (!(used.beta1 >= proven.beta1)) unmet.push_back(below("beta1", used.beta1, proven.beta1));
  if (!(used.beta2 >= proven.beta2)) unmet.push_back(below("beta2", used.beta2, proven.beta2));
  if (!(proven.mu >= 0 && proven.beta2 >= 0)) unmet.push_back("a proven norm bound is negative");
  return unmet;
}

double composed_bound_upper(const proofs::ProofSystem& sys, const proofs::Constants& used,
                            const proofs::Constants& proven) {
  const Interval t(t_min(sys));
  const Interval gap = Interval(proven.beta1) - Interval(used.beta1);  // ≤ 0 under the premises
  // ≤ 0 exactly under the premises (β1 ≥ β1_p); the min drops the 2⁻¹⁰⁷⁴ outward rounding adds to 0 · t².
  return std::min(0.0, (Interval(0.5) * gap * t * t).upper());
}

double composed_decrease_upper(double bound_upper, double adequacy_upper) {
  return (Interval(bound_upper) + Interval(adequacy_upper)).upper();
}

}  // namespace afsmc::certify
