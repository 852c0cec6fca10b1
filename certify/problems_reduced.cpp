// Eq. (10) as a problem in s alone (a sound relaxation of the 22-variable problem).
// RHS(10) − LHS(10) = β2 μ ‖s‖‖e‖ + ½ β1 ‖s‖² − Σ K_i s_i sw(s_i) depends on the region point only through
// s and ‖e‖, and is non-decreasing in ‖e‖ (β2 μ ‖s‖ ≥ 0). Every region point has s ∈ S (an enclosure of s
// over the region, surface_hull) and ‖e‖ ≤ ‖e*‖ (e*_i = the largest |e_i| of the box), and D is a set of s.
// So sup over region ∩ D ≤ sup over s ∈ S ∩ D of g(s) = [the same paper_terms functions at (s, e*)]: g < 0
// on S ∩ D proves (10) over the region. A value of g ≥ 0 at some s proves nothing (that s need not be
// reached): the caller then falls back to the 22-variable problem.
#include <memory>

#include "certify/grad_interval.hpp"
#include "certify/norms.hpp"
#include "certify/problem_inputs.hpp"
#include "certify/problems.hpp"
#include "certify/region_enclosure.hpp"

namespace afsmc::certify {

namespace {

// ±s_i over the whole region box, from the law alone (proofs::law_at, the closed loop's own call).
Problem surface_problem(const proofs::ProofSystem& sys, int joint, double sign) {
  auto sp = std::make_shared<const proofs::ProofSystem>(sys);
  Problem p;
  p.name = std::string(sign > 0 ? "" : "-") + "s_" + std::to_string(joint + 1);
  p.definition = {"surface", {static_cast<double>(joint), sign}};
  p.box = region_box(sys.region);
  p.inputs = problem_inputs(sys, {static_cast<double>(joint), sign});
  p.enclose = [sp, joint, sign](const Box& box) {
    const Enclosures<1> e = enclose_outputs<1>(box, [&](const auto& x, auto& o) {
      using T = std::decay_t<decltype(x[0])>;
      o[0] = T(sign * proofs::law_at(*sp, proofs::unpack_point(x)).s[joint]);
      return true;
    });
    return first_output(box, e);
  };
  p.point = [sp, joint, sign](const std::vector<double>& x) {
    PointValue v;
    v.value = sign * proofs::law_at(*sp, proofs::unpack_point(x)).s[joint];
    v.ok = std::isfinite(v.value);
    v.in_domain = true;
    return v;
  };
  return p;
}

using G3 = GradInterval<3>;

}  // namespace

SurfaceHull surface_hull(const proofs::ProofSystem& sys, const Budget& b) {
  SurfaceHull h;
  h.ok = true;
  for (int i = 0; i < 3; ++i) {
    double ends[2];
    for (int k = 0; k < 2; ++k) {
      const Problem p = surface_problem(sys, i, k == 0 ? 1.0 : -1.0);
      const Result r = bracket_sup(p, kSurfaceTolerance, with_role(b, "hull " + p.name));
      h.boxes += r.boxes;
      ends[k] = r.upper;  // proven whatever the bracket's width
      h.ok = h.ok && std::isfinite(r.upper);
    }
    h.s[i] = h.ok ? Interval(-ends[1], ends[0]) : Interval::whole();
  }
  return h;
}

Vec3<double> largest_error(const proofs::Region& r) {
  std::vector<double> lo, hi;
  proofs::region_bounds(r, lo, hi);
  Vec3<double> e;
  for (int i = 0; i < 3; ++i) e[i] = std::max(std::abs(lo[proofs::block::e[i]]), std::abs(hi[proofs::block::e[i]]));
  return e;
}

namespace {

// The relaxation's problem over the hull for a value g(s, e*): RHS(10) − LHS(10), or (10′)'s with F.
template <class Value>
Problem reduced_problem(const proofs::ProofSystem& sys, const proofs::Constants& k, const SurfaceHull& hull,
                        std::string name, Definition definition, Value value) {
  auto sp = std::make_shared<const proofs::ProofSystem>(sys);
  const SlidingDomain dom = sliding_domain(sys);
  const Vec3<double> e_star = largest_error(sys.region);
  Problem p;
  p.name = std::move(name);
  p.definition = std::move(definition);
  p.inputs = constants_inputs(sys, k);  // the hull is the box
  for (int i = 0; i < 3; ++i) {
    p.box.lo.push_back(hull.s[i].lower());
    p.box.hi.push_back(hull.s[i].upper());
  }
  p.enclose = [sp, dom, e_star, value](const Box& box) {
    BoxEnclosure out;
    const std::vector<double> c = box.centre();
    Deviations<3> dev;
    for (int j = 0; j < 3; ++j) dev.set(j, box.side(j), c[j]);
    Vec3<G3> s;
    for (int j = 0; j < 3; ++j) s[j] = G3::variable(box.side(j), c[j], j, &dev);
    const G3 f = value(*sp, s, e_star);
    if (!bounded(f.v)) return out;
    out.ok = true;
    out.value = f.v;
    out.domain = classify(dom, {s[0].v, s[1].v, s[2].v});
    std::array<Interval, 3> g{f.g[0], f.g[1], f.g[2]};
    for (int j = 0; j < 3; ++j)
      if (box.width(j) <= 0) g[j] = Interval(0.0);
    if (out.domain == Domain::Inside) out.gradient.assign(g.begin(), g.end());
    for (int j = 0; j < 3; ++j) out.smear.push_back(box.width(j) > 0 ? magnitude(g[j]) * box.width(j) : 0.0);
    // The variables are the s_i: split first a straddled edge (0 or ±t_i) of the widest weighted s_i, at it.
    double widest = 0.0;
    for (int i = 0; i < 3; ++i) {
      for (double edge : {0.0, dom.t[i], -dom.t[i]}) {
        const double w = dom.weight[i] * box.width(i);
        if (box.lo[i] < edge && box.hi[i] > edge && w > widest) {
          widest = w;
          out.split_first = i;
          out.split_at = edge;
        }
      }
    }
    return out;
  };
  p.point = [sp, dom, e_star, value](const std::vector<double>& x) {
    PointValue v;
    const Vec3<double> s(x[0], x[1], x[2]);
    v.value = value(*sp, s, e_star);
    v.ok = std::isfinite(v.value);
    v.in_domain = in_domain(dom, s);
    return v;
  };
  return p;
}

}  // namespace

Problem adequacy_reduced_problem(const proofs::ProofSystem& sys, const proofs::Constants& k, const SurfaceHull& hull) {
  const Vec3<double> e = largest_error(sys.region);
  return reduced_problem(sys, k, hull, "RHS(10) - LHS(10) over (s, max ||e||)",
                         {"reduced.eq10_gap", {k.beta1, k.beta2, k.mu, k.e_smoothing, e[0], e[1], e[2]}},
                         [k](const proofs::ProofSystem& s, const auto& sv, const Vec3<double>& e_star) {
                           return proofs::eq10_gap_at(s, k, sv, e_star);
                         });
}

Problem robust_adequacy_reduced_problem(const proofs::ProofSystem& sys, const proofs::Constants& k,
                                        const Vec3<double>& force, const SurfaceHull& hull) {
  const Vec3<double> e = largest_error(sys.region);
  Problem p = reduced_problem(sys, k, hull, "RHS(10') - LHS(10') over (s, max ||e||)",
                              {"reduced.eq10_robust_gap",
                               {k.beta1, k.beta2, k.mu, k.e_smoothing, e[0], e[1], e[2], force[0], force[1], force[2]}},
                              [k, force](const proofs::ProofSystem& s, const auto& sv, const Vec3<double>& e_star) {
                                return proofs::eq10_robust_gap_at(s, k, force, sv, e_star);
                              });
  p.inputs.insert(p.inputs.end(), force.begin(), force.end());
  return p;
}

}  // namespace afsmc::certify
