#include "cli/common_options.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>
#include <thread>

#include "cli/parse_vector.hpp"
#include "common/errors.hpp"
#include "common/file_io.hpp"

namespace afsmc::cli {

void add_config_option(CLI::App& sub, std::string& config) {
  sub.add_option("--config", config, "study TOML file (default: the built-in default = configs/default.toml)");
}

std::string config_source(const std::string& config) { return config.empty() ? "built-in default" : config; }

void add_quiet_flag(CLI::App& sub, bool& quiet) {
  sub.add_flag("--quiet", quiet, "no progress line on stderr (shown only on a terminal anyway)");
}

void add_json_flag(CLI::App& sub, bool& json, const std::string& what) {
  sub.add_flag("--json", json, "print " + what + " as JSON");
}

void add_threads_option(CLI::App& sub, std::optional<std::string>& threads, const std::string& what) {
  sub.add_option("--threads", threads, what + " (default 0: one per core)");
}

int parse_threads(const std::optional<std::string>& threads) {
  return threads ? static_cast<int>(parse_integer(*threads, "--threads", 0, 1024)) : 0;
}

int recheck_threads(int threads) {
  return threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

void add_seed_option(CLI::App& sub, std::optional<std::string>& seed, const std::string& what) {
  sub.add_option("--seed", seed, "seed of " + what);
}

std::uint64_t seed_or(const std::optional<std::string>& seed, std::uint64_t fallback) {
  return seed ? parse_seed(*seed, "--seed") : fallback;
}

void create_output_directory(const std::string& dir, std::initializer_list<const char*> subdirs) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  for (const char* sub : subdirs)
    if (!ec) std::filesystem::create_directories(std::filesystem::path(dir) / sub, ec);
  if (ec) throw IoError("cannot create directory '" + dir + "': " + ec.message());
}

void add_output_directory_option(CLI::App& sub, std::string& out, const std::string& what) {
  sub.add_option("--out", out, "directory to write " + what + " (created)");
}

std::string prepare_output_file(const std::string& dir, const std::string& file,
                                std::initializer_list<const char*> subdirs) {
  if (dir.empty()) return "";
  create_output_directory(dir, subdirs);
  const std::string path = (std::filesystem::path(dir) / file).string();
  check_writable(path);
  return path;
}

void add_certificates_option(CLI::App& sub, std::optional<std::string>& certificates, const std::string& then) {
  sub.add_option("--certificates", certificates,
                 "write one proof log per certificate to DIR (DIR/<id>.json: every leaf of every branch-and-bound "
                 "run; check/README.md)" +
                     then);
}

void check_logged_pieces(int certify_pieces) {
  if (certify_pieces != 1)
    throw InputError("certify.pieces", "proof logs (--certificates) record runs of one piece: set pieces = 1");
}

void add_campaign_options(CLI::App& sub, const CampaignOptionTargets& to, const CampaignOptionHelp& help) {
  sub.add_option("--shard", *to.shard,
                 "K/N: compute shard K of N of " + help.of +
                     " and write its part (JSON) to --out; `afsmc merge` joins the N parts, for `afsmc " +
                     help.command + " --from` to " + help.does);
  if (to.out) sub.add_option("--out", *to.out, "with --shard: the part file to write");
  sub.add_option("--from", *to.from, "a merged campaign (afsmc merge) to " + help.does + " instead of computing");
  if (to.next)
    sub.add_option("--continue", *to.next,
                   "an unfinished merge (afsmc merge exited 5): compute shard --shard K/N of its next round to --out");
}

}  // namespace afsmc::cli
