#include "campaign/entry_times.hpp"
#include "common/evidence_text.hpp"

#include <cmath>
#include <string>

#include "campaign/certificate_results.hpp"
#include "certify/entry_time.hpp"
#include "common/text_format.hpp"
#include "control/trajectory.hpp"

namespace afsmc::campaign {
namespace {

const Evidence* find(const EvidenceGroup& g, const std::string& id) {
  for (const auto& e : g.items)
    if (e.id == id) return &e;
  return nullptr;
}

// The set B of a certified R.invariant, from its figures.
certify::TrajectorySet certified_set(const Evidence& inv) {
  certify::TrajectorySet set;
  set.scale = figure_or_nan(&inv, "scale");
  for (int i = 0; i < 3; ++i) {
    const std::string j = ".joint" + std::to_string(i + 1);
    set.epsilon[i] = figure_or_nan(&inv, "epsilon" + j);
    set.sigma[i] = figure_or_nan(&inv, "sigma" + j);
  }
  return set;
}

// The first bound of the box B's certificates cover that a sample breaks (a NaN breaks every bound).
struct BrokenBound {
  const char* what = nullptr;  // nullptr: none broken
  int joint = 0;
  double value = 0.0, bound = 0.0;
};

BrokenBound broken_bound(const sim::Sample& x, const proofs::Region& reg, const control::Reference<double>& ref) {
  for (int i = 0; i < 3; ++i) {
    if (!(std::abs(x.f_ext[i]) <= reg.fext_max[i])) return {"f_ext", i, x.f_ext[i], reg.fext_max[i]};
    if (!(std::abs(ref.qdd[i]) <= reg.qdd_des_max[i])) return {"q_dd_des", i, ref.qdd[i], reg.qdd_des_max[i]};
    if (!(std::abs(x.qd[i]) <= reg.qd_max[i])) return {"q_dot", i, x.qd[i], reg.qd_max[i]};
    if (!(x.q[i] >= reg.q_lo[i] && x.q[i] <= reg.q_hi[i])) return {"q", i, x.q[i], 0.0};
  }
  return {};
}

std::string broken_bound_text(const BrokenBound& b) {
  if (!b.what) return "no bound broken";
  const std::string j = " on joint " + std::to_string(b.joint + 1);
  if (std::string(b.what) == "q") return "q" + j + " outside the region";
  return std::string(b.what) + " = " + fmt_num(b.value) + j + " beyond the region's bound " + fmt_num(b.bound);
}

}  // namespace

std::vector<Evidence> entry_time_evidence(const Results& r, const EvidenceGroup& certificates) {
  std::vector<Evidence> out;
  const Evidence* inv = find(certificates, "R.invariant");
  const bool certified = inv && is_certified_pass(*inv);
  const certify::TrajectorySet set = certified ? certified_set(*inv) : certify::TrajectorySet{};
  const Evidence* sampled = find(certificates, "R.sampled");
  const bool held = sampled && is_certified_pass(*sampled);
  const proofs::Region& reg = r.study.region;
  for (const auto& sc : r.study.scenarios) {
    const ScenarioRun* run = r.run(sc.name, r.controller);
    Evidence e =
        make_evidence("entry." + sc.name, "R.invariant, R.reaching", {},
                      "the run stays, from some time on, in the certified set B and the box its certificate covers");
    e.strength = Strength::Simulated;
    e.region = "scenario " + sc.name + " (" + r.controller + ")";
    e.worst_label = "entry time [s]";
    e.tolerance = std::nan("");
    if (!certified || !run || !run->ok || !set.sigma.allFinite() || !set.epsilon.allFinite()) {
      e.verdict = Verdict::Inconclusive;
      e.worst = std::nan("");
      e.notes.push_back(!certified ? "R.invariant is not certified: there is no set to meet"
                                   : "the run did not end ok: nothing is known about it");
      out.push_back(std::move(e));
      continue;
    }
    // Inside: (e, s) in B, q, q̇, f_ext within the region, q̈_d (from the scenario's trajectory) within it.
    auto inside = [&](const sim::Sample& x) {
      return set.contains(x.e, x.s) && !broken_bound(x, reg, control::desired(sc.trajectory, x.t)).what;
    };
    const double t = certify::entry_time(run->series, inside);
    e.samples = run->series.size();
    e.worst = t;
    e.figures["entry_time"] = t;
    e.figures["scale"] = set.scale;
    if (std::isnan(t)) {
      e.verdict = Verdict::Inconclusive;
      // What keeps its last sample out: B itself, or a condition of the box B's certificates cover.
      const sim::Sample& last = run->series.back();
      const control::Reference<double> ref = control::desired(sc.trajectory, last.t);
      const std::string why = set.contains(last.e, last.s)
                                  ? "(e, s) inside B, but " + broken_bound_text(broken_bound(last, reg, ref)) +
                                        ": B's certificates do not cover it there"
                                  : "(e, s) outside B";
      e.notes.push_back("the run does not end inside B and the box its certificates cover (at its last sample: " + why +
                        "): convergence is simulated only, never certified");
    } else {
      e.verdict = Verdict::Pass;
      e.notes.push_back("from t = " + fmt_num(t, 4) + " s on, convergence to the boundary layer is certified (" +
                        (held ? "R.invariant, R.settling; the torque hold by R.sampled"
                              : "R.invariant, R.settling, for the continuous-time loop; the torque hold is not "
                                "covered: R.sampled is not certified") +
                        "); before that, simulated only");
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace afsmc::campaign
