// afsmc tune: the search over the parameters the paper leaves unstated (tuning/tune.hpp). Prints one line per
// controller; with --out writes tuning.md, the ready TOML of each best tuning, figures and CSV data. Exit 0 when
// some AFSMC tuning meets Section 4's claims in the searched space, 1 when none was found (or nothing is known),
// 2 bad input, 4 an unwritable output.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "campaign/claims.hpp"
#include "campaign/provenance.hpp"
#include "campaign/tuning_evidence.hpp"
#include "cli/command.hpp"
#include "cli/common_options.hpp"
#include "cli/load_study.hpp"
#include "cli/parse_vector.hpp"
#include "common/errors.hpp"
#include "common/file_io.hpp"
#include "common/text_format.hpp"
#include "reports/markdown_blocks.hpp"
#include "reports/svg_plot.hpp"
#include "reports/tuning_text.hpp"
#include "study/load.hpp"
#include "tuning/tune.hpp"

namespace afsmc::cli {
namespace {

struct TuneCliOptions {
  std::string config, out;
  std::optional<std::string> budget, seed, threads;
  bool no_baselines = false, no_sensitivity = false;
};

int run_tune(const TuneCliOptions& o) {
  study::Study s = load_study(o.config);
  tuning::TuneOptions to;
  std::string budget_text = "tuning.evaluations = " + std::to_string(s.tuning.evaluations);
  if (o.budget) {
    to.budget = static_cast<int>(parse_integer(*o.budget, "--budget", 1, 100000));
    budget_text = "--budget " + std::to_string(*to.budget);
  }
  s.tuning.seed = seed_or(o.seed, s.tuning.seed);
  to.threads = parse_threads(o.threads);
  to.baselines = !o.no_baselines;
  to.sensitivity = !o.no_sensitivity;
  const std::string& dir = o.out;
  const std::string md_path = prepare_output_file(dir, "tuning.md", {"figures", "data"});
  const auto start = std::chrono::steady_clock::now();
  const tuning::TuneResult t = tuning::tune(s, campaign::tuning_requirements(s), to);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const campaign::EvidenceGroup g = campaign::tuning_group(t, budget_text);

  if (!dir.empty()) {
    namespace fs = std::filesystem;
    std::vector<std::pair<std::string, std::string>> files;
    std::vector<std::string> tomls;
    for (const auto& c : t.controllers)
      if (const auto tuned = tuning::tuned_study(s, c)) {
        const std::string name = std::string("best-") + control::to_string(c.kind) + ".toml";
        tomls.push_back(name);
        files.push_back({(fs::path(dir) / name).string(), study::to_toml(*tuned)});
      }
    std::string command = "afsmc tune";
    if (!o.config.empty()) command += " --config " + o.config;
    if (o.budget) command += " --budget " + std::to_string(*to.budget);
    command += " --seed " + std::to_string(s.tuning.seed);
    if (o.no_baselines) command += " --no-baselines";
    if (o.no_sensitivity) command += " --no-sensitivity";
    files.push_back(
        {md_path, reports::tuning_markdown(t, g, s.name, afsmc::fnv1a64_hex(study::to_toml(s)), command, tomls)});
    for (const auto& f : reports::tuning_figures(t))
      files.push_back({(fs::path(dir) / f.file).string(), reports::render_svg(f.figure)});
    files.push_back({(fs::path(dir) / "data/tuning-evaluations.csv").string(), reports::tuning_evaluations_csv(t)});
    files.push_back({(fs::path(dir) / "data/tuning-sensitivity.csv").string(), reports::tuning_sensitivity_csv(t)});
    write_files_atomically(files);
  }
  for (const Evidence& e : g.items) {
    std::cout << to_string(e.verdict) << "  " << e.id << ": " << e.samples << " evaluations";
    for (const auto& n : e.notes) std::cout << "\n      " << n;
    std::cout << "\n";
  }
  std::cerr << "afsmc: tune " << afsmc::fmt_num(seconds, 3) << " s, " << t.evaluations() << " evaluations\n";
  const Evidence& afsmc = g.items.front();
  std::cout << "afsmc tune: " << to_string(afsmc.verdict) << (dir.empty() ? "" : "; written to " + dir) << std::endl;
  return afsmc.verdict == Verdict::Pass ? kExitOk : kExitRejected;
}

}  // namespace

void add_tune_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_study_command(
      app, action, "tune",
      "Search the parameters the paper leaves unstated ([tuning]) for a tuning meeting Section 4's claims under an "
      "actuator limit: exit 0 when the AFSMC has one in the searched space, 1 otherwise",
      run_tune);
  sub->add_option("--budget", opts->budget, "evaluations per controller (replaces tuning.evaluations)");
  add_seed_option(*sub, opts->seed, "the search (replaces tuning.seed)");
  add_threads_option(*sub, opts->threads, "worker threads (results do not depend on it)");
  add_output_directory_option(*sub, opts->out, "tuning.md, best-*.toml, figures/ and data/");
  sub->add_flag("--no-baselines", opts->no_baselines, "search the AFSMC only (not the SMC and CTC baselines)");
  sub->add_flag("--no-sensitivity", opts->no_sensitivity, "skip the one-at-a-time sensitivity sweeps");
}

}  // namespace afsmc::cli
