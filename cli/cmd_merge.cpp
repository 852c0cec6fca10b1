// afsmc merge: joins the parts of a sharded campaign (report, gate, prove, check or simulate --monte-carlo with
// --shard K/N) into the complete campaign, byte for byte what --shard 1/1 writes; refuses parts of different
// campaigns or a missing or duplicated shard (exit 2, naming what differs). Exit 5 when the shards share the
// proof chain and the trajectory sets and they need another round (`--continue`).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "campaign/campaign_part.hpp"
#include "cli/command.hpp"
#include "cli/common_options.hpp"
#include "common/errors.hpp"
#include "common/file_io.hpp"

namespace afsmc::cli {
namespace {

struct MergeOptions {
  std::vector<std::string> parts;
  std::string out;
};

// Whether `a` and `b` name one file: the same inode, or the same path once normalised (a file not there yet).
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec, ea, eb;
  if (std::filesystem::equivalent(a, b, ec)) return true;
  const auto ca = std::filesystem::weakly_canonical(a, ea), cb = std::filesystem::weakly_canonical(b, eb);
  return !ea && !eb && ca == cb;
}

int run_merge(const MergeOptions& o) {
  // The merge must not overwrite one of its own inputs: a failed round could not be merged again.
  for (const auto& path : o.parts)
    if (same_file(path, o.out))
      throw InputError("--out", "is the part " + path + " being merged: write the merge elsewhere");
  check_writable(o.out);
  std::vector<std::pair<std::string, campaign::CampaignPart>> parts;
  for (const auto& path : o.parts) parts.emplace_back(path, campaign::read_part(path));
  const campaign::CampaignPart merged = campaign::merge_parts(parts);
  write_files_atomically({{o.out, campaign::part_json(merged).dump(1) + "\n"}});
  const std::string command = campaign::command_line_of(merged.header.command);
  if (merged.pending > 0) {
    // The shards share the proof chain in rounds: each round completes what the one before made computable.
    std::cout << "merged " << parts.size() << " part(s) of round " << merged.round << " of `" << command << "` into "
              << o.out << "; the shared proof chain and trajectory sets have " << merged.pending
              << " step(s) still pending: run round " << merged.round + 1 << " (" << command
              << " --shard K/N --continue " << o.out << " --out part-K.json for K = 1..N, any N) and merge it\n";
    return kExitNextRound;
  }
  std::cout << "merged " << parts.size() << " part(s) of `" << command << "` (" << merged.units.data.size()
            << " units) into " << o.out;
  // Work of earlier rounds the final walk did not ask for (0 when every step's inputs are declared).
  if (merged.unused > 0) std::cout << "; " << merged.unused << " step(s) computed in earlier rounds were not needed";
  std::cout << "\n";
  return kExitOk;
}

}  // namespace

void add_merge_command(CLI::App& app, Action& action) {
  auto [sub, opts] = add_command(app, action, "merge",
                                 "Join the parts of a sharded campaign (--shard K/N) into the complete one", run_merge);
  sub->add_option("parts", opts->parts, "the part files, one per shard, in any order")->required();
  sub->add_option("--out", opts->out, "the merged campaign to write (for --from of the command that wrote the parts)")
      ->required();
}

}  // namespace afsmc::cli
