#pragma once
// The options several subcommands share, each registered under one name with one help text, and the
// parsing they share; and the skeleton of a subcommand (its options object and the action that runs it).
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "cli/command.hpp"

namespace afsmc::cli {

// --config FILE: the study (empty: the built-in default).
void add_config_option(CLI::App& sub, std::string& config);

// A subcommand whose options live in a shared `Options`; when it is selected, `action` runs `run` on them.
template <class Options>
std::pair<CLI::App*, std::shared_ptr<Options>> add_command(CLI::App& app, Action& action, const std::string& name,
                                                           const std::string& description, int (*run)(const Options&)) {
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(name, description);
  sub->callback([opts, run, &action] { action = [opts, run] { return run(*opts); }; });
  return {sub, opts};
}
// A subcommand that reads a study: add_command, with --config FILE (add_config_option) on `Options::config`.
template <class Options>
std::pair<CLI::App*, std::shared_ptr<Options>> add_study_command(CLI::App& app, Action& action, const std::string& name,
                                                                 const std::string& description,
                                                                 int (*run)(const Options&)) {
  auto command = add_command(app, action, name, description, run);
  add_config_option(*command.first, command.second->config);
  return command;
}
// The study's source as campaigns and reports record it: the file, or "built-in default".
std::string config_source(const std::string& config);

// --quiet: no progress line on stderr (which is shown only on a terminal).
void add_quiet_flag(CLI::App& sub, bool& quiet);

// --json: "print <what> as JSON".
void add_json_flag(CLI::App& sub, bool& json, const std::string& what = "the evidence");

// --threads N: "<what> (default 0: one per core)", parsed by parse_threads.
void add_threads_option(CLI::App& sub, std::optional<std::string>& threads,
                        const std::string& what = "threads of the proof-log re-check (results do not depend on it)");
// --threads in 0..1024 (0: one per core), 0 when not given.
int parse_threads(const std::optional<std::string>& threads);
// The threads of a proof-log re-check: `threads`, or one per core for 0.
int recheck_threads(int threads);

// --seed N: "seed of <what>", parsed by seed_or.
void add_seed_option(CLI::App& sub, std::optional<std::string>& seed, const std::string& what);
// --seed (0 .. 2^63-1, parse_seed), or `fallback` when not given.
std::uint64_t seed_or(const std::optional<std::string>& seed, std::uint64_t fallback);

// An output directory and its subdirectories `subdirs`, created (IoError when they cannot be).
void create_output_directory(const std::string& dir, std::initializer_list<const char*> subdirs = {});
// --out DIR: "directory to write <what> (created)".
void add_output_directory_option(CLI::App& sub, std::string& out, const std::string& what);
// DIR/<file>, with DIR and `subdirs` created and the file checked writable before the long run; "" without DIR.
std::string prepare_output_file(const std::string& dir, const std::string& file,
                                std::initializer_list<const char*> subdirs = {});

// --certificates DIR: "write one proof log per certificate to DIR (...)<then>".
void add_certificates_option(CLI::App& sub, std::optional<std::string>& certificates, const std::string& then);
// InputError unless certify.pieces = 1: proof logs record runs of one piece.
void check_logged_pieces(int certify_pieces);

// The options of a sharded campaign: --shard K/N, --out PART (unless `out` is null: the command registers its
// own), --from MERGED and, when `next` is not null, --continue MERGED.
struct CampaignOptionTargets {
  std::string* shard;
  std::string* out;
  std::string* from;
  std::string* next;
};
struct CampaignOptionHelp {
  std::string command;  // "prove"
  std::string of;       // what shard K of N is of: "the proof campaign (...)"
  std::string does;     // what `<command> --from` does with the merge: "print and judge"
};
void add_campaign_options(CLI::App& sub, const CampaignOptionTargets& to, const CampaignOptionHelp& help);

}  // namespace afsmc::cli
