// The sample map's interval Jacobian J (enclose/sample_map.hpp), checked against the map itself: for points y, z
// of a box, Φ(y) − Φ(z) ∈ J(box)·(y − z) (the mean-value theorem), with Φ's images enclosed separately. This is
// what a point run cannot check (its radius, about 10⁻¹², hides J), so each of J's forms is checked here: order
// 2 (point starts) and 3 (sets), through the controller's derivative and with the torque held, and with the
// parameters' columns. The negative controls: J's series cut without its remainder, J without the controller's
// derivative, J without the parameters' columns; each misses.
#include <catch2/catch.hpp>

#include <Eigen/QR>

#include "common/rng.hpp"
#include "enclose/sample_map.hpp"
#include "enclose/study_loop.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::enclose;

namespace {

constexpr std::uint64_t kSeed = 20261225;
constexpr int kPairs = 6;  // random pairs (y, z) per box

LoopSpec jacobian_loop(const std::string& scenario) {
  const study::Study s = study::default_study();
  return loop_spec(s, study::find_scenario(s, scenario));
}

EnclosureOptions options_for(const std::string& scenario, double parameter_deviation = 0.0) {
  EnclosureOptions o;
  if (scenario == "uncertain") o.force = EnclosureOptions::Force::Signal;
  o.parameter_deviation = parameter_deviation;
  return o;
}

// The simulated state at the samples `at` of the scenario's run (where the boxes are centred): the reaching
// phase, joint 1's entry into its layer (≈ 0.2 s) and inside it.
std::vector<std::pair<double, Vec6<double>>> states_of(const LoopSpec& loop, const std::vector<long>& at) {
  sim::IntegratorConfig in;
  in.method = sim::Method::Rk4;
  in.sample_time = loop.sample_time;
  sim::Scenario sc = loop.scenario;
  sc.duration = static_cast<double>(at.back() + 1) * loop.sample_time;
  const sim::SimulationResult run = sim::run_scenario(loop.plant, loop.controller, sc, in, loop.torque_limit);
  REQUIRE(run.ok());
  std::vector<std::pair<double, Vec6<double>>> r;
  for (const long k : at) {
    const auto& smp = run.series[static_cast<std::size_t>(k)];
    Vec6<double> x;
    x << smp.q, smp.qd;
    r.emplace_back(smp.t, x);
  }
  return r;
}

using Deviation = std::array<double, model::kDeviatedParameters>;

struct PointOfBox {
  Vec6<double> x;
  Deviation delta{};
};

PointOfBox random_point(Rng& rng, const Vec6<double>& centre, double radius, double deviation) {
  PointOfBox p;
  for (int i = 0; i < 6; ++i) p.x[i] = centre[i] + rng.uniform(-radius, radius);
  for (double& d : p.delta) d = deviation > 0 ? rng.uniform(-deviation, deviation) : 0.0;
  return p;
}

// How far Φ(y) − Φ(z) lies outside J·(y − z), component by component, relative to the difference's size
// (0: the two enclosures meet in every component). `columns` of J used: 6, or 10 with the parameters'.
// `slack` (per component, ≥ 0) widens J·(y − z) by ±slack: the factored form's generators.
double largest_miss(const IVec6& image_y, const IVec6& image_z, const IMatX& jac, const PointOfBox& y,
                    const PointOfBox& z, int columns, const Vec6<double>& slack = Vec6<double>::Zero()) {
  // y − z, enclosed. The deviations are those asked for; the plant's m_k (1 + δ_k) is rounded, which moves the
  // map by ~1e-16 δ_k ∂Φ/∂δ_k, far below its images' widths.
  IVecX step(columns);
  for (int j = 0; j < 6; ++j) step[j] = Interval(y.x[j]) - Interval(z.x[j]);
  for (int j = 6; j < columns; ++j) step[j] = Interval(y.delta[j - 6]) - Interval(z.delta[j - 6]);
  double miss = 0.0;
  for (int i = 0; i < 6; ++i) {
    Interval predicted(-slack[i], slack[i]);
    for (int j = 0; j < columns; ++j) predicted += jac(i, j) * step[j];
    const Interval actual = image_y[i] - image_z[i];
    const double gap = std::max(actual.lower() - predicted.upper(), predicted.lower() - actual.upper());
    const double size = std::max(boost::numeric::norm(actual), 1e-300);
    miss = std::max(miss, gap / size);
  }
  return miss;
}

// What one box's check measured: the largest miss over its pairs, and J's largest relative width (J must be
// informative: an infinitely wide J would contain anything).
struct BoxCheck {
  double miss = 0.0;
  double widest_entry = 0.0;
};

struct JacobianForm {
  int order = 3;
  bool through_controller = true;
  int cut_order = 0;
  bool parameter_columns = true;  // false: J's parameters' columns left out of the prediction (negative control)
  bool images_held = true;        // false with the held form: the images through the controller (negative control)
};

BoxCheck check_box(const LoopSpec& loop, const EnclosureOptions& o, double t, const Vec6<double>& centre, double radius,
                   const JacobianForm& form, std::uint64_t seed) {
  const SampleMapJacobian jm = sample_map_jacobian(loop, o, {t, centre, radius, std::nullopt}, form.order,
                                                   form.through_controller, form.cut_order);
  const int columns = form.parameter_columns ? static_cast<int>(jm.jacobian.cols()) : 6;
  // The held form holds one torque of its enclosure over the box, the same for both points.
  std::optional<Vec3<Interval>> held;
  if (!form.through_controller && form.images_held) {
    Vec3<Interval> tau;
    for (int i = 0; i < 3; ++i) tau[i] = Interval(boost::numeric::median(jm.torque_over[i]));
    held = tau;
  }
  BoxCheck c;
  for (Eigen::Index i = 0; i < jm.jacobian.rows(); ++i)
    for (Eigen::Index j = 0; j < jm.jacobian.cols(); ++j)
      c.widest_entry = std::max(c.widest_entry, boost::numeric::width(jm.jacobian(i, j)) /
                                                    std::max(1.0, boost::numeric::norm(jm.jacobian(i, j))));
  Rng rng(seed);
  for (int p = 0; p < kPairs; ++p) {
    const PointOfBox y = random_point(rng, centre, radius, o.parameter_deviation);
    const PointOfBox z = random_point(rng, centre, radius, o.parameter_deviation);
    const IVec6 iy = sample_map_image(loop, o, t, y.x, y.delta, held);
    const IVec6 iz = sample_map_image(loop, o, t, z.x, z.delta, held);
    c.miss = std::max(c.miss, largest_miss(iy, iz, jm.jacobian, y, z, columns));
  }
  return c;
}

const std::vector<long> kSamples = {0, 60, 200, 230, 400};
// Box radii: below the centred form's threshold (a point run's path: ∂τ/∂x from the law on Dual<Interval>),
// above it (∂τ/∂x from the centred form), and a set's.
constexpr double kPointRadius = 3e-9;
const std::vector<double> kRadii = {kPointRadius, 1e-7, 1e-5};

}  // namespace

TEST_CASE("Sample map: Phi(y) - Phi(z) lies in J (y - z) for J at order 2 and 3, through the controller or held",
          "[enclose][jacobian]") {
  for (const std::string scenario : {"constant", "uncertain"}) {
    const LoopSpec loop = jacobian_loop(scenario);
    const EnclosureOptions o = options_for(scenario);
    std::uint64_t case_index = 0;
    for (const auto& [t, x] : states_of(loop, kSamples))
      for (const double radius : kRadii)
        for (const int order : {2, 3})
          for (const bool through : {true, false}) {
            const std::uint64_t seed = derive_seed(kSeed, case_index++);
            INFO(scenario << " t = " << t << " radius " << radius << " order " << order
                          << (through ? " through the controller" : " torque held") << " seed " << seed);
            const BoxCheck c = check_box(loop, o, t, x, radius, {order, through, 0, true}, seed);
            CHECK(c.miss == 0.0);
            CHECK(c.widest_entry < 1e-2);
          }
  }
}

TEST_CASE("Sample map: J at order 2 and at order 3 meet in every entry (both hold the true Jacobian over the box)",
          "[enclose][jacobian]") {
  const LoopSpec loop = jacobian_loop("constant");
  const EnclosureOptions o = options_for("constant");
  for (const auto& [t, x] : states_of(loop, kSamples))
    for (const bool through : {true, false}) {
      const IMatX j2 = sample_map_jacobian(loop, o, {t, x, 1e-5, std::nullopt}, 2, through).jacobian;
      const IMatX j3 = sample_map_jacobian(loop, o, {t, x, 1e-5, std::nullopt}, 3, through).jacobian;
      int apart = 0;
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) apart += boost::numeric::overlap(j2(i, j), j3(i, j)) ? 0 : 1;
      INFO("t = " << t << (through ? " through the controller" : " torque held"));
      CHECK(apart == 0);
    }
}

TEST_CASE("Sample map: with a parameter box, J's columns of m1, m2, m3, Iz hold the map's change with them",
          "[enclose][jacobian]") {
  const LoopSpec loop = jacobian_loop("constant");
  const EnclosureOptions o = options_for("constant", 1e-6);
  std::uint64_t case_index = 100;
  double without_columns = 0.0;
  for (const auto& [t, x] : states_of(loop, kSamples)) {
    const std::uint64_t seed = derive_seed(kSeed, case_index++);
    INFO("t = " << t << " seed " << seed);
    const BoxCheck c = check_box(loop, o, t, x, 1e-7, {3, true, 0, true}, seed);
    CHECK(c.miss == 0.0);
    CHECK(c.widest_entry < 1e-2);
    without_columns = std::max(without_columns, check_box(loop, o, t, x, 1e-7, {3, true, 0, false}, seed).miss);
  }
  CHECK(without_columns > 1.0);  // the negative control, measured 3.9: the deviations' effect is outside J_x (y − z)
  CHECK_THROWS_AS(sample_map_jacobian(loop, o, {0.0, Vec6<double>::Zero(), 1e-7, std::nullopt}, 2, true),
                  std::invalid_argument);
}

TEST_CASE("Sample map: a J without its remainder or without the controller's derivative misses the map's change",
          "[enclose][jacobian]") {
  const LoopSpec loop = jacobian_loop("constant");
  const EnclosureOptions o = options_for("constant");
  const auto states = states_of(loop, kSamples);
  // J's series through h without its remainder (order 1 taken as exact): at some sample the map's change is
  // outside it, although every piece of the map is the honest one.
  std::uint64_t case_index = 200;
  for (const int order : {2, 3}) {
    double cut = 0.0;
    for (const auto& [t, x] : states)
      for (const double radius : {kPointRadius, 1e-7})
        cut = std::max(cut,
                       check_box(loop, o, t, x, radius, {order, true, 1, true}, derive_seed(kSeed, case_index++)).miss);
    INFO("order " << order);
    CHECK(cut > 1e-3);  // measured: 0.10 of the difference at order 2, 0.0098 at order 3
  }
  // The held form's J (no ∂τ/∂x) against the map through the controller: the controller's change is missed.
  double held = 0.0;
  for (const auto& [t, x] : states)
    held = std::max(held,
                    check_box(loop, o, t, x, 1e-7, {2, false, 0, true, false}, derive_seed(kSeed, case_index++)).miss);
  CHECK(held > 1.0);  // measured: 4.2 times the difference
}

namespace {

using Basis = Eigen::Matrix<double, 6, 6>;

// A seeded random orthogonal basis (the Q of a random matrix), as Lohner's sets carry.
Basis random_basis(Rng& rng) {
  Basis m;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) m(i, j) = rng.uniform(-1.0, 1.0);
  const Eigen::HouseholderQR<Basis> qr(m);
  return qr.householderQ() * Basis::Identity();
}

// The state where the simulated output v_i(x) = s_1 or e_1 crosses `level` between two samples (linear
// between them): a set centred there straddles that kink of the law (sat's edge, the fuzzy input's clamp).
std::pair<double, Vec6<double>> crossing(const LoopSpec& loop, bool of_s, double level) {
  sim::IntegratorConfig in;
  in.method = sim::Method::Rk4;
  in.sample_time = loop.sample_time;
  sim::Scenario sc = loop.scenario;
  sc.duration = 0.5;
  const sim::SimulationResult run = sim::run_scenario(loop.plant, loop.controller, sc, in, loop.torque_limit);
  REQUIRE(run.ok());
  const auto v = [&](std::size_t k) { return std::abs(of_s ? run.series[k].s[0] : run.series[k].e[0]) - level; };
  for (std::size_t k = 1; k < run.series.size(); ++k)
    if (v(k - 1) > 0 && v(k) <= 0) {
      const double theta = v(k - 1) / (v(k - 1) - v(k));
      Vec6<double> a, b;
      a << run.series[k - 1].q, run.series[k - 1].qd;
      b << run.series[k].q, run.series[k].qd;
      return {run.series[k - 1].t, a + theta * (b - a)};  // the sample's time: the reference is the earlier one's
    }
  FAIL("no crossing of " << level << " in the first 0.5 s");
  return {};
}

// Φ(y) − Φ(z) against the step's factored form, ja (r_y − r_z) + 2 (inputs [−1, 1]³ + input_box), for random
// pairs of the set centre + A r, r ∈ [−radius, radius]⁶ (the largest miss relative to the difference; 0:
// every component meets), and against J·(y − z) too.
struct BasisCheck {
  double miss_factored = 0.0, miss_product = 0.0;
  bool has_factored = false;
};
BasisCheck check_basis(const LoopSpec& loop, const EnclosureOptions& o, double t, const Vec6<double>& centre,
                       double radius, const Basis& basis, int cut_order, std::uint64_t seed) {
  const SampleMapJacobian jm = sample_map_jacobian(loop, o, {t, centre, radius, basis}, 3, true, cut_order);
  BasisCheck c;
  c.has_factored = jm.factored.has_value();
  Vec6<double> slack = Vec6<double>::Zero();
  if (c.has_factored)
    for (int i = 0; i < 6; ++i) {
      Interval g(boost::numeric::norm(jm.factored->input_box[i]));
      for (int k = 0; k < 3; ++k) g += Interval(std::abs(jm.factored->inputs(i, k)));
      slack[i] = (Interval(2.0) * g).upper();
    }
  Rng rng(seed);
  const int columns = static_cast<int>(jm.jacobian.cols());
  for (int p = 0; p < kPairs; ++p) {
    PointOfBox ry = random_point(rng, Vec6<double>::Zero(), radius, o.parameter_deviation);
    PointOfBox rz = random_point(rng, Vec6<double>::Zero(), radius, o.parameter_deviation);
    if (p % 2 == 1)  // corners, where the set reaches furthest across a kink
      for (int m = 0; m < 6; ++m) {
        ry.x[m] = ry.x[m] >= 0 ? radius : -radius;
        rz.x[m] = -ry.x[m];
      }
    const PointOfBox y{centre + basis * ry.x, ry.delta}, z{centre + basis * rz.x, rz.delta};
    const IVec6 iy = sample_map_image(loop, o, t, y.x, y.delta);
    const IVec6 iz = sample_map_image(loop, o, t, z.x, z.delta);
    if (c.has_factored)
      c.miss_factored = std::max(c.miss_factored, largest_miss(iy, iz, jm.factored->ja, ry, rz, columns, slack));
    c.miss_product = std::max(c.miss_product, largest_miss(iy, iz, jm.jacobian, y, z, columns));
  }
  return c;
}

}  // namespace

// The sets of a wide run carry a rotated basis A, and the step takes J A in factored form, J_x A + J_τ T with
// T = ∂τ/∂x A along A's columns (its second derivatives in centred form) and T's spread as generators along
// J_τ: that, and J, must hold the map's change, also on sets that straddle sat(s_1/φ_1)'s edge or the clamp of
// the fuzzy input e_1/e_universe, where the law's first derivative jumps and no second derivative bounds it.
TEST_CASE(
    "Sample map: the factored J A on a rotated basis holds the map's change, across the layer's edge and the "
    "fuzzy clamp",
    "[enclose][jacobian]") {
  const LoopSpec loop = jacobian_loop("constant");
  const EnclosureOptions o = options_for("constant");
  std::vector<std::pair<double, Vec6<double>>> at = states_of(loop, kSamples);
  at.push_back(crossing(loop, true, loop.controller.switching.phi[0]));      // s_1 at the layer's edge
  at.push_back(crossing(loop, false, loop.controller.fuzzy.e_universe[0]));  // e_1 at the clamp
  std::uint64_t case_index = 300;
  double cut = 0.0;
  for (const auto& [t, x] : at)
    for (const double radius : {1e-6, 1e-5, 1e-4}) {
      const std::uint64_t seed = derive_seed(kSeed, case_index++);
      Rng rng(seed);
      const Basis basis = random_basis(rng);
      INFO("t = " << t << " radius " << radius << " seed " << seed);
      const BasisCheck c = check_basis(loop, o, t, x, radius, basis, 0, seed);
      CHECK(c.has_factored);
      CHECK(c.miss_factored == 0.0);
      CHECK(c.miss_product == 0.0);
      if (radius == 1e-5) cut = std::max(cut, check_basis(loop, o, t, x, radius, basis, 1, seed).miss_factored);
    }
  CHECK(cut > 1e-3);  // negative control: J A's series cut at order 1 without its remainder misses
  // With a parameter box A's columns of m1, m2, m3, Iz are the parameters' own (δ is a coordinate of the set):
  // J A's columns there are J's parameter columns, its state columns see no parameter.
  const EnclosureOptions with_parameters = options_for("constant", 1e-6);
  for (const auto& [t, x] : states_of(loop, kSamples)) {
    const std::uint64_t seed = derive_seed(kSeed, case_index++);
    Rng rng(seed);
    INFO("parameter box, t = " << t << " seed " << seed);
    const BasisCheck c = check_basis(loop, with_parameters, t, x, 1e-6, random_basis(rng), 0, seed);
    CHECK(c.has_factored);
    CHECK(c.miss_factored == 0.0);
    CHECK(c.miss_product == 0.0);
  }
}

TEST_CASE("Sample map: an order out of range or a bounded disturbance is refused", "[enclose][jacobian]") {
  const LoopSpec loop = jacobian_loop("constant");
  EnclosureOptions o = options_for("constant");
  const SampleMapBox box{0.0, Vec6<double>::Zero(), 1e-7, std::nullopt};
  CHECK_THROWS_AS(sample_map_jacobian(loop, o, box, 4, true), std::invalid_argument);
  CHECK_THROWS_AS(sample_map_jacobian(loop, o, box, 1, true), std::invalid_argument);
  o.force = EnclosureOptions::Force::Bound;
  o.disturbance_bound = Vec3<double>::Constant(1.0);
  CHECK_THROWS_AS(sample_map_jacobian(loop, o, box, 3, true), std::invalid_argument);
  CHECK_THROWS_AS(sample_map_image(loop, o, 0.0, Vec6<double>::Zero(), Deviation{}), std::invalid_argument);
}

namespace {

// How far the law at points of `set` lies outside the enclosure over the set (0: all inside): s and τ of every
// joint at its corners and at `random` seeded points centre + G g, each point's own enclosure (a point set).
double largest_output_miss(const LoopSpec& loop, const EnclosureOptions& o, const SampleMapSet& set,
                           const SampleMapSet& points_of, int random, std::uint64_t seed) {
  const control::ControlOutput<Interval> over = controller_over_set(loop, o, set);
  Rng rng(seed);
  const auto outside = [](const Interval& x, const Interval& v) {
    return std::max({0.0, x.lower() - v.upper(), v.lower() - x.upper()});
  };
  double miss = 0.0;
  const Eigen::Index m = points_of.generators.cols();
  for (int k = 0; k < (1 << m) + random; ++k) {
    Eigen::VectorXd g(m);
    for (Eigen::Index c = 0; c < m; ++c) g[c] = k < (1 << m) ? ((k >> c) & 1 ? 1.0 : -1.0) : rng.uniform(-1.0, 1.0);
    SampleMapSet p;
    p.t = points_of.t;
    p.centre = points_of.centre + points_of.generators * g;
    const control::ControlOutput<Interval> at = controller_over_set(loop, o, p);
    for (int i = 0; i < 3; ++i) miss = std::max({miss, outside(over.s[i], at.s[i]), outside(over.tau[i], at.tau[i])});
  }
  return miss;
}

}  // namespace

// Under a bounded disturbance the controller over a set is also taken over pieces of its box (joint_over_pieces),
// in centred form from each piece's centre, which need not lie in the set. A set thin across s_1 just outside
// joint 1's layer and long along the surface has a box whose pieces reach into the layer: their centred forms must
// take sat's derivative over the pieces' own s_1, not over the set's, which sees no kink.
TEST_CASE("Over a thin set just outside the layer's edge the controller's enclosure holds the law at the set's points",
          "[enclose][jacobian]") {
  const LoopSpec loop = jacobian_loop("constant");
  EnclosureOptions o;
  o.force = EnclosureOptions::Force::Bound;
  o.disturbance_bound = Vec3<double>(5.0, 10.0, 5.0);
  const double phi = loop.controller.switching.phi[0];
  const auto [t, x0] = crossing(loop, true, phi);
  const auto s1 = [&, t = t](const Vec6<double>& x) {
    SampleMapSet p;
    p.t = t;
    p.centre = x;
    return boost::numeric::median(controller_over_set(loop, o, p).s[0]);
  };
  // ∇s_1 in the (q1, q̇1) plane by central differences (it only shapes the set)
  const double h = 1e-6;
  const Vec6<double> eq = Vec6<double>::Unit(0), ev = Vec6<double>::Unit(3);
  const double dq = (s1(x0 + h * eq) - s1(x0 - h * eq)) / (2 * h), dv = (s1(x0 + h * ev) - s1(x0 - h * ev)) / (2 * h);
  const double sign = s1(x0) > 0 ? 1.0 : -1.0;
  const Vec6<double> across = (dq * eq + dv * ev) / (dq * dq + dv * dv);  // s_1 changes by 1 along it
  const Vec6<double> along = (-dv * eq + dq * ev) / std::hypot(dq, dv);   // s_1 constant to first order
  const auto thin_set = [&, t = t](double offset) {
    SampleMapSet set;
    set.t = t;
    set.centre = x0 + sign * offset * across;
    set.generators.resize(6, 2);
    set.generators.col(0) = 0.004 * across;
    set.generators.col(1) = 0.02 * along;
    return set;
  };
  const SampleMapSet outside_layer = thin_set(0.006);  // s_1 within ±(φ + [0.002, 0.010])
  INFO("t = " << t << ", dq " << dq << ", dv " << dv);
  CHECK(largest_output_miss(loop, o, outside_layer, outside_layer, 40, derive_seed(kSeed, 400)) == 0.0);
  // The check can fail: the enclosure over the same set moved into the layer misses its points.
  CHECK(largest_output_miss(loop, o, thin_set(-0.006), outside_layer, 40, derive_seed(kSeed, 401)) >
        1e-3);  // measured: 0.020
}
