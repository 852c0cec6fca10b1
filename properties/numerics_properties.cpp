#include "properties/numerics_properties.hpp"

#include <algorithm>
#include <cmath>

#include "properties/case_classes.hpp"
#include "properties/generators.hpp"
#include "properties/loop_properties.hpp"

namespace afsmc::properties {

rc::Gen<NumericsCase> numerics_case(const SuiteConfig& c) {
  const double shortest = 10.0 * c.integrator.sample_time;
  return rc::gen::build(
      first_field(&NumericsCase::loop, loop_case(c, 1.0, /*allow_step=*/false)),
      rc::gen::set(&NumericsCase::horizon, in_range(shortest, std::max(shortest, c.numerics_horizon), shortest)));
}

Observation eval_numerics_cvode_vs_rk4(const SuiteConfig& c, const NumericsCase& x) {
  sim::ClosedLoopSystem cv = loop_of(c, c.controller, x.loop, x.horizon);
  cv.integrator.method = sim::Method::Cvode;  // whatever the study's method: this property checks CVODE
  sim::ClosedLoopSystem rk = cv;
  rk.integrator.method = sim::Method::Rk4;
  rk.integrator.rk4_substeps = c.rk4_substeps;
  const sim::SimulationResult a = sim::simulate_closed_loop(cv), b = sim::simulate_closed_loop(rk);
  if (a.status != b.status || a.series.size() != b.series.size()) {
    return violated(std::string("CVODE run ended ") + sim::to_string(a.status) + " after " +
                    std::to_string(a.series.size()) + " samples, RK4 run " + sim::to_string(b.status) + " after " +
                    std::to_string(b.series.size()));
  }
  if (!a.ok()) return not_evaluable(std::string("both runs ended ") + sim::to_string(a.status) + ": " + a.message);
  double worst = 0.0, at = 0.0;
  for (std::size_t k = 0; k < a.series.size(); ++k) {
    const auto &p = a.series[k], &r = b.series[k];
    for (int i = 0; i < 3; ++i) {
      const double dq = std::abs(p.q[i] - r.q[i]) / std::max(1.0, std::abs(r.q[i]));
      const double dv = std::abs(p.qd[i] - r.qd[i]) / std::max(1.0, std::abs(r.qd[i]));
      if (std::max(dq, dv) > worst) {
        worst = std::max(dq, dv);
        at = r.t;
      }
    }
  }
  return at_most(worst, c.rk4_tolerance,
                 "max relative |x_cvode - x_rk4| over q, qd (at t = " + std::to_string(at) + " s)");
}

std::vector<Property> numerics_properties(const SuiteConfig& c) {
  Property p = meta("P.numerics.cvode_vs_rk4", "integrator agreement", {},
                    "CVODE agrees with the fixed-step RK4 reference on random short closed loops to the accumulated "
                    "tolerance rk4_tolerance",
                    "max relative |x_cvode - x_rk4|", true, 10, 100);
  p.simulates = p.speculate = true;
  return {make_property(
      p, numerics_case(c), [c](const NumericsCase& x) { return eval_numerics_cvode_vs_rk4(c, x); },
      classify_numerics_case)};
}

}  // namespace afsmc::properties
