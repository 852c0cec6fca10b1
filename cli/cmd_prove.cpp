// afsmc prove: the proof obligations O5-O10 of the paper's stability argument (eqs. 5-10) for a study's
// plant, controller and region, with verdicts and numbers. Exit 0 if all PASS, 1 if any FAIL or
// INCONCLUSIVE, 2 on bad input.
#include <unistd.h>

#include <cstdio>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/parse_vector.hpp"
#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "proofs/prove.hpp"
#include "study/load.hpp"

namespace afsmc::cli {
namespace {

struct ProveOptions {
  std::string config;
  bool json = false;
  std::optional<std::string> starts;  // strings, parsed strictly (parse_vector.hpp): CLI11 clamps and takes ""
  std::optional<std::string> seed;    // for the default
};

void print_text(const study::Study& s, const std::vector<Evidence>& ev, Verdict v) {
  std::cout << "afsmc prove: study \"" << s.name << "\": plant " << model::to_string(s.plant.variant) << ", nominal "
            << model::to_string(s.controller.nominal_variant) << ", law " << control::to_string(s.controller.law)
            << ", switching " << control::to_string(s.controller.switching.kind) << "\n";
  for (const auto& e : ev) {
    std::cout << std::left << std::setw(13) << to_string(e.verdict) << std::setw(22) << e.id << e.equation << "  "
              << e.worst_label << " = " << std::setprecision(8) << e.worst << "\n";
    for (const auto& n : e.notes) std::cout << "    " << n << "\n";
  }
  std::cout << "verdict: " << to_string(v) << "\n";
}

int run_prove(const ProveOptions& o) {
  study::Study s = study::load_study_or_default(o.config);
  if (o.starts) s.proof.starts = static_cast<int>(parse_integer(*o.starts, "--starts", 1, std::numeric_limits<int>::max()));
  if (o.seed) s.proof.seed = parse_seed(*o.seed, "--seed");
  const bool tty = isatty(STDERR_FILENO) != 0;
  proofs::Progress progress;
  if (tty) progress = [](const std::string& what) { std::cerr << "\r\033[K" << what << std::flush; };
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  const std::vector<Evidence> ev = proofs::prove_all(plant, s.controller, s.region, s.proof, progress);
  if (tty) std::cerr << "\r\033[K" << std::flush;
  const Verdict v = overall(ev);
  if (o.json) {
    nlohmann::json j;
    j["verdict"] = to_string(v);
    j["study"] = s.name;
    j["seed"] = s.proof.seed;
    j["starts"] = s.proof.starts;
    j["obligations"] = nlohmann::json::array();
    for (const auto& e : ev) j["obligations"].push_back(e);
    std::cout << j.dump(2) << "\n";
  } else {
    print_text(s, ev, v);
  }
  return v == Verdict::Pass ? kExitOk : kExitRejected;
}

}  // namespace

void add_prove_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<ProveOptions>();
  auto* sub = app.add_subcommand("prove", "Check the proof obligations O5-O10 (eqs. 5-10) over the study's region");
  sub->add_option("--config", opts->config, "study TOML file (default: the built-in default = configs/default.toml)");
  sub->add_flag("--json", opts->json, "print the evidence as JSON (verdict, obligations)");
  sub->add_option("--starts", opts->starts, "Ipopt multi-starts per objective and sign orthant of s (default: proof.starts)");
  sub->add_option("--seed", opts->seed, "seed of the start design and the sampling (default: proof.seed)");
  sub->callback([opts, &action] { action = [opts] { return run_prove(*opts); }; });
}

}  // namespace afsmc::cli
