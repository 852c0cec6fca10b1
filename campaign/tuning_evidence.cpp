#include "campaign/tuning_evidence.hpp"

#include <cmath>
#include <limits>

#include "campaign/claims.hpp"
#include "campaign/groups.hpp"
#include "common/special_values.hpp"
#include "common/text_format.hpp"

namespace afsmc::campaign {
namespace {

std::string requirement_text(const tuning::TuneResult& t) {
  return "every joint settles into its 2 % band within " + fmt_num(t.requirements.settling_limit) +
         " s on every scenario, no overshoot beyond " + fmt_num(t.requirements.overshoot_limit_pct) +
         " % of the step on the constant target, |tau_i| <= " + fmt_vec3(t.limit) + " (actuator limit)";
}

Evidence controller_evidence(const tuning::TuneResult& t, const tuning::ControllerTuning& c,
                             const std::string& budget) {
  const tuning::SearchResult& s = c.search;
  const std::string name = control::to_string(c.kind);
  Evidence e = make_evidence(
      "tuning." + name, "Section 4, Figures 3-6", {},
      "some tuning of " + name + " in the searched space meets Section 4's claims: " + requirement_text(t));
  e.strength = Strength::Simulated;
  e.seed = s.seed;
  e.samples = s.evaluations.size();
  e.region = "searched space: " + space_text(s.space) + "; " + std::to_string(s.evaluations.size()) + " evaluations (" +
             budget + ", seed " + std::to_string(s.seed) + ")";
  e.worst_label = "fastest worst-joint settling time found over the searched space [s] (inf: no joint set settled)";
  e.tolerance = t.requirements.settling_limit;
  double fastest = kInf;
  for (const auto& ev : s.evaluations)
    if (ev.outcome != tuning::Outcome::Unknown && std::isfinite(ev.max_settling()))
      fastest = std::min(fastest, ev.max_settling());
  e.worst = fastest;
  e.figures["evaluations"] = static_cast<double>(s.evaluations.size());
  e.figures["feasible"] = s.feasible;
  e.figures["infeasible"] = s.infeasible;
  e.figures["unknown"] = s.unknown;
  e.figures["verifications"] = s.verifications;
  e.figures["verification_failures"] = s.verification_failures;
  e.solver_status.push_back("screened with RK4 at one step per sample; the best verified with the study's integrator");
  if (s.best_verified) {
    const tuning::Evaluation& b = *s.best_verified;
    e.verdict = Verdict::Pass;
    for (int i = 0; i < 3; ++i) {
      e.figures["best_peak_torque_joint" + std::to_string(i + 1)] = b.peak_torque[i];
      e.figures["best_settling_joint" + std::to_string(i + 1)] = b.settling[i];
    }
    e.figures["best_peak_ratio"] = b.peak_ratio;
    e.figures["best_overshoot_pct"] = b.overshoot_pct;
    for (std::size_t k = 0; k < s.space.dims.size(); ++k) e.counterexample[s.space.dims[k].name] = {b.values[k]};
    e.notes.push_back("holds for tuning " + tuning_text(s.space, b.values) + " with peak torque " +
                      fmt_vec3(b.peak_torque) + " (" + fmt_num(100 * b.peak_ratio, 3) + " % of the limit), settling " +
                      fmt_vec3(b.settling) + " s (simulated, verified with the study's integrator)");
  } else {
    const bool none_ran = s.feasible + s.infeasible == 0;
    e.verdict = none_ran || s.feasible > 0 ? Verdict::Inconclusive : Verdict::Fail;
    if (s.feasible > 0)
      e.notes.push_back(std::to_string(s.feasible) +
                        " screening evaluations met the claims, but the study's integrator "
                        "confirmed none of the " +
                        std::to_string(s.verifications) + " re-run");
    else if (none_ran) e.notes.push_back("no evaluation ran to its end: nothing is known (integrator errors, NaN)");
    else
      e.notes.push_back("not met by any tuning in the searched space under actuator limit " + fmt_vec3(t.limit) + " (" +
                        std::to_string(s.evaluations.size()) +
                        " evaluations; a statement about this search, not a proof "
                        "of impossibility)");
    if (s.closest) {
      const tuning::Evaluation& c0 = s.evaluations[static_cast<std::size_t>(*s.closest)];
      e.notes.push_back("closest: " + tuning_text(s.space, c0.values) + ": " + c0.reason);
    }
  }
  // A fact independent of the search: resting at the target needs the holding torque.
  for (const auto& h : t.holding)
    for (int i = 0; i < 3; ++i)
      if (h.torque[i] > t.limit[i]) {
        e.verdict = Verdict::Fail;
        e.strength = Strength::Fact;
        e.notes.push_back("fact: resting at the target of scenario " + h.scenario + " needs |tau_" +
                          std::to_string(i + 1) + "| = " + fmt_num(h.torque[i]) +
                          " (gravity load) > the actuator limit " + fmt_num(t.limit[i]) +
                          ": no tuning can settle joint " + std::to_string(i + 1));
      }
  if (s.unknown > 0)
    e.notes.push_back(std::to_string(s.unknown) +
                      " evaluations ended in an integrator error, a NaN or an exception: "
                      "counted as not feasible (unknown)");
  return e;
}

Evidence sensitivity_evidence(const tuning::Sensitivity& sens) {
  Evidence e =
      make_evidence("tuning.sensitivity", "Section 4", {},
                    "one-at-a-time sweeps of settling, overshoot, IAE and peak torque around the study's tuning "
                    "ran to their end");
  e.strength = Strength::Simulated;
  e.samples = static_cast<std::size_t>(sens.evaluations);
  e.region =
      "each of " + std::to_string(sens.sweeps.size()) + " parameters over its range, the others at the study's values";
  e.worst_label = "sweep points whose runs did not end ok";
  int failed = 0, unknown = 0;
  for (const auto& sw : sens.sweeps)
    for (const auto& p : sw.points) {
      failed += p.outcome == tuning::Outcome::Unknown || !std::isfinite(p.cost);
      unknown += p.outcome == tuning::Outcome::Unknown;
    }
  e.worst = failed;
  e.tolerance = 0;
  e.figures["unknown"] = unknown;
  // A sweep point that diverges is a finding about that setting, shown in the table; only unknown runs leave the
  // sweep incomplete.
  e.verdict = unknown > 0 ? Verdict::Inconclusive : Verdict::Pass;
  return e;
}

}  // namespace

std::string tuning_text(const tuning::ParameterSpace& space, const std::vector<double>& values) {
  std::string s;
  for (std::size_t k = 0; k < space.dims.size(); ++k)
    s.append(k ? ", " : "").append(space.dims[k].name).append(" = ").append(fmt_num(values.at(k)));
  return s.empty() ? "(the study's own; nothing varied)" : s;
}

std::string space_text(const tuning::ParameterSpace& space) {
  std::string s;
  for (const auto& d : space.dims)
    s.append(s.empty() ? "" : ", ")
        .append(d.name)
        .append(" in [")
        .append(fmt_num(d.min))
        .append(", ")
        .append(fmt_num(d.max))
        .append("]");
  return s.empty() ? "nothing varied" : s + " (log scale)";
}

tuning::Requirements tuning_requirements(const study::Study& s) {
  const ClaimSettings c = claim_settings(s);
  return {c.settling_limit, c.overshoot_limit_pct};
}

EvidenceGroup tuning_group(const tuning::TuneResult& t, const std::string& budget) {
  EvidenceGroup g{groups::kTuning, "Tuning search over the unstated parameters", false, {}};
  for (const auto& c : t.controllers) g.items.push_back(controller_evidence(t, c, budget));
  if (t.sensitivity) g.items.push_back(sensitivity_evidence(*t.sensitivity));
  return g;
}

}  // namespace afsmc::campaign
