#pragma once
// rapidcheck generators for the property suite, composed from one primitive (a bounded double that
// shrinks toward a chosen simple value) and bounded by the configured region. Every generator shrinks
// toward the simple case: zero velocities, zero tracking error, nominal plant parameters, no disturbance,
// a constant reference, so that a failure ends as a small counterexample.
//
// The primitive draws an integer index with rc::gen::inRange (which shrinks toward its lower end, 0, and
// scales its range with rapidcheck's size, so early cases are simple) and maps index k to a grid point
// at distance ⌈k/2⌉ steps from the simple value, alternating sides: index 0 is the simple value, and
// shrinking the index moves the value toward it from either side. Both ends of the range are grid points.
#include <array>
#include <cstdint>

#include <rapidcheck.h>

#include "control/controller_config.hpp"
#include "control/signal_config.hpp"
#include "model/parameters.hpp"
#include "proofs/region.hpp"
#include "properties/cases.hpp"

namespace afsmc::properties {

inline constexpr std::int64_t kGridSteps = std::int64_t{1} << 20;  // resolution of a range: 2^-20 of its width

// The value of grid index k for a range of `below` steps under and `above` steps over the simple value
// (exposed for tests of the shrink order): 0 -> 0, then +1, -1, +2, -2, ... while both sides last.
std::int64_t zigzag_offset(std::int64_t k, std::int64_t below, std::int64_t above);

// A double in [lo, hi] that shrinks toward `simple` (clamped into the range). lo ≤ hi, both finite.
rc::Gen<double> in_range(double lo, double hi, double simple, std::int64_t steps = kGridSteps);
// [-max, max], shrinking toward 0.
rc::Gen<double> symmetric(double max);
// An integer in [lo, hi], shrinking toward `simple`.
rc::Gen<int> int_in_range(int lo, int hi, int simple);
// A default T whose `field` is drawn from `gen`: the starting value of rc::gen::build(first_field(...),
// rc::gen::set(...)...). rc::gen::build<T>(set, ...) would draw a default T first, one more split of the
// random stream than the fields' gen::tuple had, and so change every generated case (and the report).
template <class T, class Field>
rc::Gen<T> first_field(Field T::*field, rc::Gen<Field> gen) {
  return rc::gen::map(std::move(gen), [field](Field value) {
    T t{};
    t.*field = std::move(value);
    return t;
  });
}

// Componentwise in [lo, hi], shrinking toward `simple`.
rc::Gen<Vec3<double>> vec3_in(const Vec3<double>& lo, const Vec3<double>& hi, const Vec3<double>& simple);
// Componentwise in [-max, max], shrinking toward 0.
rc::Gen<Vec3<double>> vec3_symmetric(const Vec3<double>& max);

// Joint positions in the region's box (shrinking toward the box point nearest the origin) and
// velocities within ±qd_max (shrinking toward 0).
rc::Gen<Vec3<double>> joint_positions(const proofs::Region& r);
rc::Gen<Vec3<double>> joint_velocities(const proofs::Region& r);
rc::Gen<JointState> joint_state(const proofs::Region& r);
// Tracking errors e, ė within ±e_max, ±ed_max (shrinking toward zero error).
rc::Gen<TrackingError> tracking_error(const proofs::Region& r);
// Desired accelerations within ±qdd_des_max.
rc::Gen<Vec3<double>> desired_acceleration(const proofs::Region& r);
// Plant deviations δ_k ∈ [-dev, dev] of m1, m2, m3, Iz (shrinking toward the nominal plant).
rc::Gen<Deviation> parameter_deviation(double dev);
// A pointwise disturbance f_ext with |f_i| ≤ scale·bound_i (scale > 1 deliberately exceeds the bound).
rc::Gen<Vec3<double>> disturbance_value(const Vec3<double>& bound, double scale = 1.0);
// A point of the proof region (proofs/region_point.hpp): state, error, q̈_d, f_ext within ±scale·fext_max,
// deviations within the region's parameter_deviation.
rc::Gen<LawCase> law_case(const proofs::Region& r, const Vec3<double>& fext_max, double fext_scale = 1.0);

// A disturbance signal: kind (shrinking toward none), amplitudes within scale·bound, frequency ≤ 5 Hz,
// step time within [0, horizon], a small seed. `allow_step` = false leaves out the step (a jump inside a
// sample interval, across which a fixed-step integrator is no reference).
rc::Gen<control::DisturbanceConfig> disturbance_signal(const Vec3<double>& bound, double horizon, double scale = 1.0,
                                                       bool allow_step = true);
// A desired trajectory within the region: a constant target in the box or a sinusoid about it whose
// speed A·ω ≤ qd_max and acceleration A·ω² ≤ qdd_des_max (shrinking toward a constant target).
rc::Gen<control::TrajectoryConfig> desired_trajectory(const proofs::Region& r);

// Valid controller configurations, for properties of the suite itself: singletons 0 < S < MS < M < ML < L,
// positive universes, any rule table (shrinking toward Figure 2), φ > 0, K ≥ 0, positive λ, kp, kd.
rc::Gen<control::FuzzyConfig> fuzzy_config();
rc::Gen<control::SwitchingConfig> switching_config();
rc::Gen<control::ControllerConfig> controller_config();

// The plant parameters scaled by (1 + δ_k): m1, m2, m3, Iz (as proofs::deviated_plant does).
model::Parameters<double> deviated(const model::Parameters<double>& p, const Deviation& dev);

}  // namespace afsmc::properties
