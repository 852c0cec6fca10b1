// Problems of the trajectory certificates: the sliding condition per joint (eq. 7 along the structured
// closed loop) and the inward field on the e-faces of B (ė = s − λ∘e).
#include <cmath>
#include <memory>

#include "certify/problem_inputs.hpp"
#include "certify/problems_reaching.hpp"
#include "certify/region_enclosure.hpp"
#include "certify/sliding_rate.hpp"
#include "common/special_values.hpp"

namespace afsmc::certify {

namespace {

// D = {|s_joint| ≥ t}: the other joints' thresholds at +inf (never in D on their account) and their weights
// at 0 (never split on their account).
SlidingDomain joint_domain(int joint, double t) {
  SlidingDomain d;
  d.t = {kInf, kInf, kInf};
  d.weight = {0.0, 0.0, 0.0};
  d.t[joint] = t;
  d.weight[joint] = 1.0;
  return d;
}

// s_i(e_i, ė_i) in double.
double surface(const proofs::ProofSystem& sys, int joint, const std::vector<double>& x) {
  const proofs::RegionPoint<double> p = proofs::unpack_point(x);
  return control::sliding_surface(p.e, p.ed, control::controller_lambda(sys.controller, p.e, p.ed))[joint];
}

// λ's kinks: fuzzy_normalise clamps e_i at ±e_universe_i and ė_i at ±ed_universe_i, where ∂λ_i/∂ė_i jumps.
// A box across one encloses ∂λ_i/∂ė_i over both sides, however thin it is cut along another variable (the
// Section 4 set of certify/gain_search.hpp: 7 000 thin boxes open along |ė_2| = 2). Cut there first.
SlidingSplit kink_cut(const control::ControllerConfig& c, int joint, const Box& b) {
  SlidingSplit cut;
  if (c.kind != control::ControllerKind::Afsmc) return cut;
  const std::pair<int, double> axes[] = {{proofs::block::e[joint], c.fuzzy.e_universe[joint]},
                                         {proofs::block::ed[joint], c.fuzzy.ed_universe[joint]}};
  for (const auto& [k, u] : axes)
    for (const double edge : {-u, u})
      if (b.lo[k] < edge && edge < b.hi[k]) {
        cut.variable = k;
        cut.at = edge;
        return cut;
      }
  return cut;
}

}  // namespace

std::vector<double> face_point(const proofs::ProofSystem& sys, int joint, const Box& box, double t,
                               const std::vector<double>& x) {
  const double target = surface(sys, joint, x) >= 0 ? t : -t;
  const std::size_t k = 9 + joint;  // ė_joint
  std::vector<double> a = x, b = x;
  a[k] = box.lo[k];
  b[k] = box.hi[k];
  double fa = surface(sys, joint, a) - target, fb = surface(sys, joint, b) - target;
  if (!(std::isfinite(fa) && std::isfinite(fb)) || (fa > 0) == (fb > 0)) return {};
  for (int it = 0; it < 200 && a[k] != b[k]; ++it) {
    std::vector<double> m = a;
    m[k] = a[k] + 0.5 * (b[k] - a[k]);
    if (m[k] == a[k] || m[k] == b[k]) break;
    const double fm = surface(sys, joint, m) - target;
    if ((fm > 0) == (fa > 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  // The end on the outer side (|s_i| ≥ t), so the point is in {|s_i| ≥ t} as the enclosures are.
  const std::vector<double>& out = std::abs(surface(sys, joint, a)) >= t ? a : b;
  return std::abs(surface(sys, joint, out)) >= t ? out : std::vector<double>{};
}

Problem sliding_rate_problem(const proofs::ProofSystem& sys, int joint, const Box& box, double t, bool on_face) {
  auto sp = std::make_shared<const proofs::ProofSystem>(sys);
  const SlidingDomain dom = joint_domain(joint, t);
  Problem p;
  p.name = "sign(s_" + std::to_string(joint + 1) + ") sdot_" + std::to_string(joint + 1);
  p.definition = {"sliding_rate", {static_cast<double>(joint), t, on_face ? 1.0 : 0.0}};
  p.box = box;
  p.inputs = problem_inputs(sys, {static_cast<double>(joint), t, on_face ? 1.0 : 0.0});
  p.enclose = [sp, dom, joint](const Box& b) {
    const SlidingSplit kink = kink_cut(sp->controller, joint, b);
    const Enclosures<4> e = enclose_outputs<4>(b, [&](const auto& x, auto& o) {
      const auto r = sliding_rate(*sp, proofs::unpack_point(x));
      if (!r.ok) return false;
      using T = std::decay_t<decltype(r.s[0])>;
      o[0] = T(sign_of(r.s[joint]) * r.sdot[joint]);  // s ṡ/|s|
      for (int i = 0; i < 3; ++i) o[1 + i] = r.s[i];
      return true;
    });
    if (!e.ok) return BoxEnclosure{};
    const std::array<Interval, 3> s{e.value[1], e.value[2], e.value[3]};
    BoxEnclosure out = first_output(b, e, classify(dom, s));
    const SlidingSplit split = kink.variable >= 0 ? kink
                                                  : sliding_split(dom, b, s, {e.centre[1], e.centre[2], e.centre[3]},
                                                                  {e.gradient[1], e.gradient[2], e.gradient[3]});
    out.split_first = split.variable;
    out.split_at = split.at;
    return out;
  };
  p.point = [sp, dom, joint, box, t, on_face](const std::vector<double>& x0) {
    PointValue v;
    const std::vector<double> x = on_face ? face_point(*sp, joint, box, t, x0) : x0;
    if (x.empty()) return v;
    const SlidingRate<double> r = sliding_rate(*sp, proofs::unpack_point(x));
    if (!r.ok) return v;
    const double s = r.s[joint];
    v.value = (s > 0 ? 1.0 : (s < 0 ? -1.0 : 0.0)) * r.sdot[joint];
    v.ok = std::isfinite(v.value);
    v.in_domain = in_domain(dom, r.s);
    return v;
  };
  return p;
}

Problem error_face_problem(const proofs::ProofSystem& sys, int joint, const Box& box, double side_epsilon,
                           double sigma) {
  auto sp = std::make_shared<const proofs::ProofSystem>(sys);
  Problem p;
  p.name = "e_" + std::to_string(joint + 1) + " edot_" + std::to_string(joint + 1) + " at e_" +
           std::to_string(joint + 1) + " = " + std::to_string(side_epsilon);
  p.inputs = problem_inputs(sys, {static_cast<double>(joint), side_epsilon, sigma});
  p.definition = {"error_face", {static_cast<double>(joint), side_epsilon, sigma}};
  const std::vector<double> c = box.centre();
  p.box = Box{c, c};
  const std::size_t ke = 6 + joint, ked = 9 + joint;
  p.box.lo[ke] = p.box.hi[ke] = side_epsilon;
  p.box.lo[ked] = box.lo[ked];
  p.box.hi[ked] = box.hi[ked];
  auto classify_s = [sigma](const Interval& s) {
    if (s.lower() > sigma || s.upper() < -sigma) return Domain::Outside;
    if (s.lower() >= -sigma && s.upper() <= sigma) return Domain::Inside;
    return Domain::Partial;
  };
  p.enclose = [sp, joint, ke, ked, classify_s](const Box& b) {
    const Enclosures<2> e = enclose_outputs<2>(b, [&](const auto& x, auto& o) {
      const auto pt = proofs::unpack_point(x);
      const auto l = control::controller_lambda(sp->controller, pt.e, pt.ed);
      using T = std::decay_t<decltype(l[0])>;
      o[0] = T(x[ke] * x[ked]);             // e_i ė_i
      o[1] = T(x[ked] + l[joint] * x[ke]);  // s_i
      return true;
    });
    if (!e.ok) return BoxEnclosure{};
    return first_output(b, e, classify_s(e.value[1]));
  };
  p.point = [sp, joint, ke, ked, sigma](const std::vector<double>& x) {
    PointValue v;
    const double s = surface(*sp, joint, x);
    v.value = x[ke] * x[ked];
    v.ok = std::isfinite(v.value) && std::isfinite(s);
    v.in_domain = std::abs(s) <= sigma;
    return v;
  };
  return p;
}

}  // namespace afsmc::certify
