// What each proof objective assumes, in one table: the region and plant it covers, the disturbance, the
// reference class, continuous or sampled time, the switching, and the arithmetic it rests on. The region's
// string is printed once, in the headline; the rows say how each objective departs from it.
#include <cmath>

#include "common/text_format.hpp"
#include "gate/certificates_text.hpp"
#include "reports/markdown_blocks.hpp"
#include "reports/report_sections.hpp"

namespace afsmc::reports::sections {
namespace {

using namespace md;

// B's reference class (how fast q_d may move in B).
std::string trajectory_class(const campaign::Results& r) {
  if (!campaign::certified_certificate(r, "R.invariant")) return "R.invariant not certified";
  const double qd_des = campaign::set_reference_speed(r);
  if (!std::isfinite(qd_des)) return "not stated by R.invariant";
  return qd_des <= 1e-12 ? "references at rest (q_dot_des = 0)" : "|q_dot_des,i| <= " + fmt_num(qd_des);
}

}  // namespace

std::string assumptions_section(const campaign::Results& r) {
  const auto& s = r.study;
  const auto& R = s.region;
  const bool exact = R.parameter_deviation == 0.0 && s.controller.nominal_variant == s.plant.variant &&
                     s.controller.nominal == s.plant.params;
  const std::string plant = exact ? "= nominal" : "nominal x(1 +- " + fmt_num(R.parameter_deviation) + ")";
  const std::string fext = R.fext_max.isZero() ? "none" : "|f_ext| <= " + fmt_vec3(R.fext_max);
  const std::string law = control::to_string(s.controller.switching.kind);
  const std::string switching =
      law + (R.outside_boundary_layer && s.controller.switching.kind != control::Switching::Sign
                 ? ", dV/dt < 0 asked outside the layer"
                 : "");
  const std::string intervals =
      "intervals, outward rounding (glibc's sin, cos, exp, tanh taken within 1 ulp, stepped out 2)";
  const std::string ts = fmt_num(s.integrator.sample_time * 1e3) + " ms";
  std::vector<std::vector<std::string>> rows{
      {"stability argument O5-O10", "the region", plant, fext, "|q_dd_des| <= " + fmt_vec3(R.qdd_des_max), "continuous",
       switching, "double (Ipopt starts and sampling: found no violation, not a proof)"},
      {"certificates C.*", "the region (conditions: its sliding domain D)", plant, fext,
       "|q_dd_des| <= " + fmt_vec3(R.qdd_des_max), "continuous", switching,
       intervals + "; proof logs re-checked on Arb without it (gate --certificates)"},
      {"R.reaching, R.invariant, R.settling", "the region; B inside it", plant, fext, trajectory_class(r), "continuous",
       switching, intervals},
      {"R.sampled", "B's covering box", plant, fext, trajectory_class(r), "sampled-data, torque held " + ts, switching,
       intervals},
      {"validated enclosures of the runs", "each scenario's run from its start", "the study's plant", "its own signal",
       "the scenario's", "sampled-data, torque held " + ts, law,
       intervals + "; Taylor series of order 8 with its remainder"},
      {"scenarios, Monte Carlo, properties", "the runs and sampled cases", "the study's plant (Monte Carlo: drawn)",
       "the scenarios' and the draws'", "the scenarios'", "sampled-data, " + ts, law,
       "double, the perturbations' sines by SLEEF (3.5 ulp): simulated or sampled, not a proof"},
  };
  for (auto& row : rows)
    for (auto& c : row) c = md_escape(c);
  std::string out = heading(2, "Assumptions of each proof objective");
  out +=
      "The region is the headline's. Each row is what that objective's verdict covers and rests on; a verdict "
      "says nothing outside its row.\n\n";
  out += table({"objective", "region", "plant", "f_ext", "reference class", "time", "switching", "arithmetic"}, rows);
  return out;
}

}  // namespace afsmc::reports::sections
