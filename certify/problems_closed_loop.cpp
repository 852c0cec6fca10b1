// Problems along the closed loop (proofs/closed_loop.hpp: the controller on its nominal model, the
// plant's forward dynamics, V̇ by dual numbers), over the box ∩ D where D is the sliding domain: the
// value and the three s_i are enclosed together, s decides the domain and the first splits.
#include <memory>

#include "certify/norms.hpp"
#include "certify/problems.hpp"
#include "certify/region_enclosure.hpp"

namespace afsmc::certify {

namespace {

// over_domain: boxes are judged against D (closed when they miss it, split along s first). Otherwise the
// enclosure bounds f over the whole box, a valid upper bound over box ∩ D that needs no splitting of the
// other joints' s (λ̇_i depends on joint i only); attained values still count only at points of D.
template <class ValueOf> Problem closed_loop_problem(const proofs::ProofSystem& sys, std::string name, bool absolute,
                                                     bool over_domain, ValueOf value_of) {
  auto sp = std::make_shared<const proofs::ProofSystem>(sys);
  const SlidingDomain dom = sliding_domain(sys);
  Problem p;
  p.name = std::move(name);
  p.box = region_box(sys.region);
  p.enclose = [sp, dom, absolute, over_domain, value_of](const Box& box) {
    BoxEnclosure out;
    const Enclosures<4> e = enclose_outputs<4>(box, [&](const auto& x, auto& o) {
      const auto c = proofs::closed_loop(*sp, proofs::unpack_point(x));
      if (!c.ok) return false;
      o[0] = value_of(*sp, c);
      for (int i = 0; i < 3; ++i) o[1 + i] = c.u.s[i];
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
    const proofs::ClosedLoop<double> c = proofs::closed_loop(*sp, proofs::unpack_point(x));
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
  return closed_loop_problem(sys, "|lambdadot_" + std::to_string(joint + 1) + "|", true, false,
                             [joint](const proofs::ProofSystem&, const auto& c) { return c.lambda_rate[joint]; });
}

Problem adequacy_problem(const proofs::ProofSystem& sys, const proofs::Constants& k) {
  return closed_loop_problem(sys, "RHS(10) - LHS(10)", false, true, [k](const proofs::ProofSystem& s, const auto& c) {
    using T = std::decay_t<decltype(c.V)>;
    return T(proofs::rhs_eq10(k, c) - proofs::switching_power(s, c));
  });
}

Problem decrease_problem(const proofs::ProofSystem& sys) {
  return closed_loop_problem(sys, "dV/dt", false, true, [](const proofs::ProofSystem&, const auto& c) { return c.Vdot; });
}

Problem bound_problem(const proofs::ProofSystem& sys, const proofs::Constants& k) {
  return closed_loop_problem(sys, "dV/dt - RHS(9)", false, true, [k](const proofs::ProofSystem& s, const auto& c) {
    return proofs::vdot_minus_rhs_eq9(s, k, c);
  });
}

}  // namespace afsmc::certify
