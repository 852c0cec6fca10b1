#pragma once
// What a verdict rests on, in words: the study's region in one line, the strengths behind the gating
// checks, and where each scenario's trajectory lies relative to the region. Pure functions of Results.
#include <string>
#include <vector>

#include "campaign/results.hpp"

namespace afsmc::gate {

// "q = [1.047, 1.571, 3.142] +- [0.5, 0.5, 0.5] (the Section 4 target), |q_dot| <= 0.5, |e| <= 0.02, ...,
// no disturbance, exact model".
std::string region_line(const study::Study& s);

// The strengths of a list of evidence, strongest first, each with its count: "searched (6), identity (4)".
std::string strengths_text(const std::vector<Evidence>& ev);

// The strength of the stability argument: Certified when the certificates of its conditions
// (argument_certificates: λ_min(M) > 0, (9), (10), the decrease; or those of its corrected form below) are all
// PASS and certified — its identities
// (O6-O8) are exact algebra checked pointwise; otherwise the weakest strength over the obligations (Searched
// when there are none).
const std::vector<std::string>& argument_certificates();

// A registered law's own argument (control/law.hpp, docs/controllers.md) is the study's: its certificates
// C.O5.lambda_min and C.OA.decrease in place of the paper's.
const std::vector<std::string>& own_argument_certificates();
bool own_argument(const campaign::Results& r);

// Groups about the study's own region rather than the paper's scope: the gating groups, the certificates
// and the trajectories against the certified set. Evidence of the others speaks of the paper's statements.
bool about_the_study(const campaign::EvidenceGroup& g);
// Evidence the gate judges: a gating group's, or a certificate that makes a gate case (required, or decided:
// certificate_cases).
bool judged_by_gate(const campaign::Results& r, const campaign::EvidenceGroup& g, const Evidence& e);
Strength argument_strength(const campaign::Results& r);
// The corrected argument (control/DERIVATION.md step 9: C.O9.force, (9′), (10′), the decrease composed from
// them, with λ_min(M) > 0) where the region has a disturbance or model error; argument_strength counts it too.
const std::vector<std::string>& corrected_argument_certificates();
// Certified by the corrected argument and not by the printed one.
bool argument_certified_corrected(const campaign::Results& r);

// A scenario run of the controller under test against the region's bounds.
struct TrajectoryInRegion {
  std::string scenario;
  bool ran = false;
  bool starts_inside = false;
  double entry_time = 0.0;  // from this sample on the run stays inside; NaN when it never does
  double max_abs_e = 0.0, max_abs_ed = 0.0, max_abs_qd = 0.0, max_abs_s = 0.0;  // over joints and the run
  std::vector<double> max_e_over_bound;  // per joint: max |e_i| / e_max_i along the run
};
// Inside means: q within [q_lo, q_hi], |e_i| <= e_max_i, |e_dot_i| <= ed_max_i, |q_dot_i| <= qd_max_i
// (q_dd_des is not in the series: its bound is the trajectory class's, stated in the region line).
std::vector<TrajectoryInRegion> trajectories_in_region(const campaign::Results& r);

}  // namespace afsmc::gate
