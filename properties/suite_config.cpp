#include "properties/suite_config.hpp"

#include <sstream>

#include "control/disturbance.hpp"
#include "proofs/region_point.hpp"
#include "properties/cases.hpp"
#include "study/study.hpp"

namespace afsmc::properties {

SuiteConfig suite_config(const study::Study& s) {
  SuiteConfig c;
  c.plant = model::Model<double>(s.plant.variant, s.plant.params);
  c.controller = s.controller;
  c.region = s.region;
  c.box.q_lo = s.region.q_lo;
  c.box.q_hi = s.region.q_hi;
  c.box.qd_max = s.region.qd_max;
  c.fext_max = s.region.fext_max;
  for (const auto& sc : s.scenarios) c.fext_max = c.fext_max.cwiseMax(control::disturbance_bound(sc.disturbance));
  c.integrator = s.integrator;
  c.loop_integrator = s.integrator;
  if (s.integrator.mode == sim::Mode::SampledData && s.integrator.method == sim::Method::Cvode) {
    c.loop_integrator.method = sim::Method::Rk4;
    c.loop_integrator.rk4_substeps = 1;
  }
  c.rk4_tolerance = 1e4 * s.integrator.rtol;
  return c;
}

std::string describe(const SuiteConfig& c) {
  std::ostringstream os;
  os << "plant " << model::to_string(c.plant.variant()) << ", controller " << control::to_string(c.controller.kind)
     << "/" << control::to_string(c.controller.law) << "/" << control::to_string(c.controller.switching.kind)
     << " (nominal " << model::to_string(c.controller.nominal_variant) << "); " << proofs::describe_region(c.region)
     << "; |qdd| <= " << show_vec(c.box.qdd_max) << ", |tau| <= " << show_vec(c.box.tau_max)
     << "; |f_ext| <= " << show_vec(c.fext_max) << "; closed-loop horizon " << c.horizon << " s";
  return os.str();
}

}  // namespace afsmc::properties
