// The generators of the property suite: within their bounds, valid configurations, and shrinking toward the
// simple case (so a failure ends small).
#include "test_properties_support.hpp"

#include <cmath>
#include <numbers>

#include "common/errors.hpp"
#include "control/disturbance.hpp"
#include "control/validate.hpp"
#include "properties/generators.hpp"
#include "properties/model_properties.hpp"

using namespace afsmc;
using namespace afsmc::properties;

namespace {

bool within(const Vec3<double>& v, const Vec3<double>& lo, const Vec3<double>& hi) {
  return (v.array() >= lo.array()).all() && (v.array() <= hi.array()).all();
}

}  // namespace

TEST_CASE("zigzag_offset visits the simple value first, then both sides by distance", "[prop][generators]") {
  const std::vector<std::int64_t> both{0, 1, -1, 2, -2, 3, -3};
  for (std::int64_t k = 0; k < 7; ++k) CHECK(zigzag_offset(k, 5, 5) == both[static_cast<std::size_t>(k)]);
  // One step below, three above: 0, +1, -1, then the remaining side.
  const std::vector<std::int64_t> lopsided{0, 1, -1, 2, 3};
  for (std::int64_t k = 0; k < 5; ++k) CHECK(zigzag_offset(k, 1, 3) == lopsided[static_cast<std::size_t>(k)]);
  CHECK(zigzag_offset(3, 3, 1) == -2);  // the longer side is below
}

TEST_CASE("in_range rejects an empty or non-finite range", "[prop][generators]") {
  CHECK_THROWS_AS(in_range(1.0, 0.0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(in_range(0.0, std::nan(""), 0.0), std::invalid_argument);
}

TEST_CASE("generated values stay within the configured region", "[prop][generators]") {
  const SuiteConfig c = test::default_suite();
  const proofs::Region& r = c.region;
  rc::prop("joint states in the box and within the velocity bound", [r] {
    const JointState x = *joint_state(r);
    RC_ASSERT(within(x.q, r.q_lo, r.q_hi));
    RC_ASSERT(within(x.qd, -r.qd_max, r.qd_max));
  });
  rc::prop("tracking errors, desired accelerations and disturbances within their bounds", [r, c] {
    const TrackingError e = *tracking_error(r);
    RC_ASSERT(within(e.e, -r.e_max, r.e_max));
    RC_ASSERT(within(e.ed, -r.ed_max, r.ed_max));
    RC_ASSERT(within(*desired_acceleration(r), -r.qdd_des_max, r.qdd_des_max));
    RC_ASSERT(within(*disturbance_value(c.fext_max), -c.fext_max, c.fext_max));
    const control::DisturbanceConfig d = *disturbance_signal(c.fext_max, 1.0);
    RC_ASSERT(within(control::disturbance_bound(d), Vec3<double>::Zero(), c.fext_max));
  });
  rc::prop("parameter deviations within the region's", [] {
    const double dev = *in_range(0.0, 0.9, 0.0);
    const Deviation d = *parameter_deviation(dev);
    for (double x : d.delta) RC_ASSERT(std::abs(x) <= dev);
  });
  rc::prop("desired trajectories keep q_d in the box, |qd_d| <= qd_max and |qdd_d| <= qdd_des_max", [r] {
    const control::TrajectoryConfig t = *desired_trajectory(r);
    RC_ASSERT(within(t.target, r.q_lo, r.q_hi));
    for (int i = 0; i < 3; ++i) {
      const double w = 2.0 * std::numbers::pi * t.frequency[i];
      RC_ASSERT(t.amplitude[i] * w <= r.qd_max[i] * (1 + 1e-12));
      RC_ASSERT(t.amplitude[i] * w * w <= r.qdd_des_max[i] * (1 + 1e-12));
      RC_ASSERT(t.amplitude[i] <= r.e_max[i]);
    }
  });
}

TEST_CASE("generated controller configurations are valid", "[prop][generators]") {
  rc::prop("controller_config() passes control::validate; singletons 0 < S < MS < M < ML < L", [] {
    const control::ControllerConfig k = *controller_config();
    RC_TAG(control::to_string(k.kind), control::to_string(k.switching.kind), control::to_string(k.fuzzy.membership));
    control::validate(k);  // throws InputError (a failure) on an invalid configuration
    for (int j = 0; j + 1 < 5; ++j) RC_ASSERT(k.fuzzy.output[j] < k.fuzzy.output[j + 1]);
    RC_ASSERT(k.fuzzy.output[0] > 0.0);
    RC_ASSERT((k.switching.phi.array() > 0.0).all());
    RC_ASSERT((k.switching.K.array() >= 0.0).all());
  });
}

TEST_CASE("a failing property shrinks to the simple case: zero velocity, nominal plant, one coordinate",
          "[prop][generators]") {
  const SuiteConfig c = test::workspace_suite();  // a box that contains q = 0
  // A claim that is false for q3 >= 1: the shrunk counterexample keeps only q3, just above 1.
  Property p = make_property(meta("P.test.q3_below_1", "", {}, "q3 < 1", "q3"), model_case(c),
                             [](const ModelCase& x) { return below(x.x.q[2], 1.0, "q3"); });
  const PropertyRun run = test::run_fixed(p, 100, 42, p.shrink_budget);  // run_fixed does not shrink by default
  REQUIRE(run.verdict == Verdict::Fail);
  const auto& s = run.worst.state;
  CHECK(s.at("q")[0] == 0.0);
  CHECK(s.at("q")[1] == 0.0);
  CHECK(s.at("q")[2] >= 1.0);
  CHECK(s.at("q")[2] < 1.0 + 1e-5);  // within a few grid steps of the boundary
  for (const char* part : {"qd", "qdd", "tau"})
    for (double v : s.at(part)) CHECK(v == 0.0);
  CHECK(run.first_failure.value >= 1.0);
  CHECK(run.counterexample.find("q = [0, 0, ") != std::string::npos);
}
