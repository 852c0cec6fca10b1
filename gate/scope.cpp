#include "gate/scope.hpp"

#include "control/law_registry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "campaign/groups.hpp"
#include "common/text_format.hpp"
#include "gate/certificates_text.hpp"
#include "gate/gate_certificates.hpp"

namespace afsmc::gate {
namespace {

bool all_equal(const Vec3<double>& v) { return v[0] == v[1] && v[1] == v[2]; }
std::string bound(const Vec3<double>& v) { return all_equal(v) ? fmt_num(v[0]) : fmt_vec(std_vector(v)); }

}  // namespace

std::string region_line(const study::Study& s) {
  const auto& R = s.region;
  const Vec3<double> centre = 0.5 * (R.q_lo + R.q_hi), half = 0.5 * (R.q_hi - R.q_lo);
  std::string target;
  for (const auto& sc : s.scenarios)
    if (sc.trajectory.kind == control::TrajectoryKind::Constant &&
        (sc.trajectory.target - centre).cwiseAbs().maxCoeff() < 1e-9)
      target = " (the Section 4 target)";
  std::string t = "q = " + fmt_vec(std_vector(centre)) + " +- " + bound(half) + target +
                  ", |q_dot| <= " + bound(R.qd_max) + ", |e| <= " + bound(R.e_max) + ", |e_dot| <= " + bound(R.ed_max) +
                  ", |q_dd_des| <= " + bound(R.qdd_des_max) + ", ";
  t += R.fext_max.isZero() ? "no disturbance" : "|f_ext| <= " + bound(R.fext_max);
  const bool exact = R.parameter_deviation == 0.0 && s.controller.nominal_variant == s.plant.variant &&
                     s.controller.nominal == s.plant.params;
  t += exact ? ", exact model"
             : ", plant parameters x(1 +- " + fmt_num(R.parameter_deviation) + ") against the nominal model";
  if (R.outside_boundary_layer && s.controller.switching.kind != control::Switching::Sign)
    t += "; dV/dt < 0 asked outside the boundary layer |s_i| < phi_i";
  return t;
}

std::string strengths_text(const std::vector<Evidence>& ev) {
  std::map<int, std::pair<Strength, int>> counts;
  for (const auto& e : ev) {
    auto& c = counts[static_cast<int>(e.strength)];
    c.first = e.strength;
    ++c.second;
  }
  if (counts.size() == 1) return to_string(counts.begin()->second.first);
  std::string t;
  for (const auto& [k, c] : counts)
    t += (t.empty() ? "" : ", ") + std::string(to_string(c.first)) + " (" + std::to_string(c.second) + ")";
  return t.empty() ? "none" : t;
}

const std::vector<std::string>& argument_certificates() {
  static const std::vector<std::string> ids{"C.O5.lambda_min", "C.O9.bound", "C.O10.adequacy", "C.O10.decrease"};
  return ids;
}

bool about_the_study(const campaign::EvidenceGroup& g) {
  return g.gating || g.key == campaign::groups::kCertificates || g.key == campaign::groups::kEntryTimes;
}

bool judged_by_gate(const campaign::Results& r, const campaign::EvidenceGroup& g, const Evidence& e) {
  if (g.gating) return true;
  if (g.key != campaign::groups::kCertificates) return false;
  const std::vector<GateCase> cases = certificate_cases(r);
  return std::any_of(cases.begin(), cases.end(), [&](const GateCase& c) { return c.name == e.id; });
}

namespace {

bool all_certified(const campaign::Results& r, const std::vector<std::string>& ids) {
  const campaign::EvidenceGroup* c = r.group(campaign::groups::kCertificates);
  if (!c) return false;
  for (const std::string& id : ids) {
    const auto it = std::find_if(c->items.begin(), c->items.end(), [&](const Evidence& e) { return e.id == id; });
    if (!(it != c->items.end() && it->verdict == Verdict::Pass && it->strength == Strength::Certified)) return false;
  }
  return true;
}

}  // namespace

const std::vector<std::string>& corrected_argument_certificates() {
  static const std::vector<std::string> ids{"C.O5.lambda_min", "C.O9.force", "C.O9.bound.robust",
                                            "C.O10.adequacy.robust", "C.O10.decrease"};
  return ids;
}

bool argument_certified_corrected(const campaign::Results& r) {
  return !all_certified(r, argument_certificates()) && all_certified(r, corrected_argument_certificates());
}

const std::vector<std::string>& own_argument_certificates() {
  static const std::vector<std::string> ids{"C.O5.lambda_min", "C.OA.decrease"};
  return ids;
}

bool own_argument(const campaign::Results& r) { return control::is_registered(r.study.controller.kind); }

Strength argument_strength(const campaign::Results& r) {
  if (own_argument(r)) return all_certified(r, own_argument_certificates()) ? Strength::Certified : Strength::Searched;
  if (all_certified(r, argument_certificates()) || all_certified(r, corrected_argument_certificates()))
    return Strength::Certified;
  const campaign::EvidenceGroup* g = r.group(campaign::groups::kObligations);
  bool certified = g && !g->items.empty();
  if (g)
    for (const auto& e : g->items)
      if (e.strength != Strength::Certified && e.strength != Strength::Identity) certified = false;
  return certified ? Strength::Certified : Strength::Searched;
}

std::vector<TrajectoryInRegion> trajectories_in_region(const campaign::Results& r) {
  std::vector<TrajectoryInRegion> out;
  const auto& R = r.study.region;
  for (const auto& run : r.runs) {
    if (!run.under_test) continue;
    TrajectoryInRegion t;
    t.scenario = run.scenario;
    t.ran = !run.series.empty();
    t.max_e_over_bound.assign(3, 0.0);
    double last_outside = -1.0;
    bool any_outside = false, first = true;
    for (const auto& x : run.series) {
      const Vec3<double> ed = x.qd_des - x.qd;
      bool inside = true;
      for (int i = 0; i < 3; ++i) {
        inside &= x.q[i] >= R.q_lo[i] && x.q[i] <= R.q_hi[i] && std::abs(x.e[i]) <= R.e_max[i] &&
                  std::abs(ed[i]) <= R.ed_max[i] && std::abs(x.qd[i]) <= R.qd_max[i];
        t.max_e_over_bound[static_cast<std::size_t>(i)] =
            std::max(t.max_e_over_bound[static_cast<std::size_t>(i)],
                     R.e_max[i] > 0 ? std::abs(x.e[i]) / R.e_max[i] : std::numeric_limits<double>::infinity());
      }
      t.max_abs_e = std::max(t.max_abs_e, x.e.cwiseAbs().maxCoeff());
      t.max_abs_ed = std::max(t.max_abs_ed, ed.cwiseAbs().maxCoeff());
      t.max_abs_qd = std::max(t.max_abs_qd, x.qd.cwiseAbs().maxCoeff());
      t.max_abs_s = std::max(t.max_abs_s, x.s.cwiseAbs().maxCoeff());
      if (first) t.starts_inside = inside;
      first = false;
      if (!inside) {
        any_outside = true;
        last_outside = x.t;
      }
    }
    // The first sample after the last one outside; NaN when the run ends outside (or never ran).
    t.entry_time = std::numeric_limits<double>::quiet_NaN();
    if (t.ran) {
      if (!any_outside) {
        t.entry_time = run.series.front().t;
      } else {
        for (const auto& x : run.series)
          if (x.t > last_outside) {
            t.entry_time = x.t;
            break;
          }
      }
    }
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace afsmc::gate
