// afsmc enclose: a validated enclosure of one scenario's sampled-data run from t = 0 to its end
// (enclose/sampled_enclosure.hpp) and the certified verdicts of the Section 4 claims on it
// (enclose/run_claims.hpp). Exit 0 when the enclosure reaches the end, 1 when it stops early
// (INCONCLUSIVE: the sample and the reason are printed), 2 on bad input.

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign/claims.hpp"
#include "campaign/collect.hpp"
#include "campaign/gating_groups.hpp"
#include "campaign/study_systems.hpp"
#include "certify/reaching.hpp"
#include "cli/command.hpp"
#include "cli/common_options.hpp"
#include "cli/load_study.hpp"
#include "cli/parse_vector.hpp"
#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "common/file_io.hpp"
#include "common/progress.hpp"
#include "common/text.hpp"
#include "control/disturbance.hpp"
#include "enclose/run_claims.hpp"
#include "enclose/study_loop.hpp"
#include "study/load.hpp"

namespace afsmc::cli {
namespace {

struct EncloseOptions {
  std::string config, scenario, csv;
  std::optional<std::string> x0_box, parameter_box, disturbance;
  bool json = false, quiet = false, no_set = false;
};

// B from the study's trajectory certificates (R.invariant, R.sampled), and whether they cover the run.
enclose::SetToMeet certified_set(const study::Study& s, const enclose::LoopSpec& loop,
                                 const enclose::EnclosureOptions& o) {
  const certify::TrajectorySets sets =
      certify::certify_trajectory_sets(campaign::proof_system(s), s.certify, {}, campaign::trajectory_options(s));
  bool sampled = false;
  for (const Evidence& e : sets.evidence)
    if (e.id == "R.sampled") sampled = e.verdict == Verdict::Pass && e.strength == Strength::Certified;
  return enclose::set_to_meet(sets.set, sets.set_certified, sampled, s.region, loop, o);
}

void write_csv(const std::string& path, const enclose::EnclosureResult& r) {
  write_file_atomically(path, [&](std::ostream& os) {
    os << std::setprecision(17) << "t";
    const char* parts[] = {"q", "qd", "e", "s", "tau"};
    for (const char* p : parts)
      for (int i = 1; i <= 3; ++i) os << "," << p << i << "_lo," << p << i << "_hi," << p << i << "_width";
    os << "\n";
    for (const enclose::SampleEnclosure& s : r.samples) {
      os << s.t;
      const auto put = [&](const Interval& x) {
        os << "," << x.lower() << "," << x.upper() << "," << boost::numeric::width(x);
      };
      for (int i = 0; i < 6; ++i) put(s.x[i]);
      for (int i = 0; i < 3; ++i) put(s.e[i]);
      for (int i = 0; i < 3; ++i) put(s.s[i]);
      for (int i = 0; i < 3; ++i) put(s.tau[i]);
      os << "\n";
    }
  });
}

double end_width(const enclose::EnclosureResult& r) {
  double w = 0.0;
  for (int i = 0; i < 6; ++i) w = std::max(w, boost::numeric::width(r.samples.back().x[i]));
  return w;
}

int run_enclose(const EncloseOptions& o) {
  const study::Study s = load_study(o.config);
  const sim::Scenario& sc = study::find_scenario(s, o.scenario);
  const enclose::LoopSpec loop = enclose::loop_spec(s, sc);
  if (s.integrator.mode != sim::Mode::SampledData)
    throw InputError("integrator.mode", "afsmc enclose encloses the sampled-data loop; the study is continuous");
  enclose::EnclosureOptions eo;
  if (o.x0_box) eo.x0_radius = parse_real(*o.x0_box, "--x0-box", 0.0, 1.0);
  if (o.parameter_box) eo.parameter_deviation = parse_real(*o.parameter_box, "--parameter-box", 0.0, 0.99);
  const std::string dist = o.disturbance.value_or("signal");
  if (dist == "signal") {
    eo.force = enclose::EnclosureOptions::Force::Signal;
  } else if (dist == "bound") {
    eo.force = enclose::EnclosureOptions::Force::Bound;
    eo.disturbance_bound = control::disturbance_bound(sc.disturbance);
  } else if (dist != "none") {
    throw InputError("--disturbance", "must be \"signal\", \"bound\" or \"none\", got \"" + dist + "\"");
  }
  if (!o.csv.empty()) check_writable(o.csv);
  const std::string scope = enclose::enclosure_scope(loop, eo);

  ProgressReporter reporter(std::cerr, ProgressReporter::wanted(o.quiet));
  enclose::SetToMeet b;
  if (!o.no_set) {
    reporter.update("certified set B (R.invariant, R.sampled)", "", 0, 0);
    b = certified_set(s, loop, eo);
  } else {
    b.why_not = "not computed (--no-set)";
  }
  const std::string stage = "enclosure of \"" + sc.name + "\"";
  const enclose::EnclosureResult r = enclose::enclose_run(loop, eo, [&](long k, long n) {
    if (k % 100 == 0 || k == n)
      reporter.update(stage, "samples", static_cast<std::size_t>(k), static_cast<std::size_t>(n));
  });
  reporter.clear();

  const campaign::ClaimSettings cs = campaign::claim_settings(s);
  enclose::ClaimThresholds th;
  th.settling_limit = Vec3<double>::Constant(cs.settling_limit);
  th.overshoot_limit_pct = Vec3<double>::Constant(cs.overshoot_limit_pct);
  th.error_bound = cs.error_bound;
  th.peak_torque = campaign::tracking_requirement(s, sc).limits.peak_torque;
  const std::vector<Evidence> ev = enclose::judge_enclosed_run(
      r, loop, th, b, scope, campaign::scenario_paper_items(sc), campaign::scenario_equation(sc));
  if (!o.csv.empty()) write_csv(o.csv, r);

  if (o.json) {
    nlohmann::json j;
    j["study"] = s.name;
    j["scenario"] = sc.name;
    j["scope"] = scope;
    j["complete"] = r.complete;
    j["samples"] = r.samples.size();
    j["end_width"] = end_width(r);
    if (!r.complete) j["failure"] = r.failure;
    j["evidence"] = ev;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "afsmc enclose: study \"" << s.name << "\", scenario \"" << sc.name << "\"\n  scope: " << scope
              << "\n  " << (r.complete ? "enclosed to the end" : "STOPPED: " + r.failure) << ", " << r.samples.size()
              << " samples, largest state width at the last sample " << std::setprecision(3) << end_width(r) << "\n";
    for (const Evidence& e : ev) {
      std::cout << std::left << std::setw(13) << to_string(e.verdict) << std::setw(22) << e.id << std::setw(10)
                << to_string(e.strength) << e.worst_label << " = " << std::setprecision(6) << e.worst << "\n    "
                << e.claim << "\n";
      std::cout << "    ";
      for (const auto& [k, v] : e.figures) std::cout << k << " " << v << "  ";
      std::cout << "\n";
      for (const std::string& n : e.notes) std::cout << "    " << n << "\n";
    }
  }
  return r.complete ? kExitOk : kExitRejected;
}

}  // namespace

void add_enclose_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_command(
      app, action, "enclose", "Validated enclosure of a scenario's run and certified Section 4 verdicts", run_enclose);
  sub->add_option("--scenario", opts->scenario, "scenario name")->required();
  add_config_option(*sub, opts->config);
  sub->add_option("--x0-box", opts->x0_box, "radius of the initial box about q0 and q̇0 (default 0: the point)");
  sub->add_option("--parameter-box", opts->parameter_box,
                  "plant m1, m2, m3, Iz constant within ×(1 ± this) (default 0)");
  sub->add_option("--disturbance", opts->disturbance,
                  "\"signal\": the scenario's own f_ext(t) (default); \"bound\": any f_ext within its bound (an "
                  "unknown input); \"none\": f_ext = 0");
  sub->add_option("--csv", opts->csv, "write the per-sample enclosure (lower, upper, width of q, q̇, e, s, τ)");
  sub->add_flag("--no-set", opts->no_set, "do not compute the certified set B (enclose.meets_set INCONCLUSIVE)");
  add_json_flag(*sub, opts->json);
  add_quiet_flag(*sub, opts->quiet);
}

}  // namespace afsmc::cli
