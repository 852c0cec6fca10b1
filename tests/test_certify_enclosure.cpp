// Soundness of the enclosures the certificates rest on: on random sub-boxes of the region, every value the
// double code computes at a point of the sub-box lies inside the problem's enclosure (up to that double
// computation's own rounding), and the domain
// verdict (inside / outside D) agrees with the point. The checker is shown to catch an enclosure narrowed
// by 1 %. The derivative type is checked on functions with known derivatives, kinks included.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <functional>
#include <sstream>

#include "campaign/study_systems.hpp"
#include "certify/grad_interval.hpp"
#include "certify/norms.hpp"
#include "certify/problems.hpp"
#include "certify/region_enclosure.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::certify;

namespace {

proofs::ProofSystem default_system() { return campaign::proof_system(study::default_study()); }
// The printed eq. (2) over the workspace of configs/workspace.toml: sin/cos of θ1, an indefinite M.
proofs::ProofSystem printed_workspace() {
  study::Study s = study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/workspace.toml");
  s.plant.variant = model::Variant::Printed;
  return campaign::proof_system(s);
}

// A random sub-box of `root` (some sides degenerate) and random points in it, corners included.
Box sub_box(const Box& root) {
  Box b = root;
  for (std::size_t j = 0; j < root.size(); ++j) {
    if (root.width(j) <= 0) continue;
    const int u1 = *rc::gen::inRange(0, 1001), u2 = *rc::gen::inRange(0, 1001);
    const int k = *rc::gen::inRange(0, 8);  // sometimes a tiny side, sometimes a point
    const double a = std::min(u1, u2) / 1000.0, w = k == 0 ? 0.0 : (k == 1 ? 1e-6 : std::abs(u1 - u2) / 1000.0);
    b.lo[j] = root.lo[j] + a * root.width(j);
    b.hi[j] = std::min(root.hi[j], b.lo[j] + w * root.width(j));
  }
  return b;
}
std::vector<std::vector<double>> points_in(const Box& b, int n) {
  std::vector<std::vector<double>> pts;
  for (int k = 0; k < n; ++k) {
    std::vector<double> x(b.size());
    for (std::size_t j = 0; j < b.size(); ++j) {
      const int u = *rc::gen::inRange(-1, 1002);  // −1 and 1001: the two corners of the side
      x[j] = u < 0 ? b.lo[j] : (u > 1000 ? b.hi[j] : b.lo[j] + u / 1000.0 * b.width(j));
      x[j] = std::min(b.hi[j], std::max(b.lo[j], x[j]));
    }
    pts.push_back(x);
  }
  return pts;
}

struct Finding {
  int evaluated = 0;
  std::string violation;  // empty: every point inside the enclosure
};
// on_domain: the problem judges boxes against D (the conditions); the constants' problems do not.
Finding check(const Problem& p, const Box& b, const std::vector<std::vector<double>>& pts, bool on_domain = false,
              const std::function<Interval(const Interval&)>& distort = {}) {
  Finding f;
  const BoxEnclosure e = p.enclose(b);
  if (!e.ok) return f;
  const Interval v = distort ? distort(e.value) : e.value;
  for (const auto& x : pts) {
    const PointValue pv = p.point(x);
    if (!pv.ok) continue;
    ++f.evaluated;
    std::ostringstream o;
    o.precision(17);
    // The point value is itself a double computation (an eigen-solver, a cancellation in dV/dt) with its
    // own rounding error; the enclosure contains the exact value. Allow 1e-9 relative for that; rounding
    // itself is tested in test_certify_rounding.
    const double slack = 1e-9 * std::max(1.0, std::abs(pv.value));
    // A condition's enclosure bounds f over box ∩ D (dV/dt uses the switching floor of D): points of the box
    // outside D are checked against the lower end only.
    const bool bounded_above = !on_domain || pv.in_domain;
    if (!(v.lower() - slack <= pv.value && (!bounded_above || pv.value <= v.upper() + slack)))
      o << p.name << " = " << pv.value << " outside [" << v.lower() << ", " << v.upper() << "]";
    if (on_domain && e.domain == Domain::Inside && !pv.in_domain) o << p.name << ": box judged inside D, point is not";
    if (on_domain && e.domain == Domain::Outside && pv.in_domain)
      o << p.name << ": box judged outside D, point is in it";
    if (!o.str().empty() && f.violation.empty()) f.violation = o.str();
  }
  return f;
}

// The three |λ̇_i| (over the whole box), then the three conditions (over D).
std::vector<Problem> closed_loop_problems(const proofs::ProofSystem& sys) {
  const proofs::Constants k{86.5, 0.9, 316.0, 0.0};
  return {lambda_rate_problem(sys, 0), lambda_rate_problem(sys, 1), lambda_rate_problem(sys, 2),
          adequacy_problem(sys, k),    decrease_problem(sys),       bound_problem(sys, k)};
}

}  // namespace

TEST_CASE("matrix enclosures contain every point value on random sub-boxes (rapidcheck)", "[certify][soundness]") {
  const proofs::ProofSystem a = default_system(), b = printed_workspace();
  const std::vector<Problem> ps{mass_lambda_min_problem(a), mass_norm_problem(a), mass_rate_norm_problem(a),
                                mass_lambda_min_problem(b), mass_norm_problem(b), mass_rate_norm_problem(b)};
  rc::prop("point values of lambda_min, ||M||, ||Mdot|| lie in the enclosures", [&] {
    for (const Problem& p : ps) {
      const Box box = sub_box(p.box);
      const Finding f = check(p, box, points_in(box, 6));
      if (!f.violation.empty()) RC_FAIL(f.violation);
    }
  });
}

TEST_CASE("closed-loop enclosures contain every point value on random sub-boxes (rapidcheck)", "[certify][soundness]") {
  const proofs::ProofSystem sys = default_system();
  const std::vector<Problem> ps = closed_loop_problems(sys);
  rc::prop("point values of lambdadot_i, RHS(10) - LHS(10), dV/dt, dV/dt - RHS(9) lie in the enclosures", [&] {
    const Box box = sub_box(ps.front().box);
    const auto pts = points_in(box, 4);
    int evaluated = 0;
    for (std::size_t k = 0; k < ps.size(); ++k) {
      const Finding f = check(ps[k], box, pts, k >= 3);
      if (!f.violation.empty()) RC_FAIL(f.violation);
      evaluated += f.evaluated;
    }
    RC_TAG(evaluated > 0 ? "evaluated" : "nothing evaluated");
  });
}

TEST_CASE("closed-loop enclosures are sound on the structured path's variants (rapidcheck)", "[certify][soundness]") {
  // The enclosures take q̈ and V̇ from the law's structure when the plant is the nominal model
  // (proofs/structured_loop.hpp): the printed law (σ = −1), a disturbance f, tanh switching; and the direct
  // path where it is refused (plant deviations).
  std::vector<proofs::ProofSystem> systems;
  for (int k = 0; k < 4; ++k) {
    study::Study s = study::default_study();
    if (k == 0) s.controller.law = control::Law::Printed;
    if (k == 1) s.region.fext_max = Vec3<double>(5.0, 10.0, 5.0);
    if (k == 2) s.controller.switching.kind = control::Switching::Tanh;
    if (k == 3) s.region.parameter_deviation = 0.1;
    systems.push_back(campaign::proof_system(s));
  }
  std::vector<std::vector<Problem>> ps;
  for (const auto& sys : systems) ps.push_back(closed_loop_problems(sys));
  rc::prop("point values lie in the enclosures for each variant", [&] {
    const std::size_t v = *rc::gen::inRange<std::size_t>(0, ps.size());
    const Box box = sub_box(ps[v].front().box);
    const auto pts = points_in(box, 4);
    for (std::size_t k = 0; k < ps[v].size(); ++k) {
      const Finding f = check(ps[v][k], box, pts, k >= 3);
      if (!f.violation.empty()) RC_FAIL(f.violation);
    }
  });
}

TEST_CASE("the soundness check catches an enclosure narrowed by 1 %", "[certify][soundness]") {
  // ||M|| has its supremum at the upper q3 corner: a box with that corner and an upper bound 1 % low.
  const proofs::ProofSystem sys = default_system();
  const Problem p = mass_norm_problem(sys);
  const std::vector<double> corner = [&] {
    std::vector<double> x = p.box.centre();
    x[2] = p.box.hi[2];
    return x;
  }();
  const Finding sound = check(p, p.box, {corner});
  CHECK(sound.evaluated == 1);
  CHECK(sound.violation.empty());
  const Finding narrowed =
      check(p, p.box, {corner}, false, [](const Interval& v) { return Interval(v.lower(), v.upper() * 0.99); });
  CHECK_FALSE(narrowed.violation.empty());
}

TEST_CASE("GradInterval: values and derivatives of smooth functions and kinks are enclosed", "[certify][grad]") {
  using G = GradInterval<2>;
  const Box b{{-0.3, 0.5}, {0.4, 0.9}};
  Deviations<2> dev;
  const std::vector<double> c = b.centre();
  for (int j = 0; j < 2; ++j) dev.set(j, b.side(j), c[j]);
  const G x = G::variable(b.side(0), c[0], 0, &dev), y = G::variable(b.side(1), c[1], 1, &dev);
  auto f = [](const auto& u, const auto& v) {
    using T = std::decay_t<decltype(u)>;
    using std::exp;
    using std::sin;
    return T(sin(T(u * v)) + exp(u) / v - smax(u, T(0.1)) * sabs(u) + sclamp(T(u / 0.2), -1.0, 1.0));
  };
  const G r = f(x, y);
  // Point values and central differences (away from the kinks u = 0, 0.1, ±0.2) lie inside.
  for (double u = -0.3; u <= 0.4001; u += 0.01) {
    for (double v = 0.5; v <= 0.9001; v += 0.05) {
      const double fv = f(u, v);
      CHECK(r.v.lower() <= fv);
      CHECK(fv <= r.v.upper());
      const double h = 1e-7;
      const double du = (f(u + h, v) - f(u - h, v)) / (2 * h), dv = (f(u, v + h) - f(u, v - h)) / (2 * h);
      const bool near_kink = std::abs(u) < 2e-7 || std::abs(u - 0.1) < 2e-7 || std::abs(std::abs(u) - 0.2) < 2e-7;
      if (!near_kink) {
        CHECK(r.g[0].lower() - 1e-5 <= du);
        CHECK(du <= r.g[0].upper() + 1e-5);
        CHECK(r.g[1].lower() - 1e-5 <= dv);
        CHECK(dv <= r.g[1].upper() + 1e-5);
      }
    }
  }
  // The centre value is the function at the centre.
  CHECK(r.c.lower() <= f(c[0], c[1]));
  CHECK(f(c[0], c[1]) <= r.c.upper());
  // A jump (sign) loses the derivative: no centred form across it.
  const G s = sign_of(x);
  CHECK_FALSE(bounded(s.g[0]));
  // The norm keeps a bounded gradient through 0.
  const Vec3<G> v3(x, y - 0.7, G(0.0));
  const G n = enclosure_norm(v3);
  CHECK(bounded(n.g[0]));
  CHECK(n.v.lower() >= 0.0);
  CHECK(n.g[0].lower() >= -1.0 - 1e-12);  // |u_0| ≤ 1, outward-rounded
  CHECK(n.g[0].upper() <= 1.0 + 1e-12);
}

TEST_CASE("GradInterval: derivatives a value does not depend on stay exactly 0 and are skipped, soundly and tighter",
          "[certify][grad]") {
  using G = GradInterval<3>;
  // x, y vary; z is a point (no derivative slot); w would be variable 2 if it had a width.
  const Box b{{-0.3, 0.5, 0.2}, {0.4, 0.9, 0.2}};
  Deviations<3> dev;
  const std::vector<double> c = b.centre();
  for (int j = 0; j < 3; ++j) dev.set(j, b.side(j), c[j]);
  CHECK(dev.active == 0b011u);
  const G x = G::variable(b.side(0), c[0], 0, &dev), y = G::variable(b.side(1), c[1], 1, &dev),
          z = G::variable(b.side(2), c[2], 2, &dev);
  CHECK(z.nz == 0u);
  auto f = [](const auto& u, const auto& v, const auto& w) {
    using T = std::decay_t<decltype(u)>;
    using std::exp;
    using std::sin;
    return T(sin(T(u * w)) + exp(u) / w - smax(u, T(0.1)) * sabs(u) + v * v);
  };
  // A partial value of f that depends on x alone.
  const G only_x = G(sin(G(x * z))) + exp(x) / z;
  CHECK(only_x.nz == 0b001u);
  CHECK(only_x.g[1].lower() == 0.0);
  CHECK(only_x.g[1].upper() == 0.0);
  const G r = f(x, y, z);
  CHECK(r.nz == 0b011u);
  // The same value with a zero-coefficient dependence on y from the start, i.e. the dense propagation of
  // outward-rounded zeros: the sparse enclosure lies inside it.
  const G xd = x + y * 0.0;
  const G dense_x = G(sin(G(xd * z))) + exp(xd) / z;
  CHECK(dense_x.nz == 0b011u);
  CHECK(dense_x.g[1].upper() > 0.0);  // [0, 0] + [0, 0] outward-rounded: no longer exactly 0
  CHECK(dense_x.v.lower() <= only_x.v.lower());
  CHECK(only_x.v.upper() <= dense_x.v.upper());
  // Sound: every point value and derivative (central differences) lies inside.
  for (double u = -0.3; u <= 0.4001; u += 0.01) {
    for (double v = 0.5; v <= 0.9001; v += 0.05) {
      const double fv = f(u, v, 0.2);
      CHECK(r.v.lower() <= fv);
      CHECK(fv <= r.v.upper());
      const double h = 1e-7;
      if (std::abs(u) < 2e-7 || std::abs(u - 0.1) < 2e-7) continue;
      const double du = (f(u + h, v, 0.2) - f(u - h, v, 0.2)) / (2 * h);
      const double dv = (f(u, v + h, 0.2) - f(u, v - h, 0.2)) / (2 * h);
      CHECK(r.g[0].lower() - 1e-5 <= du);
      CHECK(du <= r.g[0].upper() + 1e-5);
      CHECK(r.g[1].lower() - 1e-5 <= dv);
      CHECK(dv <= r.g[1].upper() + 1e-5);
    }
  }
  // A jump loses every active derivative, also those the operand did not depend on; the point stays out.
  const G s = sign_of(x);
  CHECK(x.nz == 0b001u);
  CHECK(s.nz == 0b011u);
  CHECK_FALSE(bounded(s.g[1]));
  CHECK(s.g[2].lower() == 0.0);
  CHECK(s.g[2].upper() == 0.0);
}
