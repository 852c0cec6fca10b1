#include "enclose/sampled_enclosure.hpp"

#include "enclose/sample_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "common/errors.hpp"
#include "common/text.hpp"
#include "control/compute_control.hpp"
#include "control/disturbance.hpp"
#include "control/trajectory.hpp"
#include "enclose/lohner.hpp"

namespace afsmc::enclose {
namespace {

constexpr const char* kStateNames[6] = {"q1", "q2", "q3", "q̇1", "q̇2", "q̇3"};

// Orders of the Taylor series: the state's step (its remainder is ~ (h L)^9, far below round-off) and the
// Jacobian's, which only multiplies the set's radius: for a point start (no parameter box, no bounded
// disturbance, a box narrower than kCentredFrom) order 2, whose wider Jacobian moves the report's figures
// (widths of order 10⁻¹²) by at most 3 % of themselves, in 0.74× the time (enclose/README.md).
constexpr int kStateOrder = 8;
constexpr int kJacobianOrder = 3;
constexpr int kPointJacobianOrder = 2;
constexpr int kParameters = model::kDeviatedParameters;  // m1, m2, m3, Iz: extra coordinates of the set
// The controller over a set whose box is narrower than this in every state component is taken over the box:
// its dependency loss is then far below what the runs' claims resolve, and the centred form costs 12 more
// evaluations of the law per sample.
constexpr double kCentredFrom = 1e-8;
// Under a bounded disturbance the set is as wide as the physical spread (q̇1 ≈ 1 rad/s at 0.2 s), wider than
// the fuzzy λ's Gaussian sets (σ·ed_universe = 0.5 rad/s): joint i's outputs are then taken over a grid of
// pieces of its (q_i, q̇_i), where λ_i(e_i, ė_i) lives, each piece in centred form; finer along q̇_i, whose
// dependency loss dominates (∂τ_i/∂q̇_i = −M_ii (λ_i + ė_i ∂λ_i/∂ė_i) over the box).
constexpr int kPiecesQ = 1;
constexpr int kPiecesV = 16;
constexpr double kPiecesFrom = 1e-3;  // below this width in every state component the pieces gain nothing measurable
// The zonotope part of a set under a bounded disturbance: this many generators, the least joined into a box.
constexpr Eigen::Index kMaxGenerators = 60;

using DVec6 = Vec6<DualInterval>;
using Dual2 = Dual<DualInterval>;  // second derivatives of the law (Stepper::second_order)
using StateSeries = Taylor<Interval, kStateOrder>;
template <int N>
using DerivativeSeriesOf = Taylor<DualInterval, N>;
using DerivativeSeries = DerivativeSeriesOf<kJacobianOrder>;
using PointDerivativeSeries = DerivativeSeriesOf<kPointJacobianOrder>;

Interval point(double x) { return Interval(x, x); }
IVec6 points(const Vec6<double>& v) {
  IVec6 r;
  for (int i = 0; i < 6; ++i) r[i] = point(v[i]);
  return r;
}
Vec3<Interval> zero3() { return Vec3<Interval>::Constant(Interval(0.0)); }
double largest_width(const IVec6& x) {
  double w = 0.0;
  for (int i = 0; i < 6; ++i) w = std::max(w, boost::numeric::width(x[i]));
  return w;
}

IVec6 derivative_part(const DVec6& v) {
  IVec6 r;
  for (int i = 0; i < 6; ++i) r[i] = v[i].d;
  return r;
}
DVec6 with_direction(const IVec6& value, const IVec6& direction) {
  DVec6 r;
  for (int i = 0; i < 6; ++i) r[i] = DualInterval(value[i], direction[i]);
  return r;
}
Vec3<DualInterval> with_direction(const Vec3<Interval>& value, const Vec3<Interval>& direction) {
  Vec3<DualInterval> r;
  for (int i = 0; i < 3; ++i) r[i] = DualInterval(value[i], direction[i]);
  return r;
}

// The plant's parameters as functions of the deviations δ_k (m_k (1 + δ_k), model::deviate), δ in `delta`.
template <class S>
model::Model<S> deviated_plant(const model::Model<double>& plant, const std::array<S, kParameters>& delta) {
  return model::Model<S>(plant.variant(), model::deviate(plant.parameters().template cast<S>(), delta));
}

// The plant on every scalar a step evaluates it on: at the set's centre (δ = 0: the study's parameters), over
// the parameter box (a-priori enclosures), with a derivative along one of the state's directions (δ fixed)
// or along δ_k (one model per parameter).
struct PlantModels {
  model::Model<Interval> centre;
  model::Model<StateSeries> centre_series;
  model::Model<Interval> box;
  model::Model<DualInterval> box_dual;
  model::Model<DerivativeSeries> box_dual_series;
  model::Model<PointDerivativeSeries> box_dual_point_series;
  std::vector<model::Model<DualInterval>> along;
  std::vector<model::Model<DerivativeSeries>> along_series;
};

PlantModels make_plant_models(const model::Model<double>& plant, double deviation) {
  const model::Model<Interval> centre = plant.cast<Interval>();
  std::array<Interval, kParameters> box;
  box.fill(Interval(-deviation, deviation));
  const model::Model<Interval> boxed = deviation > 0 ? deviated_plant<Interval>(plant, box) : centre;
  PlantModels m{centre,
                centre.cast<StateSeries>(),
                boxed,
                boxed.cast<DualInterval>(),
                boxed.cast<DerivativeSeries>(),
                boxed.cast<PointDerivativeSeries>(),
                {},
                {}};
  if (deviation > 0)
    for (int k = 0; k < kParameters; ++k) {
      std::array<DualInterval, kParameters> delta;
      for (int j = 0; j < kParameters; ++j) delta[j] = DualInterval(box[j], Interval(j == k ? 1.0 : 0.0));
      m.along.push_back(deviated_plant<DualInterval>(plant, delta));
      m.along_series.push_back(m.along.back().cast<DerivativeSeries>());
    }
  return m;
}

// What eq. (3)'s sw(s) sees over a set: s narrowed to a range known to hold it over the set (its centred
// form), which is tighter than s over the set's box where the set is thin across the sliding surface.
struct SlidingRange {
  const Vec3<Interval>* range = nullptr;
  template <class V>
  V operator()(V s) const {
    if (range != nullptr)
      for (int i = 0; i < 3; ++i) s[i] = enclosure_within(s[i], (*range)[i]);
    return s;
  }
};

// The controller of eq. (3) (or the study's other law) over a set, with the actuators' saturation.
template <class S>
control::ControlOutput<S> control_on(const LoopSpec& loop, const model::Model<S>& nominal, const Vec6<S>& x,
                                     const control::Reference<S>& ref, const SlidingRange& s_range = {}) {
  const Vec3<S> q = x.template head<3>(), v = x.template tail<3>();
  control::ControlOutput<S> out = control::compute_control(loop.controller, nominal, q, v, ref, s_range);
  for (int i = 0; i < 3; ++i)
    if (std::isfinite(loop.torque_limit[i]))
      out.tau[i] = sclamp(out.tau[i], -loop.torque_limit[i], loop.torque_limit[i]);
  return out;
}

control::Reference<DualInterval> constant_direction(const control::Reference<Interval>& r) {
  control::Reference<DualInterval> d;
  for (int i = 0; i < 3; ++i) {
    d.q[i] = DualInterval(r.q[i], Interval(0.0));
    d.qd[i] = DualInterval(r.qd[i], Interval(0.0));
    d.qdd[i] = DualInterval(r.qdd[i], Interval(0.0));
  }
  return d;
}

// f_ext's series in time from the sample's start and from its whole span (the remainder's).
template <class S, int N>
struct ForceSeries {
  Vec3<Taylor<S, N>> start, span;
};

// The flow from the set `start` over h: the series at the start, the remainder over the a-priori box.
template <class S, int N>
Vec6<S> flow_step(const model::Model<Taylor<S, N>>& series_model, const Vec6<S>& start, const Vec6<S>& apriori,
                  const Vec3<S>& tau, const ForceSeries<S, N>& force, const Interval& h, int cut_order) {
  const Vec6<Taylor<S, N>> a = solution_series<S, N>(series_model, start, tau, force.start);
  Vec6<S> r;
  if (cut_order > 0) {  // negative control: the series through h^cut_order, no remainder
    for (int i = 0; i < 6; ++i) {
      S sum = a[i].c[cut_order];
      for (int j = cut_order - 1; j >= 0; --j) sum = S(S(sum * S(h)) + a[i].c[j]);
      r[i] = sum;
    }
    return r;
  }
  const Vec6<Taylor<S, N>> b = solution_series<S, N>(series_model, apriori, tau, force.span);
  for (int i = 0; i < 6; ++i) r[i] = taylor_step<S, N>(a[i], b[i].c[N], h);
  return r;
}

struct StepFailure {
  std::string what;
};

// The controller's output over a set and, for eq. (3)'s laws, τ with its derivative along each state
// direction over the set (the sample Jacobian's controller part, computed once per step).
struct ControlOverSet {
  control::ControlOutput<Interval> out;
  std::array<Vec3<DualInterval>, 6> tau_along;
  bool has_along = false;
  // τ's derivative along each column of the set's basis A (its state part), evaluated along it, for sets wider
  // than kCentredFrom: the interval product (∂τ/∂x)·A would lose that sat'(s/φ) multiplies one number per
  // column, ∂s/∂r_m, small along a sliding surface the set is thin across; the product adds |sat'| |∂s/∂x_k|
  // |A_km| instead.
  std::vector<Vec3<DualInterval>> tau_along_basis;
};

// a ∩ b per component (both enclose the same values; an empty meet, which sound enclosures cannot give,
// is a failure of the step, not a silent choice).
Vec3<Interval> within(const Vec3<Interval>& a, const Vec3<Interval>& b) {
  Vec3<Interval> r;
  for (int i = 0; i < 3; ++i) {
    r[i] = boost::numeric::intersect(a[i], b[i]);
    if (boost::numeric::empty(r[i])) throw StepFailure{"two enclosures of the controller's output do not meet"};
  }
  return r;
}

// v(x̂) + (Σ_k ∂v/∂x_k · A_k·) r: the centred form over the set x̂ + A r of the output `part` picks, from its
// values at the centre and its derivatives along each state direction over the box.
// With `d_basis` (the derivatives along the columns of A, evaluated along them) those stand for Σ_k ∂v/∂x_k A_km.
template <class Part>
Vec3<Interval> centred(const Vec3<Interval>& at_centre, const std::array<control::ControlOutput<DualInterval>, 6>& d,
                       const Part& part, const LohnerSet& set,
                       const std::vector<control::ControlOutput<DualInterval>>* d_basis = nullptr) {
  const Eigen::Index n = set.r.size();
  Vec3<Interval> v = at_centre;
  for (int i = 0; i < 3; ++i)
    for (Eigen::Index m = 0; m < n; ++m) {
      Interval g(0.0);
      if (d_basis != nullptr) {
        g = part((*d_basis)[static_cast<std::size_t>(m)])[i].d;
      } else {
        for (int k = 0; k < 6; ++k)
          g += part(d[static_cast<std::size_t>(k)])[i].d * Interval(set.basis(k, m), set.basis(k, m));
      }
      v[i] += g * set.r[m];
    }
  for (int i = 0; i < 3; ++i)  // the zonotope part x̂ + … + G g, g ∈ [−1, 1]^m
    for (Eigen::Index m = 0; m < set.generators.cols(); ++m) {
      Interval g(0.0);
      for (int k = 0; k < 6; ++k)
        g += part(d[static_cast<std::size_t>(k)])[i].d * Interval(set.generators(k, m), set.generators(k, m));
      v[i] += g * Interval(-1.0, 1.0);
    }
  return v;
}

// Piece (a, b) of a kPiecesQ × kPiecesV grid over joint i's (q_i, q̇_i) in the box x (the other components
// kept). Neighbouring pieces share their cut, computed once the same way, so the pieces cover the box.
IVec6 joint_piece(const IVec6& x, int i, int a, int b) {
  const auto cut = [](const Interval& v, int k, int pieces) {
    const double lo = v.lower(), hi = v.upper(), w = hi - lo;
    const auto at = [&](int m) { return m == 0 ? lo : m == pieces ? hi : std::min(hi, lo + w * m / pieces); };
    return Interval(at(k), std::max(at(k), at(k + 1)));
  };
  IVec6 p = x;
  p[i] = cut(x[i], a, kPiecesQ);
  p[3 + i] = cut(x[3 + i], b, kPiecesV);
  return p;
}

Vec6<double> midpoint(const IVec6& x) {
  Vec6<double> c;
  for (int k = 0; k < 6; ++k) c[k] = boost::numeric::median(x[k]);
  return c;
}

// v(c) + Σ_j (∂v/∂x_j over the piece)·(x_j − c_j) over the piece (it contains c and every segment from it).
Interval centred_on_piece(const Interval& at_centre, const std::array<Interval, 6>& derivative, const IVec6& piece,
                          const Vec6<double>& c) {
  Interval v = at_centre;
  for (int j = 0; j < 6; ++j) v += derivative[static_cast<std::size_t>(j)] * (piece[j] - point(c[j]));
  return v;
}

Interval meet(const Interval& a, const Interval& b) {
  const Interval r = boost::numeric::intersect(a, b);
  if (boost::numeric::empty(r)) throw StepFailure{"two enclosures of the controller's output do not meet"};
  return r;
}

// Joint i's s_i and τ_i over a box and τ_i's derivative along each state direction over it (the hull over
// the pieces of the box).
struct JointOutputs {
  Interval s, tau;
  std::array<Interval, 6> dtau;
};

// The sample map on sets. The set lives in (x, δ): the state and, with a parameter box, the deviations of
// m1, m2, m3, Iz (constant coordinates), so that the parameters' effect is carried by the mean-value form
// instead of being re-entered as a box at every sample.
class Stepper {
 public:
  Stepper(const LoopSpec& loop, const EnclosureOptions& o)
      : loop_(loop),
        o_(o),
        plant_(make_plant_models(loop.plant, o.parameter_deviation)),
        nominal_(control::nominal_model(loop.controller).cast<Interval>()),
        nominal_dual_(control::nominal_model(loop.controller).cast<DualInterval>()),
        nominal_dual2_(control::nominal_model(loop.controller).cast<Dual2>()),
        traj_(loop.scenario.trajectory) {
    continuous_law_ = loop.controller.kind == control::ControllerKind::Ctc ||
                      loop.controller.switching.kind != control::Switching::Sign;
    for (int i = 0; i < 3; ++i) w_[i] = Interval(-o.disturbance_bound[i], o.disturbance_bound[i]);
    disturbed_ = o.force == EnclosureOptions::Force::Bound && o.disturbance_bound.maxCoeff() > 0;
    pieces_ = disturbed_;
    if (o.force == EnclosureOptions::Force::Signal) signal_.emplace(loop.scenario.disturbance);
  }

  int dimension() const { return 6 + static_cast<int>(plant_.along.size()); }

  static IVec6 state_box(const LohnerSet& set) {
    IVec6 x;
    for (int i = 0; i < 6; ++i) x[i] = set.box[i];
    return x;
  }

  // The controller over the set x̂ + A r, in centred form: v(x) ∈ v(x̂) + (∂v/∂x over the box)·A r for v = s
  // and τ (the segment from x̂ to any x of the set lies in the box: both forms of lohner_step contain x̂),
  // intersected with v over the box. s first, so that sw(s) and its derivative see the narrowed s; then τ.
  ControlOverSet control_over(double t, const LohnerSet& set) const {
    const IVec6 x = state_box(set);
    const control::Reference<Interval> ref = traj_.at<Interval>(t);
    ControlOverSet c{control_on<Interval>(loop_, nominal_, x, ref), {}, false, {}};
    if (!control::is_eq3_law(loop_.controller.kind) || largest_width(x) < kCentredFrom) return c;
    Vec6<double> centre;
    for (int i = 0; i < 6; ++i) centre[i] = set.centre[i];
    const control::ControlOutput<Interval> at_centre = control_on<Interval>(loop_, nominal_, points(centre), ref);
    const control::Reference<DualInterval> ref_d = constant_direction(ref);
    const auto along = [&](const Vec3<Interval>& s_range) { return along_directions(x, ref_d, s_range); };
    const auto s_of = [](const control::ControlOutput<DualInterval>& o) { return o.s; };
    const auto tau_of = [](const control::ControlOutput<DualInterval>& o) { return o.tau; };
    Vec3<Interval> s_set = c.out.s;
    std::array<control::ControlOutput<DualInterval>, 6> ds = along(s_set);
    s_set = within(s_set, centred(at_centre.s, ds, s_of, set));
    // Second order and along the basis where the law is smooth away from its kinks (not sign).
    std::optional<SecondOrder> second;
    if (continuous_law_) {  // s again, its derivatives (which do not see s_set) in centred form, along A's columns
      second = second_order(x, set, centre, at_centre.s, ref_d, s_set);
      std::vector<control::ControlOutput<DualInterval>> ds_basis = along_basis(x, set, ref_d, s_set);
      narrow_derivatives(ds, ds_basis, *second, set);
      s_set = within(s_set, centred(at_centre.s, ds, s_of, set, &ds_basis));
    }
    c.out = control_on<Interval>(loop_, nominal_, x, ref, SlidingRange{&s_set});
    std::array<control::ControlOutput<DualInterval>, 6> d = along(s_set);
    std::vector<control::ControlOutput<DualInterval>> d_basis;
    if (second) {  // the second derivatives hold for s within the narrower s_set
      d_basis = along_basis(x, set, ref_d, s_set);
      narrow_derivatives(d, d_basis, *second, set);
    }
    c.out.s = s_set;
    c.out.tau = within(c.out.tau, centred(at_centre.tau, d, tau_of, set, second ? &d_basis : nullptr));
    for (std::size_t j = 0; j < 6; ++j) c.tau_along[j] = d[j].tau;
    for (const control::ControlOutput<DualInterval>& o : d_basis) c.tau_along_basis.push_back(o.tau);
    c.has_along = true;
    if (pieces_ && largest_width(x) >= kPiecesFrom && std::isfinite(largest_width(x)))  // finite: the cuts cover x
      for (int i = 0; i < 3; ++i) narrow_by_pieces(c, i, joint_over_pieces(i, x, ref, ref_d, c.out.s), set);
    return c;
  }

  // What the centred form of the law's first derivatives over a set is made of: the first derivatives at the
  // centre (along the axes and along A's columns) and the second ones over the box (sw(s) seeing s within
  // `s_range`).
  struct SecondOrder {
    std::array<control::ControlOutput<DualInterval>, 6> at_centre;
    std::vector<control::ControlOutput<DualInterval>> at_centre_basis;
    std::array<std::array<Vec3<Interval>, 6>, 6> s, tau;  // [j][k][i]: ∂²s_i/∂x_j∂x_k, ∂²τ_i/∂x_j∂x_k
  };
  SecondOrder second_order(const IVec6& x, const LohnerSet& set, const Vec6<double>& centre,
                           const Vec3<Interval>& s_at_centre, const control::Reference<DualInterval>& ref_d,
                           const Vec3<Interval>& s_range) const {
    SecondOrder h;
    h.at_centre = along_directions(points(centre), ref_d, s_at_centre);
    h.at_centre_basis = along_basis(points(centre), set, ref_d, s_at_centre);
    control::Reference<Dual2> ref_d2;
    for (int i = 0; i < 3; ++i) {
      ref_d2.q[i] = Dual2(ref_d.q[i], DualInterval(0.0));
      ref_d2.qd[i] = Dual2(ref_d.qd[i], DualInterval(0.0));
      ref_d2.qdd[i] = Dual2(ref_d.qdd[i], DualInterval(0.0));
    }
    for (Eigen::Index j = 0; j < 6; ++j)
      for (Eigen::Index k = j; k < 6; ++k) {  // symmetric: the law is C² wherever the part is bounded
        Vec6<Dual2> x2;
        for (Eigen::Index i = 0; i < 6; ++i)
          x2[i] = Dual2(DualInterval(x[i], Interval(i == j ? 1.0 : 0.0)), DualInterval(Interval(i == k ? 1.0 : 0.0)));
        const control::ControlOutput<Dual2> o =
            control_on<Dual2>(loop_, nominal_dual2_, x2, ref_d2, SlidingRange{&s_range});
        const auto uj = static_cast<std::size_t>(j), uk = static_cast<std::size_t>(k);
        for (int i = 0; i < 3; ++i) {
          h.s[uj][uk][i] = h.s[uk][uj][i] = o.s[i].d.d;
          h.tau[uj][uk][i] = h.tau[uk][uj][i] = o.tau[i].d.d;
        }
      }
    return h;
  }

  // The derivatives of s and τ along a direction a over the set x̂ + A r + G g narrowed to their centred form
  // ∂_a v(x̂) + Σ_k (Σ_j a_j ∂²v/∂x_j∂x_k over the box)·(x − x̂)_k (the segment from x̂ lies in the set), for
  // the axes (d) and A's columns (d_basis). The box's value loses the dependencies of the fuzzy λ's quotient
  // (eq. 4) in proportion to the set's width, and the sample Jacobian multiplies that by the layer's gain K/φ.
  // Where the box straddles a kink (sat's edge, a clamp) the second derivative's part is the whole line
  // (common/dual.hpp) and the box's value stands.
  static void narrow_derivatives(std::array<control::ControlOutput<DualInterval>, 6>& d,
                                 std::vector<control::ControlOutput<DualInterval>>& d_basis, const SecondOrder& h,
                                 const LohnerSet& set) {
    using Hessian = std::array<std::array<Vec3<Interval>, 6>, 6>;
    const auto centred_derivative = [&set](Interval v, const Hessian& hess, const Vec6<double>& a, int i) {
      std::array<Interval, 6> row;  // Σ_j a_j ∂²v_i/∂x_j∂x_k
      for (std::size_t k = 0; k < 6; ++k) {
        row[k] = Interval(0.0);
        for (std::size_t j = 0; j < 6; ++j)
          if (a[static_cast<Eigen::Index>(j)] != 0.0) row[k] += hess[j][k][i] * point(a[static_cast<Eigen::Index>(j)]);
      }
      const auto add = [&](const Eigen::MatrixXd& directions, Eigen::Index m, const Interval& coordinate) {
        Interval g(0.0);
        for (std::size_t k = 0; k < 6; ++k) g += row[k] * point(directions(static_cast<Eigen::Index>(k), m));
        v += g * coordinate;
      };
      for (Eigen::Index m = 0; m < set.r.size(); ++m) add(set.basis, m, set.r[m]);
      for (Eigen::Index m = 0; m < set.generators.cols(); ++m) add(set.generators, m, Interval(-1.0, 1.0));
      return v;
    };
    const auto narrow = [](Interval& into, const Interval& v) {
      if (std::isfinite(v.lower()) && std::isfinite(v.upper())) into = meet(into, v);
    };
    const auto narrow_along = [&](control::ControlOutput<DualInterval>& o,
                                  const control::ControlOutput<DualInterval>& at_c, const Vec6<double>& a) {
      for (int i = 0; i < 3; ++i) {
        narrow(o.s[i].d, centred_derivative(at_c.s[i].d, h.s, a, i));
        narrow(o.tau[i].d, centred_derivative(at_c.tau[i].d, h.tau, a, i));
      }
    };
    for (std::size_t j = 0; j < 6; ++j)
      narrow_along(d[j], h.at_centre[j], Vec6<double>::Unit(static_cast<Eigen::Index>(j)));
    for (std::size_t m = 0; m < d_basis.size(); ++m)
      narrow_along(d_basis[m], h.at_centre_basis[m], set.basis.col(static_cast<Eigen::Index>(m)).head<6>());
  }

  // The law over the box x with its derivative along `direction`, sw(s) seeing s within `s_range`.
  control::ControlOutput<DualInterval> along_direction(const IVec6& x, const control::Reference<DualInterval>& ref_d,
                                                       const Vec3<Interval>& s_range,
                                                       const Vec6<double>& direction) const {
    return control_on<DualInterval>(loop_, nominal_dual_, with_direction(x, points(direction)), ref_d,
                                    SlidingRange{&s_range});
  }
  // … along each state axis.
  std::array<control::ControlOutput<DualInterval>, 6> along_directions(const IVec6& x,
                                                                       const control::Reference<DualInterval>& ref_d,
                                                                       const Vec3<Interval>& s_range) const {
    std::array<control::ControlOutput<DualInterval>, 6> d;
    for (Eigen::Index j = 0; j < 6; ++j)
      d[static_cast<std::size_t>(j)] = along_direction(x, ref_d, s_range, Vec6<double>::Unit(j));
    return d;
  }
  // … along each column of the set's basis A (its state part: the law does not see the parameters).
  std::vector<control::ControlOutput<DualInterval>> along_basis(const IVec6& x, const LohnerSet& set,
                                                                const control::Reference<DualInterval>& ref_d,
                                                                const Vec3<Interval>& s_range) const {
    std::vector<control::ControlOutput<DualInterval>> d;
    for (Eigen::Index m = 0; m < set.basis.cols(); ++m)
      d.push_back(along_direction(x, ref_d, s_range, set.basis.col(m).head<6>()));
    return d;
  }

  // Joint i's outputs over the box x as the hull over the grid of joint_piece: on each piece s_i in centred
  // form (the other joints' s as `s_set`), then τ_i in centred form with sw(s_i) seeing that s_i.
  JointOutputs joint_over_pieces(int i, const IVec6& x, const control::Reference<Interval>& ref,
                                 const control::Reference<DualInterval>& ref_d, const Vec3<Interval>& s_set) const {
    JointOutputs h;
    bool first = true;
    const auto hull = [&first](Interval& into, const Interval& v) { into = first ? v : boost::numeric::hull(into, v); };
    for (int a = 0; a < kPiecesQ; ++a)
      for (int b = 0; b < kPiecesV; ++b) {
        const IVec6 piece = joint_piece(x, i, a, b);
        const Vec6<double> c = midpoint(piece);
        const control::ControlOutput<Interval> at_c = control_on<Interval>(loop_, nominal_, points(c), ref);
        const auto along = [&](const Vec3<Interval>& range) { return along_directions(piece, ref_d, range); };
        const auto derivatives = [i](const std::array<control::ControlOutput<DualInterval>, 6>& d, bool of_tau) {
          std::array<Interval, 6> r;
          for (std::size_t j = 0; j < 6; ++j) r[j] = of_tau ? d[j].tau[i].d : d[j].s[i].d;
          return r;
        };
        // s_i over the whole piece, not narrowed to the set's s_set[i]: the centred forms below run along
        // segments from the piece's centre, which need not lie in the set, and sw(s_i)'s derivative must hold
        // along them (τ_i sees no other joint's s).
        Vec3<Interval> own = s_set;
        own[i] = Interval::whole();
        const std::array<control::ControlOutput<DualInterval>, 6> ds = along(own);
        Vec3<Interval> range = s_set;
        range[i] = meet(ds[0].s[i].v, centred_on_piece(at_c.s[i], derivatives(ds, false), piece, c));
        const std::array<control::ControlOutput<DualInterval>, 6> dt = along(range);
        const std::array<Interval, 6> dtau = derivatives(dt, true);
        hull(h.s, range[i]);
        hull(h.tau, meet(dt[0].tau[i].v, centred_on_piece(at_c.tau[i], dtau, piece, c)));
        for (std::size_t j = 0; j < 6; ++j) hull(h.dtau[j], dtau[j]);
        first = false;
      }
    return h;
  }

  // The set's outputs of joint i narrowed to their enclosures over the pieces (both hold them).
  static void narrow_by_pieces(ControlOverSet& c, int i, const JointOutputs& p, const LohnerSet& set) {
    c.out.s[i] = meet(c.out.s[i], p.s);
    c.out.tau[i] = meet(c.out.tau[i], p.tau);
    for (std::size_t j = 0; j < 6; ++j) {
      c.tau_along[j][i].v = meet(c.tau_along[j][i].v, p.tau);
      c.tau_along[j][i].d = meet(c.tau_along[j][i].d, p.dtau[j]);
    }
    for (std::size_t m = 0; m < c.tau_along_basis.size(); ++m) {
      Interval g(0.0);
      for (std::size_t k = 0; k < 6; ++k)
        g += p.dtau[k] * point(set.basis(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(m)));
      c.tau_along_basis[m][i].v = meet(c.tau_along_basis[m][i].v, p.tau);
      c.tau_along_basis[m][i].d = meet(c.tau_along_basis[m][i].d, g);
    }
  }

  // x_{k+1} from x_k = set over [t, t + h]; throws StepFailure. Two forms of the same map: through the
  // controller's derivative (tight while the controller is smooth over the set; on sets wider than kCentredFrom
  // in factored form, factored_step), or with the torque held at its enclosure over the set (no controller
  // derivative: better where the set straddles a kink of sat or of the torque limit, whose derivative
  // enclosure is the hull of both sides). The tighter result is kept.
  LohnerSet step(const LohnerSet& set, const ControlOverSet& over_set, double t, const Interval& h,
                 long* qr_fallbacks) const {
    if (!continuous_law_) return step_form(set, over_set, t, h, Form::Held, qr_fallbacks);
    const Form through = over_set.tau_along_basis.empty() ? Form::Chain : Form::Factored;
    std::optional<LohnerSet> a;
    try {
      a = step_form(set, over_set, t, h, through, qr_fallbacks);
      if (spread(a->box, set.box) <= 1.05) return *a;
    } catch (const StepFailure&) {
      // the other form may still close
    }
    try {
      LohnerSet b = step_form(set, over_set, t, h, Form::Held, qr_fallbacks);
      if (!a || spread(b.box, set.box) < spread(a->box, set.box)) return b;
    } catch (const StepFailure&) {
      if (!a) throw;
    }
    return *a;
  }

  // One step's parts for the tests (sample_map.hpp): J over the set and the torque over it; the image of a point.
  SampleMapJacobian jacobian_over(const LohnerSet& set, double t, const Interval& h, int order, bool through_controller,
                                  int cut_order) const {
    const StepAt at = step_at(set, control_over(t, set), t, h, through_controller);
    const IVec6 bx = set_apriori(at);
    SampleMapJacobian r;
    r.torque_over = at.tau_set;
    r.jacobian = order == kPointJacobianOrder
                     ? sample_jacobian<kPointJacobianOrder>(at, bx, plant_.box_dual_point_series, cut_order)
                     : sample_jacobian<kJacobianOrder>(at, bx, plant_.box_dual_series, cut_order);
    if (order == kJacobianOrder && at.chain && !at.tau_along_basis.empty()) {
      FactoredMap f = factored_map(set, at, bx, cut_order);
      r.factored = SampleMapJacobian::Factored{std::move(f.ja), std::move(f.inputs), std::move(f.input_box)};
    }
    return r;
  }
  IVec6 image_of(const LohnerSet& point_set, double t, const Interval& h,
                 const std::optional<Vec3<Interval>>& held_torque, bool apriori = false) const {
    StepAt at = step_at(point_set, control_over(t, point_set), t, h, !held_torque);
    if (held_torque) at.tau_set = *held_torque;
    return apriori ? centre_flow(point_set, at).apriori : centre_image(point_set, at);
  }

 private:
  // The step's forms of the map (step): through the controller's derivative, the same with the law's spread
  // over the set kept as generators along the torque's columns (factored_step), with the torque held.
  enum class Form { Chain, Factored, Held };

  // The mean over the state's components of width(next_i) / width(prev_i): 1 when every width is kept.
  static double spread(const IVecX& next, const IVecX& prev) {
    double s = 0.0;
    for (int i = 0; i < 6; ++i) s += boost::numeric::width(next[i]) / std::max(boost::numeric::width(prev[i]), 1e-300);
    return s / 6;
  }

  // What one step evaluates everything at: the law's form, the reference, the torque over the set, the set's
  // box, the sample's span and the force over it.
  struct StepAt {
    bool chain = false;
    control::Reference<Interval> ref;
    Vec3<Interval> tau_set;
    IVec6 x;
    Interval h, t0, span;
    Vec3<Interval> f_span;
    ForceSeries<Interval, kStateOrder> force;
    std::optional<std::array<Vec3<DualInterval>, 6>> tau_along;  // τ's derivative over the set (control_over)
    std::vector<Vec3<DualInterval>> tau_along_basis;             // … along A's columns (ControlOverSet)
  };

  StepAt step_at(const LohnerSet& set, const ControlOverSet& over_set, double t, const Interval& h,
                 bool through_controller) const {
    StepAt a;
    a.chain = continuous_law_ && through_controller;
    a.ref = traj_.at<Interval>(t);
    a.tau_set = over_set.out.tau;
    if (over_set.has_along) a.tau_along = over_set.tau_along;
    a.tau_along_basis = over_set.tau_along_basis;
    a.x = state_box(set);
    a.h = h;
    a.t0 = point(t);
    a.span = a.t0 + Interval(0.0, h.upper());
    a.f_span = force_over(a.span);
    a.force = {force_series(a.t0), force_series(a.span)};
    return a;
  }

  LohnerSet step_form(const LohnerSet& set, const ControlOverSet& over_set, double t, const Interval& h, Form form,
                      long* qr_fallbacks) const {
    const StepAt at = step_at(set, over_set, t, h, form != Form::Held);
    const IVec6 y = centre_image(set, at);
    const IVec6 bx = set_apriori(at);
    const bool point_set = o_.parameter_deviation == 0 && !disturbed_ && largest_width(at.x) < kCentredFrom;
    const bool zonotope = disturbed_ || set.generators.cols() > 0;
    const int n = dimension();
    IVecX image = IVecX::Constant(n, Interval(0.0));  // δ maps to itself: the centre's δ = 0 to 0
    for (int i = 0; i < 6; ++i) image[i] = y[i];
    IVecX added = IVecX::Constant(n, Interval(0.0));
    if (disturbed_) {  // the input's effect kept apart from r, as generators (lohner.hpp)
      const IVec6 effect = disturbance_effect(at, bx);
      for (int i = 0; i < 6; ++i) added[i] = effect[i];
    }
    LohnerSet next;
    if (form == Form::Factored) {
      next = factored_step(set, image, at, bx, added, qr_fallbacks);
    } else {
      const IMatX jac = point_set ? sample_jacobian<kPointJacobianOrder>(at, bx, plant_.box_dual_point_series)
                                  : sample_jacobian<kJacobianOrder>(at, bx, plant_.box_dual_series);
      next = zonotope ? lohner_step(set, image, jac, added, kMaxGenerators, qr_fallbacks)
                      : lohner_step(set, image, jac, qr_fallbacks);
    }
    for (int k = 6; k < n; ++k)  // δ is constant: its own box bounds it
      next.box[k] = boost::numeric::intersect(next.box[k], Interval(-o_.parameter_deviation, o_.parameter_deviation));
    return next;
  }

  // The sample map's derivative over the set in factored form: J = J_x + J_τ ∂τ/∂x (J_x, J_τ the flow's
  // derivatives with the torque held at its enclosure over the set and along it), so J A = J_x A + J_τ T and
  // J G = J_x G + J_τ T_G with T = ∂τ/∂x A (along A's columns) and T_G = ∂τ/∂x G over the set. The law's spread
  // over the set, T − mid(T) (the hull of sat' across the layer's edge, the fuzzy λ's curvature), reaches the
  // state only through J_τ: it is kept as 3 generators along J_τ's columns instead of being wrapped into r by
  // the interval product, which keeps the 1 and the K Ts/(M φ) of a set crossing the layer's edge apart.
  // Sound: for z in the set J(z) A = J_x(z) A + J_τ(z) (mid(T) + Δ(z)) with |Δ(z)| ≤ rad(T), so the mean M̄ A r
  // over the segment from x̂ lies in ja r + J_τ [−D, D], D = rad(T) |r| + rad(T_G) 1 (the zonotope being convex).
  struct FactoredMap {
    IMatX ja, jg;            // J_x A + J_τ mid(T) (n × n), J_x G + J_τ mid(T_G) (n × m)
    Eigen::MatrixXd inputs;  // mid(J_τ) diag(D) (n × 3)
    IVecX input_box;         // ±(rad(J_τ) D + the rounding of inputs)
  };
  FactoredMap factored_map(const LohnerSet& set, const StepAt& at, const IVec6& bx, int cut_order = 0) const {
    const Eigen::Index n = dimension(), mg = set.generators.cols();
    StepAt held = at;
    held.chain = false;
    const IMatX jx = sample_jacobian<kJacobianOrder>(held, bx, plant_.box_dual_series, cut_order);
    const IMatX jt = torque_jacobian(at, bx, cut_order);  // n × 3
    const auto radius = [](const Interval& v, double mid) {
      return std::max((Interval(v.upper()) - mid).upper(), (mid - Interval(v.lower())).upper());
    };
    Eigen::Matrix<double, 3, Eigen::Dynamic> t_mid(3, n), tg_mid(3, mg);
    Vec3<Interval> spread = zero3();  // D
    for (int i = 0; i < 3; ++i) {
      for (Eigen::Index m = 0; m < n; ++m) {
        const Interval v = at.tau_along_basis[static_cast<std::size_t>(m)][i].d;
        t_mid(i, m) = median(v);
        spread[i] += Interval(radius(v, t_mid(i, m))) * Interval(boost::numeric::norm(set.r[m]));
      }
      for (Eigen::Index c = 0; c < mg; ++c) {
        Interval v(0.0);
        for (std::size_t j = 0; j < 6; ++j)
          v += (*at.tau_along)[j][i].d * point(set.generators(static_cast<Eigen::Index>(j), c));
        tg_mid(i, c) = median(v);
        spread[i] += Interval(radius(v, tg_mid(i, c)));
      }
    }
    FactoredMap f{IMatX(n, n), IMatX(n, mg), Eigen::MatrixXd(n, 3), IVecX(n)};
    for (Eigen::Index r = 0; r < n; ++r) {
      for (Eigen::Index m = 0; m < n; ++m) {  // J_x A: J_x's δ columns carry the parameters' share
        Interval v(0.0);
        for (Eigen::Index k = 0; k < n; ++k) v += jx(r, k) * point(set.basis(k, m));
        for (int i = 0; i < 3; ++i) v += jt(r, i) * point(t_mid(i, m));
        f.ja(r, m) = v;
      }
      for (Eigen::Index c = 0; c < mg; ++c) {
        Interval v(0.0);
        for (Eigen::Index k = 0; k < n; ++k) v += jx(r, k) * point(set.generators(k, c));
        for (int i = 0; i < 3; ++i) v += jt(r, i) * point(tg_mid(i, c));
        f.jg(r, c) = v;
      }
      Interval box(0.0);
      for (int i = 0; i < 3; ++i) {
        const Interval v = jt(r, i) * Interval(spread[i].upper());
        f.inputs(r, i) = median(v);
        box += Interval(radius(v, f.inputs(r, i)));
      }
      f.input_box[r] = Interval(-box.upper(), box.upper());
    }
    return f;
  }
  LohnerSet factored_step(const LohnerSet& set, const IVecX& image, const StepAt& at, const IVec6& bx, IVecX added,
                          long* qr_fallbacks) const {
    const FactoredMap f = factored_map(set, at, bx);
    for (Eigen::Index r = 0; r < added.size(); ++r) added[r] += f.input_box[r];
    return zonotope_step(set, image, f.ja, f.jg, f.inputs, added, kMaxGenerators, qr_fallbacks);
  }

  // ∂Φ/∂τ over the set: the flow's derivative along each torque component (n × 3, the δ rows zero).
  IMatX torque_jacobian(const StepAt& at, const IVec6& bx, int cut_order) const {
    const Eigen::Index n = dimension();
    IMatX jt = IMatX::Constant(n, 3, Interval(0.0));
    const Vec3<DualInterval> f_span_d = with_direction(at.f_span, zero3());
    const ForceSeries<DualInterval, kJacobianOrder> force_d{without_direction<kJacobianOrder>(at.force.start),
                                                            without_direction<kJacobianOrder>(at.force.span)};
    const IVec6 none = IVec6::Constant(Interval(0.0));
    for (int i = 0; i < 3; ++i) {
      Vec3<Interval> e = zero3();
      e[i] = Interval(1.0);
      const Vec3<DualInterval> tau_d = with_direction(at.tau_set, e);
      const auto variational = [&](const IVec6& d) {
        return derivative_part(plant_rhs<DualInterval>(plant_.box_dual, with_direction(bx, d), tau_d, f_span_d));
      };
      const std::optional<IVec6> cb = picard_enclosure(none, at.h, variational);
      if (!cb) throw StepFailure{"the a-priori enclosure of the flow's derivative along the torque did not close"};
      const DVec6 col = flow_step<DualInterval, kJacobianOrder>(
          plant_.box_dual_series, with_direction(at.x, none), with_direction(bx, *cb), tau_d, force_d, at.h, cut_order);
      for (int r = 0; r < 6; ++r) jt(r, i) = col[r].d;
    }
    return jt;
  }

  // The centre's image under the undisturbed sample map, at the centre's parameters (δ = 0).
  IVec6 centre_image(const LohnerSet& set, const StepAt& at) const {
    const CentreFlow f = centre_flow(set, at);
    return flow_step<Interval, kStateOrder>(plant_.centre_series, f.start, f.apriori, f.tau, at.force, at.h,
                                            o_.cut_order);
  }

  // The centre, its torque over the sample and the a-priori box of its flow (which the remainder is taken over).
  struct CentreFlow {
    IVec6 start, apriori;
    Vec3<Interval> tau;
  };
  CentreFlow centre_flow(const LohnerSet& set, const StepAt& at) const {
    Vec6<double> centre;
    for (int i = 0; i < 6; ++i) centre[i] = set.centre[i];
    const IVec6 c = points(centre);
    const Vec3<Interval> tau_c = at.chain ? control_on<Interval>(loop_, nominal_, c, at.ref).tau : at.tau_set;
    const auto rhs = [&](const IVec6& b) { return plant_rhs<Interval>(plant_.centre, b, tau_c, at.f_span); };
    const std::optional<IVec6> bc = picard_enclosure(c, at.h, rhs);
    if (!bc) throw StepFailure{"the a-priori enclosure of the centre's flow did not close"};
    return {c, *bc, tau_c};
  }

  // The set's a-priori box over the sample (every parameter of the box, the disturbance inside when there is one).
  IVec6 set_apriori(const StepAt& at) const {
    const Vec3<Interval> w = disturbed_ ? w_ : at.f_span;
    const auto rhs = [&](const IVec6& b) { return plant_rhs<Interval>(plant_.box, b, at.tau_set, w); };
    const std::optional<IVec6> bx = picard_enclosure(at.x, at.h, rhs);
    if (!bx) throw StepFailure{"the a-priori enclosure of the set's flow did not close"};
    return *bx;
  }

  // δ(h) for δ = y_w − y_0 from the same start: δ' = J_y δ + f_w w along the segment between the two (f is affine
  // in f_ext), the derivative part of f on Dual<Interval> with value (B, W) and direction (Δ, W); δ(h) ∈ h·hull(δ').
  IVec6 disturbance_effect(const StepAt& at, const IVec6& bx) const {
    const Vec3<DualInterval> tau_d = with_direction(at.tau_set, zero3());
    const Vec3<DualInterval> w_d = with_direction(w_, w_);
    const auto rate = [&](const IVec6& d) {
      return derivative_part(plant_rhs<DualInterval>(plant_.box_dual, with_direction(bx, d), tau_d, w_d));
    };
    const std::optional<IVec6> delta_box = picard_enclosure(IVec6::Constant(Interval(0.0)), at.h, rate);
    if (!delta_box) throw StepFailure{"the enclosure of the disturbance's effect did not close"};
    IVec6 effect = rate(*delta_box);
    for (int i = 0; i < 6; ++i) effect[i] = at.h * effect[i];
    return effect;
  }

  // The Jacobian of the undisturbed sample map over the set: a column per direction of (x, δ).
  // The series' order N; the parameters' columns (a parameter box) at kJacobianOrder only.
  template <int N>
  IMatX sample_jacobian(const StepAt& at, const IVec6& bx, const model::Model<DerivativeSeriesOf<N>>& state_series,
                        int cut_order = 0) const {
    const int n = dimension();
    IMatX jac = IMatX::Constant(n, n, Interval(0.0));
    const control::Reference<DualInterval> ref_d = constant_direction(at.ref);
    const Vec3<DualInterval> f_span_d = with_direction(at.f_span, zero3());
    const ForceSeries<DualInterval, N> force_d{without_direction<N>(at.force.start),
                                               without_direction<N>(at.force.span)};
    const auto column = [&](const model::Model<DualInterval>& plant, const model::Model<DerivativeSeriesOf<N>>& series,
                            const IVec6& direction, const Vec3<DualInterval>& tau_d, const char* what) {
      const auto variational = [&](const IVec6& d) {
        return derivative_part(plant_rhs<DualInterval>(plant, with_direction(bx, d), tau_d, f_span_d));
      };
      const std::optional<IVec6> cb = picard_enclosure(direction, at.h, variational);
      if (!cb)
        throw StepFailure{std::string("the a-priori enclosure of the flow's derivative along ") + what +
                          " did not close"};
      return flow_step<DualInterval, N>(series, with_direction(at.x, direction), with_direction(bx, *cb), tau_d,
                                        force_d, at.h, cut_order);
    };
    for (int j = 0; j < 6; ++j) {
      IVec6 e = IVec6::Constant(Interval(0.0));
      e[j] = Interval(1.0);
      const Vec3<DualInterval> tau_d =
          !at.chain      ? with_direction(at.tau_set, zero3())
          : at.tau_along ? (*at.tau_along)[static_cast<std::size_t>(j)]
                         : control_on<DualInterval>(loop_, nominal_dual_, with_direction(at.x, e), ref_d).tau;
      const DVec6 col = column(plant_.box_dual, state_series, e, tau_d, "the state");
      for (int i = 0; i < 6; ++i) jac(i, j) = col[i].d;
    }
    if constexpr (N == kJacobianOrder) {
      const Vec3<DualInterval> tau_fixed = with_direction(at.tau_set, zero3());  // the controller does not see δ
      for (int k = 0; k < n - 6; ++k) {
        const DVec6 col =
            column(plant_.along[k], plant_.along_series[k], IVec6::Constant(Interval(0.0)), tau_fixed, "a parameter");
        for (int i = 0; i < 6; ++i) jac(i, 6 + k) = col[i].d;
        jac(6 + k, 6 + k) = Interval(1.0);
      }
    } else if (n != 6) {
      throw std::logic_error("sample_jacobian: a parameter box needs the parameters' columns");
    }
    return jac;
  }

  // f_ext's series in time from t0 (zero without a known signal).
  Vec3<StateSeries> force_series(const Interval& t0) const {
    if (!signal_) return Vec3<StateSeries>::Constant(StateSeries(0.0));
    StateSeries t = StateSeries(t0);
    t.c[1] = Interval(1.0);
    return signal_->signal(t);
  }
  // The same series to the Jacobian's order, as constants of the state (f_ext does not depend on it).
  template <int N>
  static Vec3<DerivativeSeriesOf<N>> without_direction(const Vec3<StateSeries>& f) {
    Vec3<DerivativeSeriesOf<N>> r;
    for (int i = 0; i < 3; ++i) {
      r[i].n = std::min(f[i].n, N);
      for (int k = 0; k <= r[i].n; ++k) r[i].c[k] = DualInterval(f[i].c[k], Interval(0.0));
    }
    return r;
  }
  // f_ext over a time span (zero without a known signal).
  Vec3<Interval> force_over(const Interval& span) const { return signal_ ? signal_->signal(span) : zero3(); }

  const LoopSpec& loop_;
  const EnclosureOptions& o_;
  PlantModels plant_;
  model::Model<Interval> nominal_;
  model::Model<DualInterval> nominal_dual_;
  model::Model<Dual2> nominal_dual2_;
  control::Trajectory traj_;
  std::optional<control::Disturbance> signal_;
  bool continuous_law_ = true;
  bool disturbed_ = false;
  bool pieces_ = false;  // joint outputs over pieces (joint_over_pieces): the bounded disturbance's wide sets
  Vec3<Interval> w_;
};

void validate(const EnclosureOptions& o) {
  if (!(o.x0_radius >= 0) || !std::isfinite(o.x0_radius))
    throw InputError("x0_radius", "must be finite and >= 0, got " + std::to_string(o.x0_radius));
  if (!(o.parameter_deviation >= 0 && o.parameter_deviation < 1))
    throw InputError("parameter_deviation", "must be in [0, 1), got " + std::to_string(o.parameter_deviation));
  if (!(o.blowup_width > 0)) throw InputError("blowup_width", "must be > 0");
  for (int i = 0; i < 3; ++i)
    if (!(o.disturbance_bound[i] >= 0) || !std::isfinite(o.disturbance_bound[i]))
      throw InputError("disturbance_bound[" + std::to_string(i) + "]", "must be finite and >= 0");
  if (o.cut_order < 0 || o.cut_order > kStateOrder) throw InputError("cut_order", "must be in [0, 8]");
}
void validate(const LoopSpec& loop, const EnclosureOptions& o) {
  validate(o);
  if (o.force == EnclosureOptions::Force::Signal && !control::Disturbance(loop.scenario.disturbance).smooth_in_time())
    throw InputError("scenarios.disturbance.kind",
                     "\"step\" jumps in time, so its own signal has no Taylor series over a sample: enclose it as a "
                     "bounded input");
}

}  // namespace

long sample_count(double duration, double sample_time) {
  return std::max(1L, static_cast<long>(std::ceil(duration / sample_time - 1e-9)));
}

EnclosureResult enclose_run(const LoopSpec& loop, const EnclosureOptions& options,
                            const std::function<void(long, long)>& progress) {
  validate(loop, options);
  if (!(loop.sample_time > 0)) throw InputError("integrator.sample_time", "must be > 0");
  EnclosureResult res;
  const Stepper stepper(loop, options);
  const int dim = stepper.dimension();
  Eigen::VectorXd centre = Eigen::VectorXd::Zero(dim), radius = Eigen::VectorXd::Zero(dim);
  centre.head(6) << loop.scenario.q0, loop.scenario.qd0;
  radius.head(6).setConstant(options.x0_radius);
  radius.tail(dim - 6).setConstant(options.parameter_deviation);
  LohnerSet set = lohner_start(centre, radius);
  const long n = sample_count(loop.scenario.duration, loop.sample_time);
  const auto time_of = [&](long k) {
    return k == n ? loop.scenario.duration : static_cast<double>(k) * loop.sample_time;
  };
  for (long k = 0;; ++k) {
    const double t = time_of(k);
    const IVec6 x = Stepper::state_box(set);
    const auto stop_at = [&](const StepFailure& f) {
      res.failed_sample = k;
      res.failure = "sample " + std::to_string(k) + " (t = " + format_number(t) + " s): " + f.what;
      return res;
    };
    ControlOverSet over;
    try {
      over = stepper.control_over(t, set);
    } catch (const StepFailure& f) {
      return stop_at(f);
    }
    const control::ControlOutput<Interval>& out = over.out;
    res.samples.push_back(SampleEnclosure{t, x, out.e, out.ed, out.s, out.lambda, out.tau});
    if (progress) progress(k, n);
    if (k == n) break;
    const Interval h = point(time_of(k + 1)) - point(t);
    try {
      set = stepper.step(set, over, t, h, &res.qr_fallbacks);
    } catch (const StepFailure& f) {
      return stop_at(f);
    }
    for (int i = 0; i < 6; ++i) {
      const double w = boost::numeric::width(set.box[i]);
      if (!finite(set.box[i]) || !(w <= options.blowup_width)) {
        res.failed_sample = k + 1;
        const std::string what = finite(set.box[i]) ? "grew to width " + format_number(w) + " (> " +
                                                          format_number(options.blowup_width) + ")"
                                                    : std::string("is not finite");
        res.failure = "sample " + std::to_string(k + 1) + " (t = " + format_number(time_of(k + 1)) +
                      " s): the enclosure of " + kStateNames[i] + " " + what;
        return res;
      }
    }
  }
  res.complete = true;
  return res;
}

namespace {
// The state part of a test set's box from its representation x̂ + A r + G g (the state rows of A; rounded outward).
void state_box_of(LohnerSet& set) {
  for (int i = 0; i < 6; ++i) {
    Interval b = point(set.centre[i]);
    for (Eigen::Index m = 0; m < set.r.size(); ++m) b += point(set.basis(i, m)) * set.r[m];
    for (Eigen::Index c = 0; c < set.generators.cols(); ++c) b += point(set.generators(i, c)) * Interval(-1.0, 1.0);
    set.box[i] = b;
  }
}
Interval sample_span(const LoopSpec& loop, double t) {
  if (!(loop.sample_time > 0)) throw InputError("integrator.sample_time", "must be > 0");
  return point(t + loop.sample_time) - point(t);
}
void no_bounded_disturbance(const EnclosureOptions& o) {
  if (o.force == EnclosureOptions::Force::Bound)
    throw std::invalid_argument("sample map: a bounded disturbance makes the map set-valued");
}
}  // namespace

SampleMapJacobian sample_map_jacobian(const LoopSpec& loop, const EnclosureOptions& options, const SampleMapBox& box,
                                      int order, bool through_controller, int cut_order) {
  validate(loop, options);
  no_bounded_disturbance(options);
  if (order != kPointJacobianOrder && order != kJacobianOrder)
    throw std::invalid_argument("sample_map_jacobian: order must be 2 or 3");
  if (order == kPointJacobianOrder && options.parameter_deviation > 0)
    throw std::invalid_argument("sample_map_jacobian: a parameter box needs order 3");
  if (!(box.radius >= 0)) throw std::invalid_argument("sample_map_jacobian: radius must be >= 0");
  const Stepper stepper(loop, options);
  const int dim = stepper.dimension();
  Eigen::VectorXd centre = Eigen::VectorXd::Zero(dim), radius = Eigen::VectorXd::Zero(dim);
  centre.head(6) = box.centre;
  radius.head(6).setConstant(box.radius);
  radius.tail(dim - 6).setConstant(options.parameter_deviation);
  LohnerSet set = lohner_start(centre, radius);
  if (box.basis) {  // centre + A r
    if (!(box.basis->transpose() * *box.basis).isApprox(Eigen::Matrix<double, 6, 6>::Identity(), 1e-12))
      throw std::invalid_argument("sample_map_jacobian: the basis must be orthogonal");
    set.basis.topLeftCorner(6, 6) = *box.basis;
    state_box_of(set);
  }
  try {
    return stepper.jacobian_over(set, box.t, sample_span(loop, box.t), order, through_controller, cut_order);
  } catch (const StepFailure& f) {
    throw std::runtime_error("sample_map_jacobian: " + f.what);
  }
}

namespace {
// The image (or the a-priori box) of the point x under the study's map with the plant's parameters deviated.
IVec6 point_step(const LoopSpec& loop, const EnclosureOptions& options, double t, const Vec6<double>& x,
                 const std::array<double, model::kDeviatedParameters>& delta,
                 const std::optional<Vec3<Interval>>& held_torque, bool apriori) {
  no_bounded_disturbance(options);
  LoopSpec deviated = loop;
  deviated.plant = deviated_plant<double>(loop.plant, delta);
  EnclosureOptions at_point = options;
  at_point.x0_radius = 0.0;
  at_point.parameter_deviation = 0.0;
  validate(deviated, at_point);
  const Stepper stepper(deviated, at_point);
  try {
    return stepper.image_of(lohner_start(x, Vec6<double>::Zero()), t, sample_span(loop, t), held_torque, apriori);
  } catch (const StepFailure& f) {
    throw std::runtime_error("sample map at a point: " + f.what);
  }
}
}  // namespace

IVec6 sample_map_image(const LoopSpec& loop, const EnclosureOptions& options, double t, const Vec6<double>& x,
                       const std::array<double, model::kDeviatedParameters>& delta,
                       const std::optional<Vec3<Interval>>& held_torque) {
  return point_step(loop, options, t, x, delta, held_torque, false);
}

IVec6 sample_map_apriori(const LoopSpec& loop, const EnclosureOptions& options, double t, const Vec6<double>& x) {
  return point_step(loop, options, t, x, {}, std::nullopt, true);
}

control::ControlOutput<Interval> controller_over_set(const LoopSpec& loop, const EnclosureOptions& options,
                                                     const SampleMapSet& set) {
  validate(loop, options);
  if (options.parameter_deviation > 0)
    throw std::invalid_argument("controller_over_set: the set has no parameter coordinates");
  if (!(set.basis.transpose() * set.basis).isApprox(Eigen::Matrix<double, 6, 6>::Identity(), 1e-12))
    throw std::invalid_argument("controller_over_set: the basis must be orthogonal");
  if (set.generators.rows() != 6 || !(set.r_radius.minCoeff() >= 0))
    throw std::invalid_argument("controller_over_set: 6 rows of generators and radii >= 0");
  LohnerSet s;
  s.centre = set.centre;
  s.basis = set.basis;
  s.r.resize(6);
  for (int i = 0; i < 6; ++i) s.r[i] = Interval(-set.r_radius[i], set.r_radius[i]);
  s.generators = set.generators;
  s.box.resize(6);
  state_box_of(s);
  const Stepper stepper(loop, options);
  try {
    return stepper.control_over(set.t, s).out;
  } catch (const StepFailure& f) {
    throw std::runtime_error("controller_over_set: " + f.what);
  }
}

}  // namespace afsmc::enclose
