// afsmc sensitivity: the seeded fault campaign of the gate (sensitivity/campaign.hpp). Parses, runs the
// campaign, prints one line per fault and writes DIR/sensitivity.md. Exit 0 when the gate rejected every
// breaking fault and accepted the unmodified study, 1 otherwise, 2 bad input, 4 an unwritable output.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "campaign/provenance.hpp"
#include "cli/command.hpp"
#include "cli/common_options.hpp"
#include "cli/load_study.hpp"
#include "cli/parse_vector.hpp"
#include "common/errors.hpp"
#include "common/file_io.hpp"
#include "common/text_format.hpp"
#include "reports/sensitivity_text.hpp"
#include "sensitivity/campaign.hpp"
#include "study/load.hpp"

namespace afsmc::cli {
namespace {

struct SensitivityCliOptions {
  std::string config, out;
  std::optional<std::string> seed;
  std::string only;  // "ID,ID,..."
  std::optional<std::string> jobs;
};

std::vector<std::string> split_ids(const std::string& text) {
  std::vector<std::string> ids;
  if (text.empty()) return ids;
  std::size_t at = 0;
  while (true) {
    const std::size_t comma = text.find(',', at);
    ids.push_back(text.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    if (ids.back().empty()) throw InputError("--only", "empty fault id (expected ID,ID,...)");
    if (comma == std::string::npos) return ids;
    at = comma + 1;
  }
}

std::string line_of(const Evidence& e) {
  const auto fig = [&](const char* k) { return e.figures.count(k) ? e.figures.at(k) : 0.0; };
  if (e.id == "sensitivity.kill_rate") return std::string(to_string(e.verdict)) + "  " + e.id + ": " + e.notes.front();
  std::string by;
  for (const auto& n : e.notes)
    if (n.rfind("rejected by: ", 0) == 0) by = n.substr(13);
  return std::string(to_string(e.verdict)) + "  " + e.id + ": " + (fig("rejected") > 0 ? "rejected by " : "") + by;
}

int run_sensitivity(const SensitivityCliOptions& o) {
  const study::Study s = load_study(o.config);
  sensitivity::CampaignOptions co;
  co.seed = seed_or(o.seed, co.seed);
  co.only = split_ids(o.only);
  co.progress = &std::cerr;
  co.workers = o.jobs ? static_cast<int>(parse_integer(*o.jobs, "--jobs", 0, 1024)) : 0;
  sensitivity::campaign_faults(s, co);  // an unknown --only id is exit 2 before the directory is created
  const std::string md_path = prepare_output_file(o.out, "sensitivity.md");
  const sensitivity::Campaign c = sensitivity::run_campaign(s, co);
  double total = 0;
  for (const auto& [id, sec] : c.seconds) total += sec;
  if (!md_path.empty()) {
    const std::string command = "afsmc sensitivity" + (o.config.empty() ? std::string() : " --config " + o.config) +
                                " --seed " + std::to_string(co.seed) + (o.only.empty() ? "" : " --only " + o.only);
    write_files_atomically(
        {{md_path, reports::sensitivity_markdown(c.group, s.name, afsmc::fnv1a64_hex(study::to_toml(s)), command)}});
  }
  for (const Evidence& e : c.group.items) std::cout << line_of(e) << "\n";
  const Evidence& rate = c.group.items.back();
  std::cerr << "afsmc: sensitivity campaign " << afsmc::fmt_num(c.wall_seconds, 3)
            << " s (the faults' own times add up to " << afsmc::fmt_num(total, 3)
            << " s)\n";  // timings apart from stdout
  std::cout << "afsmc sensitivity: " << to_string(rate.verdict) << (md_path.empty() ? "" : "; written to " + md_path)
            << "\n";
  return rate.verdict == Verdict::Pass ? kExitOk : 1;
}

}  // namespace

void add_sensitivity_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_study_command(
      app, action, "sensitivity",
      "Seeded controller faults through the gate (quick, no baseline): exit 0 when every fault that breaks tracking "
      "or the stability argument is rejected and the unmodified study accepted, 1 otherwise",
      run_sensitivity);
  add_output_directory_option(*sub, opts->out, "sensitivity.md");
  add_seed_option(*sub, opts->seed, "the seeded faults (default 1)");
  sub->add_option("--only", opts->only, "run only these faults, as ID,ID,... (e.g. none,K.issue17)");
  sub->add_option("--jobs", opts->jobs,
                  "faults run side by side in worker processes (default 0: one per core; 1: one after another); "
                  "the results do not depend on it");
}

}  // namespace afsmc::cli
