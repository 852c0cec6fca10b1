#include "check/definitions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "check/centred.hpp"
#include "check/loop.hpp"
#include "common/errors.hpp"
#include "common/special_values.hpp"
#include "control/compute_control.hpp"
#include "proofs/paper_terms.hpp"
#include "proofs/region_point.hpp"

namespace afsmc::check {

namespace {

template <int N>
std::vector<Ball> slopes_of(const Centred<N>& f) {
  std::vector<Ball> s(N, Ball(0.0));
  for (const Partial& p : f.d) s[static_cast<std::size_t>(p.j)] = p.d;
  return s;
}

// |f| with the slopes of the branch the whole box is on (none where f changes sign: no monotonicity).
template <int N>
void absolute(Enclosed& e, const Centred<N>& f) {
  e.value = enclosure_abs(f.over);
  if (f.over.nonnegative()) {
    e.slope = slopes_of(f);
  } else if (f.over.nonpositive()) {
    e.slope = slopes_of(f);
    for (Ball& b : e.slope) b = -b;
  } else {
    e.slope.clear();
  }
}

std::vector<Ball> point_balls(const std::vector<double>& x) {
  std::vector<Ball> b;
  b.reserve(x.size());
  for (double v : x) b.emplace_back(v);
  return b;
}

// D = some |s_i| ≥ t_i.
Side sliding_side(const Vec3<double>& t, const std::array<Ball, 3>& s) {
  bool outside = true;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(t[i])) continue;
    if (s[i].lower() >= t[i] || s[i].upper() <= -t[i]) return Side::Inside;
    if (!(s[i].lower() > -t[i] && s[i].upper() < t[i])) outside = false;
  }
  return outside ? Side::Outside : Side::Partial;
}
bool in_sliding(const Vec3<double>& t, const Vec3<double>& s) {
  for (int i = 0; i < 3; ++i)
    if (std::isfinite(t[i]) && std::abs(s[i]) >= t[i]) return true;
  return false;
}

proofs::Constants constants_of(const std::vector<double>& p) { return proofs::Constants{p[0], p[1], p[2], p[3]}; }

void require_params(const certify::Definition& d, std::size_t n, const std::string& path) {
  if (d.params.size() != n)
    throw InputError(path + ".params", "kind \"" + d.kind + "\" takes " + std::to_string(n) + " parameters, got " +
                                           std::to_string(d.params.size()));
}

int joint_of(double v, const std::string& path) {
  if (!(v == 0.0 || v == 1.0 || v == 2.0)) throw InputError(path + ".params[0]", "a joint must be 0, 1 or 2");
  return static_cast<int>(v);
}

// A matrix of the plant over the box or at a point.
enum class Matrix { M, Mdot };
template <class T>
Mat3<T> plant_matrix(const proofs::ProofSystem& sys, Matrix which, const proofs::RegionPoint<T>& p) {
  const model::Model<T> plant = proofs::deviated_plant(sys.plant, p.dev);
  return which == Matrix::M ? plant.M(p.q) : plant.Mdot(p.q, p.qd);
}

Function matrix_function(std::shared_ptr<const proofs::ProofSystem> sp, Matrix which, bool norm) {
  Function f;
  f.variables = proofs::kRegionVariables;
  auto measure = [norm](const Mat3<Ball>& m, Enclosed& e) {
    if (norm) {
      // |a_ii| ≤ ‖A‖₂: a sound lower end; the upper end by Collatz–Wielandt.
      double lo = 0.0;
      for (int i = 0; i < 3; ++i) lo = std::max(lo, enclosure_abs(m(i, i)).lower());
      e.value = Ball::between(lo, norm_upper(m));
    } else {
      e.value = Ball::between(-lambda_min_upper(m), -lambda_min_lower(m));
    }
    e.ok = e.value.finite();
  };
  f.over = [sp, which, measure](const certify::Box& box) {
    BoxVariables<kVars> v(box);
    const Mat3<Region22> m = plant_matrix(*sp, which, proofs::unpack_point(v.x));
    Mat3<Ball> a;
    Enclosed e;
    e.smear.assign(kVars, 0.0);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        a(i, j) = m(i, j).over;
        // The entries' variation along each side: where to cut (a norm has no slope of its own here).
        for (const Partial& p : m(i, j).d) {
          const std::size_t k = static_cast<std::size_t>(p.j);
          e.smear[k] = std::max(e.smear[k], enclosure_abs(p.d).upper() * (box.hi[k] - box.lo[k]));
        }
      }
    measure(a, e);
    return e;
  };
  f.at = [sp, which, measure](const std::vector<double>& x) {
    const Mat3<Ball> m = plant_matrix(*sp, which, proofs::unpack_point(point_balls(x)));
    Enclosed e;
    measure(m, e);
    return AtPoint{e.ok, true, e.value};
  };
  return f;
}

// What a function may narrow of its enclosure over a box with the loop it was computed from (nothing: none).
using Narrowing = std::function<void(Enclosed&, const proofs::ClosedLoopPoint<Region22>&)>;

// A function of the closed loop: value(c) and the domain's s (and thresholds; D the whole box when none).
template <class ValueOf>
Function loop_function(std::shared_ptr<const proofs::ProofSystem> sp, ValueOf value_of, bool absolute_value,
                       bool over_domain, Vec3<double> t, Narrowing narrow = {}) {
  Function f;
  f.variables = proofs::kRegionVariables;
  f.over = [sp, value_of, absolute_value, over_domain, t, narrow](const certify::Box& box) {
    Enclosed e;
    BoxVariables<kVars> v(box);
    const proofs::ClosedLoopPoint<Region22> c = checker_loop(*sp, proofs::unpack_point(v.x));
    if (!c.ok) return e;
    const Region22 g = value_of(*sp, c);
    if (absolute_value) {
      absolute(e, g);
    } else {
      e.value = g.over;
      e.slope = slopes_of(g);
    }
    e.side = over_domain ? sliding_side(t, {c.u.s[0].over, c.u.s[1].over, c.u.s[2].over}) : Side::Inside;
    e.ok = e.value.finite();
    if (narrow && e.ok && e.side != Side::Outside) narrow(e, c);
    return e;
  };
  f.at = [sp, value_of, absolute_value, t](const std::vector<double>& x) {
    AtPoint a;
    const proofs::ClosedLoopPoint<Ball> c = checker_loop(*sp, proofs::unpack_point(point_balls(x)));
    if (!c.ok) return a;
    const Ball g = value_of(*sp, c);
    a.value = absolute_value ? enclosure_abs(g) : g;
    a.ok = a.value.finite();
    Vec3<double> s;
    for (int i = 0; i < 3; ++i) s[i] = c.u.s[i].mid();
    a.in_domain = in_sliding(t, s);
    return a;
  };
  return f;
}

// V̇ over box ∩ D, where the feedback lemma applies also ≤ sup drift − max(inf Σ K s sw, L_D): on D some
// |s_i| ≥ t_i, so Σ K_i s_i sw(s_i) ≥ L_D = min_i K_i t_i |sw(t_i)| (sw odd and non-decreasing), re-derived here.
Function floored_vdot_function(std::shared_ptr<const proofs::ProofSystem> sp, Vec3<double> t) {
  const auto& sw = sp->controller.switching;
  double floor = kInf;
  for (int i = 0; i < 3; ++i) {
    const Ball k =
        Ball(sw.K[i]) * Ball(t[i]) * enclosure_abs(control::switching_function(sw.kind, Ball(t[i]), sw.phi[i]));
    floor = std::min(floor, k.lower());
  }
  floor = std::max(0.0, floor);
  const Narrowing narrow = [sp, floor](Enclosed& e, const proofs::ClosedLoopPoint<Region22>& c) {
    if (!c.structured_vdot) return;
    Ball power(0.0);
    for (int i = 0; i < 3; ++i)
      power += Ball(sp->controller.switching.K[i]) * enclosure_abs(c.u.s[i].over) * enclosure_abs(c.sw[i].over);
    const double up = (c.Vdot_drift.over - Ball(std::max(power.lower(), floor))).upper();
    if (up < e.value.upper() && up >= e.value.lower()) {
      e.value = Ball::between(e.value.lower(), up);
      e.slope = {};  // the floored bound is not the mean-value form's
    }
  };
  return loop_function(
      sp, [](const proofs::ProofSystem&, const auto& c) { return c.Vdot; }, false, true, t, narrow);
}

}  // namespace

Vec3<double> domain_thresholds(const proofs::ProofSystem& sys) {
  const auto& sw = sys.controller.switching;
  const bool layer = sw.kind != control::Switching::Sign && sys.region.outside_boundary_layer;
  Vec3<double> t;
  for (int i = 0; i < 3; ++i) t[i] = layer ? sw.phi[i] : sys.config.orthant_margin;
  return t;
}

namespace {

using SystemPtr = std::shared_ptr<const proofs::ProofSystem>;

// ±1 from a definition's parameter, else an input error at it.
double sign_param(const certify::Definition& d, std::size_t k, const std::string& path) {
  const double sign = d.params[k];
  if (!(sign == 1.0 || sign == -1.0))
    throw InputError(path + ".params[" + std::to_string(k) + "]", "a sign must be 1 or -1");
  return sign;
}

// eqs. (9), (10) and (9′), (10′), the direct differences (no structured drift here): V̇ minus the bound's
// right-hand side, or the condition's right-hand side minus the switching power; the robust forms with the
// power of the force bound F.
Function condition_function(const SystemPtr& sp, const certify::Definition& d, const std::string& path,
                            const Vec3<double>& t) {
  const bool robust = d.kind == "loop.vdot_minus_rhs9_robust" || d.kind == "loop.eq10_robust_gap";
  const bool bound = d.kind == "loop.vdot_minus_rhs9" || d.kind == "loop.vdot_minus_rhs9_robust";
  require_params(d, robust ? 7 : 4, path);
  const proofs::Constants k = constants_of(d.params);
  const Vec3<double> F = robust ? Vec3<double>(d.params[4], d.params[5], d.params[6]) : Vec3<double>::Zero();
  return loop_function(
      sp,
      [k, F, bound, robust](const proofs::ProofSystem& s, const auto& c) {
        using T = std::decay_t<decltype(c.V)>;
        if (!robust)
          return bound ? T(c.Vdot - proofs::rhs_eq9(s, k, c))
                       : T(proofs::rhs_eq10(k, c) - proofs::switching_power(s, c));
        const T power = proofs::force_power(F, c.u.s);
        return bound ? T(c.Vdot - proofs::rhs_eq9(s, k, c) - power)
                     : T(proofs::rhs_eq10(k, c) - proofs::switching_power(s, c) + power);
      },
      false, true, t);
}

// One signed component of the lemma's force f_ext (+ w): NaN, so no leaf is proven, where the lemma does
// not apply.
Function force_function(const SystemPtr& sp, const certify::Definition& d, const std::string& path,
                        const Vec3<double>& t) {
  require_params(d, 2, path);
  const int joint = joint_of(d.params[0], path);
  const double sign = sign_param(d, 1, path);
  return loop_function(
      sp,
      [joint, sign](const proofs::ProofSystem& s, const auto& c) {
        using T = std::decay_t<decltype(c.V)>;
        const std::optional<Vec3<T>> force = lemma_force(s, c.x, c.u);
        return force ? T(sign * (*force)[joint]) : T(kNaN);
      },
      false, false, t);
}

// ±s_i of the law over the region, with no domain: where the surface lies.
Function surface_function(const SystemPtr& sp, const certify::Definition& d, const std::string& path) {
  require_params(d, 2, path);
  const int joint = joint_of(d.params[0], path);
  const double sign = sign_param(d, 1, path);
  Function f;
  f.variables = proofs::kRegionVariables;
  f.over = [sp, joint, sign](const certify::Box& box) {
    Enclosed e;
    BoxVariables<kVars> v(box);
    const Region22 s = Region22(sign) * proofs::law_at(*sp, proofs::unpack_point(v.x)).s[joint];
    e.value = s.over;
    e.slope = slopes_of(s);
    e.ok = e.value.finite();
    return e;
  };
  f.at = [sp, joint, sign](const std::vector<double>& x) {
    AtPoint a;
    a.value = Ball(sign) * proofs::law_at(*sp, proofs::unpack_point(point_balls(x))).s[joint];
    a.ok = a.value.finite();
    a.in_domain = true;
    return a;
  };
  return f;
}

// eq. (10) at (s, e*), or (10′) with F (proofs/paper_terms.hpp): a function of s alone, over s ∩ D.
Function reduced_gap_function(const SystemPtr& sp, const certify::Definition& d, const std::string& path,
                              const Vec3<double>& t) {
  const bool robust = d.kind == "reduced.eq10_robust_gap";
  require_params(d, robust ? 10 : 7, path);
  const proofs::Constants k = constants_of(d.params);
  const Vec3<double> e_star(d.params[4], d.params[5], d.params[6]);
  const Vec3<double> F = robust ? Vec3<double>(d.params[7], d.params[8], d.params[9]) : Vec3<double>::Zero();
  auto gap = [sp, k, e_star, F, robust](const auto& s) {
    using T = std::decay_t<decltype(s[0])>;
    return robust ? T(proofs::eq10_robust_gap_at(*sp, k, F, s, e_star)) : T(proofs::eq10_gap_at(*sp, k, s, e_star));
  };
  Function f;
  f.variables = 3;
  f.over = [gap, t](const certify::Box& box) {
    Enclosed e;
    BoxVariables<3> v(box);
    const Vec3<Centred<3>> s(v.x[0], v.x[1], v.x[2]);
    const Centred<3> g = gap(s);
    e.value = g.over;
    e.slope = slopes_of(g);
    e.side = sliding_side(t, {s[0].over, s[1].over, s[2].over});
    e.ok = e.value.finite();
    return e;
  };
  f.at = [gap, t](const std::vector<double>& x) {
    AtPoint a;
    const Vec3<Ball> s{Ball(x[0]), Ball(x[1]), Ball(x[2])};
    a.value = gap(s);
    a.ok = a.value.finite();
    a.in_domain = in_sliding(t, Vec3<double>(x[0], x[1], x[2]));
    return a;
  };
  return f;
}

// sign(s_i) ṡ_i along the motion (dual numbers), where |s_i| ≥ the given threshold: the sliding rate.
Function sliding_rate_function(const SystemPtr& sp, const certify::Definition& d, const std::string& path) {
  require_params(d, 3, path);
  const int joint = joint_of(d.params[0], path);
  Vec3<double> tj = Vec3<double>::Constant(kInf);
  tj[joint] = d.params[1];
  return loop_function(
      sp,
      [joint](const proofs::ProofSystem&, const auto& c) {
        using T = std::decay_t<decltype(c.V)>;
        return T(sign_of(c.u.s[joint]) * c.sdot_true[joint]);
      },
      false, true, tj);
}

// e_i ė_i where |s_i| ≤ σ: on B's e-faces, whether the error moves inward.
Function error_face_function(const SystemPtr& sp, const certify::Definition& d, const std::string& path) {
  require_params(d, 3, path);
  const int joint = joint_of(d.params[0], path);
  const double sigma = d.params[2];
  const std::size_t ke = static_cast<std::size_t>(proofs::block::e[joint]);
  const std::size_t ked = static_cast<std::size_t>(proofs::block::ed[joint]);
  Function f;
  f.variables = proofs::kRegionVariables;
  f.over = [sp, joint, sigma, ke, ked](const certify::Box& box) {
    Enclosed e;
    BoxVariables<kVars> v(box);
    const proofs::RegionPoint<Region22> p = proofs::unpack_point(v.x);
    const Region22 s =
        control::sliding_surface(p.e, p.ed, control::controller_lambda(sp->controller, p.e, p.ed))[joint];
    const Region22 g = v.x[ke] * v.x[ked];
    e.value = g.over;
    e.slope = slopes_of(g);
    if (s.over.lower() > sigma || s.over.upper() < -sigma) e.side = Side::Outside;
    else if (s.over.lower() >= -sigma && s.over.upper() <= sigma) e.side = Side::Inside;
    else e.side = Side::Partial;
    e.ok = e.value.finite() && s.over.finite();
    return e;
  };
  f.at = [sp, joint, sigma, ke, ked](const std::vector<double>& x) {
    AtPoint a;
    const proofs::RegionPoint<Ball> p = proofs::unpack_point(point_balls(x));
    const Ball s = control::sliding_surface(p.e, p.ed, control::controller_lambda(sp->controller, p.e, p.ed))[joint];
    a.value = Ball(x[ke]) * Ball(x[ked]);
    a.ok = a.value.finite();
    a.in_domain = std::abs(s.mid()) <= sigma;
    return a;
  };
  return f;
}

// R.sampled's rates under a hold |Δτ_j| ≤ hold_j: the scaled equivalent term, ṡ or λ's slope of one joint.
Function sampled_rate_function(const SystemPtr& sp, const certify::Definition& d, const std::string& path) {
  require_params(d, 6, path);
  const double q = d.params[0];
  const int joint = static_cast<int>(d.params[1]);
  if (!(q == 0.0 || q == 1.0 || q == 2.0)) throw InputError(path + ".params[0]", "a quantity must be 0, 1 or 2");
  if (!(joint >= 0 && joint <= 2 && d.params[1] == joint)) throw InputError(path + ".params[1]", "a joint");
  const double sign = sign_param(d, 2, path);
  const Vec3<double> hold(d.params[3], d.params[4], d.params[5]);
  if (!(hold.minCoeff() >= 0)) throw InputError(path + ".params[3]", "a hold size must be >= 0");
  const SampledQuantity want = q == 0.0   ? SampledQuantity::ScaledEq
                               : q == 1.0 ? SampledQuantity::Sdot
                                          : SampledQuantity::Slope;
  auto pick = [q, joint, sign](const auto& r) {
    using T = std::decay_t<decltype(r.sdot[0])>;
    const T& v = q == 0.0 ? r.scaled_eq[joint] : q == 1.0 ? r.sdot[joint] : r.slope[joint];
    return T(v * sign);
  };
  Function f;
  f.variables = proofs::kRegionVariables;
  f.over = [sp, hold, pick, want](const certify::Box& box) {
    Enclosed e;
    BoxVariables<kVars> v(box);
    Vec3<Region22> h;
    for (int j = 0; j < 3; ++j) {  // |Δτ_j| ≤ hold_j: a set of values, no derivatives
      h[j] = Region22(0.0);
      h[j].at = h[j].over = Ball::between(-hold[j], hold[j]);
    }
    const SampledRates<Region22> r = checker_sampled(*sp, proofs::unpack_point(v.x), h, want);
    if (!r.ok) return e;
    const Region22 g = pick(r);
    e.value = g.over;
    e.slope = slopes_of(g);
    e.ok = e.value.finite();
    return e;
  };
  f.at = [sp, pick, want](const std::vector<double>& x) {
    AtPoint a;
    const SampledRates<Ball> r =
        checker_sampled(*sp, proofs::unpack_point(point_balls(x)), Vec3<Ball>(Ball(0.0), Ball(0.0), Ball(0.0)), want);
    if (!r.ok) return a;
    a.value = pick(r);
    a.ok = a.value.finite();
    a.in_domain = true;
    return a;
  };
  return f;
}

}  // namespace

// The checker's own function of each kind of check/definitions.hpp, its parameters checked.
Function function_of(const proofs::ProofSystem& sys, const certify::Definition& d, const std::string& path) {
  auto sp = std::make_shared<const proofs::ProofSystem>(sys);
  const Vec3<double> t = domain_thresholds(sys);
  Function f;
  if (d.kind == "matrix.norm.M" || d.kind == "matrix.norm.Mdot" || d.kind == "matrix.neg_lambda_min.M") {
    require_params(d, 0, path);
    f = matrix_function(sp, d.kind == "matrix.norm.Mdot" ? Matrix::Mdot : Matrix::M,
                        d.kind != "matrix.neg_lambda_min.M");
  } else if (d.kind == "loop.abs_lambda_rate") {
    require_params(d, 1, path);
    const int joint = joint_of(d.params[0], path);
    f = loop_function(
        sp, [joint](const proofs::ProofSystem&, const auto& c) { return c.lambda_rate[joint]; }, true, false, t);
  } else if (d.kind == "loop.eq10_gap" || d.kind == "loop.vdot_minus_rhs9" || d.kind == "loop.eq10_robust_gap" ||
             d.kind == "loop.vdot_minus_rhs9_robust") {
    f = condition_function(sp, d, path, t);
  } else if (d.kind == "loop.vdot") {
    require_params(d, 0, path);
    f = loop_function(
        sp, [](const proofs::ProofSystem&, const auto& c) { return c.Vdot; }, false, true, t);
  } else if (d.kind == "loop.vdot_floored") {
    require_params(d, 0, path);
    f = floored_vdot_function(sp, t);
  } else if (d.kind == "loop.force") {
    f = force_function(sp, d, path, t);
  } else if (d.kind == "surface") {
    f = surface_function(sp, d, path);
  } else if (d.kind == "reduced.eq10_gap" || d.kind == "reduced.eq10_robust_gap") {
    f = reduced_gap_function(sp, d, path, t);
  } else if (d.kind == "sliding_rate") {
    f = sliding_rate_function(sp, d, path);
  } else if (d.kind == "error_face") {
    f = error_face_function(sp, d, path);
  } else if (d.kind == "sampled.rate") {
    f = sampled_rate_function(sp, d, path);
  } else {
    throw InputError(path + ".kind", "unknown kind \"" + d.kind + "\" (this checker reads check/definitions.hpp's)");
  }
  f.kind = d.kind;
  return f;
}

double norm_upper(const Mat3<Ball>& a) {
  Mat3<Ball> b;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (!a(i, j).finite()) return kInf;
      b(i, j) = Ball(enclosure_abs(a(i, j)).upper());
    }
  // Frobenius.
  Ball fro(0.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) fro += b(i, j) * b(i, j);
  double best = sqrt(fro).upper();
  // Collatz–Wielandt on C = BᵀB ≥ 0: ρ(C) ≤ max_i (Cx)_i / x_i for any x > 0 (x from a power iteration).
  Mat3<Ball> c;
  Mat3<double> cm;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Ball s(0.0);
      for (int k = 0; k < 3; ++k) s += b(k, i) * b(k, j);
      c(i, j) = s;
      cm(i, j) = s.mid();
    }
  Vec3<double> x = Vec3<double>::Ones();
  for (int it = 0; it < 60; ++it) {
    const Vec3<double> y = cm * x;
    const double m = y.maxCoeff();
    if (!(m > 0)) break;
    x = (y / m).cwiseMax(1e-30);
  }
  double rho = 0.0;
  for (int i = 0; i < 3; ++i) {
    Ball cx(0.0);
    for (int j = 0; j < 3; ++j) cx += c(i, j) * Ball(x[j]);
    rho = std::max(rho, (cx / Ball(x[i])).upper());
  }
  if (std::isfinite(rho)) best = std::min(best, sqrt(Ball(rho)).upper());
  return best;
}

double lambda_min_lower(const Mat3<Ball>& a) {
  double best = kInf;
  for (int i = 0; i < 3; ++i) {
    Ball r = a(i, i);
    for (int j = 0; j < 3; ++j)
      if (j != i) r -= Ball(enclosure_abs((a(i, j) + a(j, i)) / Ball(2.0)).upper());
    if (!r.finite()) return -kInf;
    best = std::min(best, r.lower());
  }
  return best;
}

double lambda_min_upper(const Mat3<Ball>& a) {
  double best = kInf;
  for (int i = 0; i < 3; ++i) best = std::min(best, a(i, i).upper());  // e_iᵀ S e_i
  return best;
}

}  // namespace afsmc::check
