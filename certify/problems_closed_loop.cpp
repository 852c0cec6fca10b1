// Problems along the closed loop (proofs/closed_loop.hpp: the controller on its nominal model, the
// plant's forward dynamics, V̇ by dual numbers), over the box ∩ D where D is the sliding domain: the
// value and the three s_i are enclosed together, s decides the domain and the first splits.
#include <algorithm>
#include <limits>
#include <memory>
#include <optional>

#include "certify/norms.hpp"
#include "certify/problem_inputs.hpp"
#include "certify/problems.hpp"
#include "certify/region_enclosure.hpp"

namespace afsmc::certify {

namespace {

// over_domain: boxes are judged against D (closed when they miss it, split along s first). Otherwise the
// enclosure bounds f over the whole box, a valid upper bound over box ∩ D that needs no splitting of the
// other joints' s (λ̇_i depends on joint i only); attained values still count only at points of D.
//
// switching_floor (V̇ only): on D some |s_i| ≥ t_i, and |s| |sw(s)| is non-decreasing in |s|, so
// Σ K_i s_i sw(s_i) ≥ L_D = min_i K_i t_i |sw(t_i)| there. Where V̇ = drift − Σ K_i s_i sw(s_i)
// (structured_vdot), V̇ ≤ sup drift − max(inf Σ K s sw, L_D) over box ∩ D: a box of the boundary layer's
// neighbourhood, where the drift is small, closes without separating the layer joint by joint.
double switching_floor_of(const proofs::ProofSystem& sys, const SlidingDomain& dom) {
  const auto& sw = sys.controller.switching;
  double floor = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const Interval t(dom.t[i]);
    const Interval k = Interval(sw.K[i]) * t * boost::numeric::abs(control::switching_function(sw.kind, t, sw.phi[i]));
    floor = std::min(floor, k.lower());  // outward-rounded
  }
  return std::max(0.0, floor);
}

template <class ValueOf>
Problem closed_loop_problem(const proofs::ProofSystem& sys, std::string name, Definition definition,
                            std::vector<double> inputs, bool absolute, bool over_domain, ValueOf value_of,
                            bool switching_floor = false) {
  auto sp = std::make_shared<const proofs::ProofSystem>(sys);
  const SlidingDomain dom = sliding_domain(sys);
  const double floor = switching_floor ? switching_floor_of(sys, dom) : 0.0;
  Problem p;
  p.name = std::move(name);
  p.definition = std::move(definition);
  p.box = region_box(sys.region);
  p.inputs = std::move(inputs);
  for (double v : {absolute ? 1.0 : 0.0, over_domain ? 1.0 : 0.0, floor}) p.inputs.push_back(v);
  p.enclose = [sp, dom, absolute, over_domain, value_of, switching_floor, floor](const Box& box) {
    BoxEnclosure out;
    bool structured = false;
    const Enclosures<6> e = enclose_outputs<6>(box, [&](const auto& x, auto& o) {
      using T = std::decay_t<decltype(o[0])>;
      const auto c = proofs::closed_loop(*sp, proofs::unpack_point(x));
      if (!c.ok) return false;
      o[0] = value_of(*sp, c);
      for (int i = 0; i < 3; ++i) o[1 + i] = c.u.s[i];
      structured = c.structured_vdot;
      o[4] = structured ? c.Vdot_drift : T(0.0);
      o[5] = structured ? proofs::switching_power(*sp, c) : T(0.0);
      return true;
    });
    if (!e.ok) return out;
    const std::array<Interval, 3> s{e.value[1], e.value[2], e.value[3]};
    const std::array<std::array<Interval, kVars>, 3> ds{e.gradient[1], e.gradient[2], e.gradient[3]};
    out.ok = true;
    out.domain = over_domain ? classify(dom, s) : Domain::Inside;
    const Interval f = e.value[0];
    std::array<Interval, kVars> g = e.gradient[0];
    bool signed_gradient = true;
    if (absolute) {
      out.value = boost::numeric::abs(f);
      if (f.upper() <= 0) {
        for (auto& x : g) x = -x;
      } else if (f.lower() < 0) {
        for (auto& x : g) x = boost::numeric::hull(x, Interval(-x));
        signed_gradient = false;
      }
    } else {
      out.value = f;
    }
    if (switching_floor && structured && over_domain) {
      const double upper = e.value[4].upper() - std::max(e.value[5].lower(), floor);  // over box ∩ D (above)
      const double up = std::isfinite(upper)
                            ? std::min(out.value.upper(), upper + std::abs(upper) * 0x1p-52 + 0x1p-1074)
                            : out.value.upper();
      if (up >= out.value.lower()) out.value = Interval(out.value.lower(), up);
    }
    if (signed_gradient && out.domain == Domain::Inside) out.gradient.assign(g.begin(), g.end());
    out.smear = smear_of(box, g);
    if (over_domain) {
      const SlidingSplit split = sliding_split(dom, box, s, {e.centre[1], e.centre[2], e.centre[3]}, ds);
      out.split_first = split.variable;
      out.split_at = split.at;
    }
    return out;
  };
  p.point = [sp, dom, absolute, value_of](const std::vector<double>& x) {
    PointValue v;
    const proofs::ClosedLoopPoint<double> c = proofs::closed_loop(*sp, proofs::unpack_point(x));
    if (!c.ok) return v;
    const double f = value_of(*sp, c);
    v.value = absolute ? std::abs(f) : f;
    v.ok = std::isfinite(v.value);
    v.in_domain = in_domain(dom, c.u.s);
    return v;
  };
  return p;
}

}  // namespace

Problem lambda_rate_problem(const proofs::ProofSystem& sys, int joint) {
  return closed_loop_problem(sys, "|lambdadot_" + std::to_string(joint + 1) + "|",
                             {"loop.abs_lambda_rate", {static_cast<double>(joint)}},
                             problem_inputs(sys, {static_cast<double>(joint)}), true, false,
                             [joint](const proofs::ProofSystem&, const auto& c) { return c.lambda_rate[joint]; });
}

Problem adequacy_problem(const proofs::ProofSystem& sys, const proofs::Constants& k) {
  return closed_loop_problem(sys, "RHS(10) - LHS(10)", {"loop.eq10_gap", {k.beta1, k.beta2, k.mu, k.e_smoothing}},
                             constants_inputs(sys, k), false, true, [k](const proofs::ProofSystem& s, const auto& c) {
                               using T = std::decay_t<decltype(c.V)>;
                               return T(proofs::rhs_eq10(k, c) - proofs::switching_power(s, c));
                             });
}

Problem decrease_problem(const proofs::ProofSystem& sys) {
  return closed_loop_problem(
      sys, "dV/dt", {"loop.vdot", {}}, problem_inputs(sys), false, true,
      [](const proofs::ProofSystem&, const auto& c) { return c.Vdot; }, true);
}

Problem own_decrease_problem(const proofs::ProofSystem& sys) {
  return closed_loop_problem(
      sys, "dV/dt", {"loop.vdot_floored", {}}, problem_inputs(sys), false, true,
      [](const proofs::ProofSystem&, const auto& c) { return c.Vdot; }, true);
}

Problem bound_problem(const proofs::ProofSystem& sys, const proofs::Constants& k) {
  return closed_loop_problem(sys, "dV/dt - RHS(9)", {"loop.vdot_minus_rhs9", {k.beta1, k.beta2, k.mu, k.e_smoothing}},
                             constants_inputs(sys, k), false, true, [k](const proofs::ProofSystem& s, const auto& c) {
                               return proofs::vdot_minus_rhs_eq9(s, k, c);
                             });
}

namespace {

std::vector<double> robust_inputs(const proofs::ProofSystem& sys, const proofs::Constants& k, const Vec3<double>& F) {
  std::vector<double> v = constants_inputs(sys, k);
  v.insert(v.end(), F.begin(), F.end());
  return v;
}

}  // namespace

Problem force_problem(const proofs::ProofSystem& sys, int joint, double sign) {
  return closed_loop_problem(
      sys, std::string(sign > 0 ? "" : "-") + "f_" + std::to_string(joint + 1),
      {"loop.force", {static_cast<double>(joint), sign}}, problem_inputs(sys, {static_cast<double>(joint), sign}),
      false, false, [joint, sign](const proofs::ProofSystem& s, const auto& c) {
        using T = std::decay_t<decltype(c.V)>;
        // The same force on every scalar (c.disturbance is set for the structured enclosures only).
        const std::optional<Vec3<T>> f = proofs::structured_disturbance(s.plant, control::nominal_model(s.controller),
                                                                        c.x, c.u.offset_sign, c.u.accel_offset);
        return f ? T(sign * (*f)[joint]) : T(std::numeric_limits<double>::quiet_NaN());
      });
}

Problem robust_bound_problem(const proofs::ProofSystem& sys, const proofs::Constants& k, const Vec3<double>& force) {
  return closed_loop_problem(
      sys, "dV/dt - RHS(9')",
      {"loop.vdot_minus_rhs9_robust", {k.beta1, k.beta2, k.mu, k.e_smoothing, force[0], force[1], force[2]}},
      robust_inputs(sys, k, force), false, true, [k, force](const proofs::ProofSystem& s, const auto& c) {
        return proofs::vdot_minus_rhs_eq9_robust(s, k, force, c);
      });
}

Problem robust_adequacy_problem(const proofs::ProofSystem& sys, const proofs::Constants& k, const Vec3<double>& force) {
  return closed_loop_problem(
      sys, "RHS(10') - LHS(10')",
      {"loop.eq10_robust_gap", {k.beta1, k.beta2, k.mu, k.e_smoothing, force[0], force[1], force[2]}},
      robust_inputs(sys, k, force), false, true,
      [k, force](const proofs::ProofSystem& s, const auto& c) { return proofs::eq10_robust_gap(s, k, force, c); });
}

}  // namespace afsmc::certify
