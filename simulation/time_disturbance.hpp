#pragma once
// A disturbance that depends on time only, as control::Disturbance does for every kind (it ignores q, q̇).
// make_closed_loop wraps it in this type so that PlantOde can recognise it (std::function::target) and
// evaluate it once per distinct time: RK4's two stages at t + h/2 share one, its last stage usually hits the
// next sample's time, and the sample itself asks at t_k again. Band-limited noise is 48 sines per
// evaluation, 65 % of a Monte Carlo campaign's CPU before this cache.
#include <memory>

#include "control/disturbance.hpp"

namespace afsmc::sim {

struct TimeOnlyDisturbance {
  std::shared_ptr<const control::Disturbance> d;
  Vec3<double> operator()(double t, const Vec3<double>& q, const Vec3<double>& qd) const { return d->at(t, q, qd); }
};

}  // namespace afsmc::sim
