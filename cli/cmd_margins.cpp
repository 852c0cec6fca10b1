// afsmc margins: the certified margins of the stability chain (certify/margins.hpp): the largest disturbance
// scale and plant deviation at the study's K, and the least gain scale at the scenarios' disturbance bound,
// each a bracket [certified, not closed] of evaluated values. Exit 0 when every margin asked holds at the
// study's own value, 1 when one does not (INCONCLUSIVE), 2 on bad input.

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign/study_systems.hpp"
#include "certify/margins.hpp"
#include "cli/command.hpp"
#include "cli/common_options.hpp"
#include "cli/load_study.hpp"
#include "cli/parse_vector.hpp"
#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "common/progress.hpp"
#include "study/load.hpp"

namespace afsmc::cli {
namespace {

struct MarginsOptions {
  std::string config;
  bool json = false;
  bool quiet = false;
  std::optional<std::string> expansions, bisections;
  std::vector<std::string> only;
};

// The scenarios' disturbance bound: per joint the largest amplitude of a scenario that has a disturbance.
Vec3<double> scenarios_bound(const study::Study& s) {
  Vec3<double> d = Vec3<double>::Zero();
  for (const sim::Scenario& sc : s.scenarios)
    if (sc.disturbance.kind != control::DisturbanceKind::None) d = d.cwiseMax(sc.disturbance.amplitude.cwiseAbs());
  return d;
}

void print_margins(const study::Study& s, const std::vector<Evidence>& ev) {
  std::cout << "afsmc margins: study \"" << s.name << "\"\n";
  for (const Evidence& e : ev) {
    std::cout << std::left << std::setw(13) << to_string(e.verdict) << std::setw(21) << e.id << std::setw(11)
              << to_string(e.strength) << "certified " << std::setprecision(6) << e.figures.at("certified")
              << ", not closed " << e.figures.at("open") << "\n    claim: " << e.claim << "\n    region: " << e.region
              << "\n";
    for (const auto& n : e.notes) std::cout << "    " << n << "\n";
    std::cout << "    per certificate, from the same evaluations (certified, not closed):";
    for (const std::string& id : certify::margin_chain_ids())
      std::cout << " " << id << " [" << e.figures.at("certified." + id) << ", " << e.figures.at("open." + id) << "]";
    std::cout << "\n";
  }
}

int run_margins(const MarginsOptions& o) {
  const study::Study s = load_study(o.config);
  certify::MarginOptions m;
  if (o.expansions) m.expansions = static_cast<int>(parse_integer(*o.expansions, "--expansions", 0, 10));
  if (o.bisections) m.bisections = static_cast<int>(parse_integer(*o.bisections, "--bisections", 0, 20));
  for (const std::string& id : o.only)
    if (std::find(certify::margin_ids().begin(), certify::margin_ids().end(), id) == certify::margin_ids().end())
      throw InputError("--only", "unknown margin \"" + id + "\" (M.disturbance_scale, M.deviation, M.gain_scale)");
  m.only = o.only;
  m.disturbance_bound = scenarios_bound(s);
  if (m.disturbance_bound.maxCoeff() == 0.0)
    throw InputError("scenarios", "no scenario has a disturbance: there is no bound to scale (M.disturbance_scale)");
  ProgressReporter reporter(std::cerr, ProgressReporter::wanted(o.quiet));
  const std::vector<Evidence> ev = certify::certified_margins(
      campaign::proof_system(s), s.certify, campaign::trajectory_options(s), m, reporter.stage_callback());
  reporter.clear();
  if (o.json) {
    nlohmann::json j;
    j["study"] = s.name;
    j["margins"] = ev;
    std::cout << j.dump(2) << "\n";
  } else {
    print_margins(s, ev);
  }
  for (const Evidence& e : ev)
    if (e.verdict != Verdict::Pass) return kExitRejected;
  return kExitOk;
}

}  // namespace

void add_margins_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_study_command(
      app, action, "margins",
      "Certified margins: the largest disturbance scale and plant deviation, the least gain scale", run_margins);
  sub->add_option("--only", opts->only, "margin ids (M.disturbance_scale, M.deviation, M.gain_scale; default all)");
  sub->add_option("--expansions", opts->expansions, "factor-2 moves from the study's value per margin (default 3)");
  sub->add_option("--bisections", opts->bisections, "bisections once both ends are found (default 3)");
  add_json_flag(*sub, opts->json);
  add_quiet_flag(*sub, opts->quiet);
}

}  // namespace afsmc::cli
