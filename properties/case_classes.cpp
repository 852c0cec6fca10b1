#include "properties/case_classes.hpp"

#include <rapidcheck.h>
#include <cmath>

#include "control/fuzzy_tuner.hpp"
#include "properties/law_properties.hpp"
#include "properties/loop_properties.hpp"
#include "simulation/run_scenario.hpp"
#include "study/enum_names.hpp"

namespace afsmc::properties {

namespace {

std::string counted(int n, const char* what) {
  std::string out = std::to_string(n);
  out += ' ';
  out += what;
  return out;
}

std::string named(const char* what, const char* name) {
  std::string out = what;
  out += ' ';
  out += name;
  return out;
}

void classify_signals(const LoopCase& x) {
  RC_TAG(named("reference", study::name_of(x.trajectory.kind)));
  RC_TAG(named("disturbance", study::name_of(x.disturbance.kind)));
}

}  // namespace

std::string sign_cell(const Vec3<double>& v) {
  std::string out = "(";
  for (int i = 0; i < 3; ++i) {
    if (i > 0) out += ", ";
    out += v[i] > 0 ? "+" : v[i] < 0 ? "-" : "0";
  }
  out += ')';
  return out;
}

void classify_model_case(const ModelCase& x) {
  RC_CLASSIFY(x.x.qd.isZero(0.0), "at rest (qd = 0)");
  RC_CLASSIFY(!x.x.qd.isZero(0.0), "moving (qd != 0)");
  bool nominal = true;
  for (double d : x.dev.delta) nominal = nominal && d == 0.0;
  RC_CLASSIFY(nominal, "nominal plant");
  RC_CLASSIFY(!nominal, "deviated plant");
}

void classify_fuzzy_case(const control::FuzzyConfig& f, const FuzzyCase& x) {
  const auto j = static_cast<std::size_t>(x.joint);
  RC_TAG(named("joint", std::to_string(x.joint + 1).c_str()));
  RC_CLASSIFY(std::abs(x.e) <= f.e_universe[j], "e inside its universe");
  RC_CLASSIFY(std::abs(x.e) > f.e_universe[j], "e beyond its universe (saturated)");
  RC_CLASSIFY(std::abs(x.ed) <= f.ed_universe[j], "ed inside its universe");
  RC_CLASSIFY(std::abs(x.ed) > f.ed_universe[j], "ed beyond its universe (saturated)");
}

void classify_fuzzy_step_case(const control::FuzzyConfig& f, const FuzzyCase& x) {
  const auto j = static_cast<std::size_t>(x.joint);
  bool e_centre = false, ed_centre = false;
  for (double centre : control::kFuzzyCentres) {
    e_centre = e_centre || x.e == centre * f.e_universe[j];
    ed_centre = ed_centre || x.ed == centre * f.ed_universe[j];
  }
  RC_CLASSIFY(e_centre, "e at a set centre");
  RC_CLASSIFY(ed_centre, "ed at a set centre");
  RC_CLASSIFY(!e_centre && !ed_centre, "off the set centres");
}

void classify_law_case(const SuiteConfig& c, const LawCase& x) {
  const Vec3<double> s = proofs::law_at(proof_system(c, true), x.x).s;
  const bool outside = outside_layer(c.controller.switching, s);
  RC_TAG(named("s in", sign_cell(s).c_str()));
  RC_CLASSIFY(outside, "s outside the boundary layer");
  RC_CLASSIFY(!outside, "s inside the boundary layer");
  RC_CLASSIFY(!x.x.fext.isZero(0.0), "f_ext != 0");
}

void classify_loop_case(const SuiteConfig& c, const LoopCase& x) {
  classify_signals(x);
  if (c.controller.kind == control::ControllerKind::Ctc) return;  // no sliding surface
  const ReachingBound b = reaching_bound(c, x);
  const Vec3<double> phi = sim::boundary_layer(c.controller);
  int outside = 0, bounded = 0;
  for (int i = 0; i < 3; ++i) {
    outside += std::abs(b.s0[i]) > phi[i];
    bounded += b.eta[i] > 0;
  }
  RC_TAG(counted(outside, "joint(s) with s(0) outside the layer"));
  RC_TAG(counted(bounded, "joint(s) with eta > 0"));
}

void classify_numerics_case(const NumericsCase& x) { classify_signals(x.loop); }

}  // namespace afsmc::properties
