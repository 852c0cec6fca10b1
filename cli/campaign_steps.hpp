#pragma once
// Steps several commands share around campaign::collect: the options of a campaign that leaves out what
// only the report runs, the collection with progress on stderr, and writing shard K/N of a campaign.
#include <optional>
#include <string>

#include "campaign/campaign_part.hpp"
#include "campaign/collect.hpp"

namespace afsmc::cli {

// The campaign of `--config config` without the report's tuning search and Monte Carlo comparison (gate,
// baseline, prove, check, simulate --monte-carlo): quick settings when `quick`, certificates when asked.
campaign::CollectOptions campaign_options(const std::string& config, bool quick, bool certificates);

// The merged campaign of `afsmc <command>` that --from names (afsmc merge), if given, and the study: the
// campaign's, else the one --config names.
struct CampaignOrStudy {
  std::optional<campaign::CampaignPart> part;
  study::Study study;
};
CampaignOrStudy campaign_or_study(const std::string& config, const std::string& from, const std::string& command);

// campaign::collect with a line per step on stderr and, unless `quiet` (and only on a terminal), the
// progress of every search and of the long steps.
campaign::Collected collect_with_progress(const study::Study& s, campaign::CollectOptions o, bool quiet);

// Shard `shard` ("K/N") of the campaign `campaign` of `afsmc <command>` written to `out`, and a line on
// stdout naming what was written (`units`: "units", "runs", ...) and what --from does with the merge (`then`).
int write_shard(const std::string& command, const std::string& campaign, const study::Study& s,
                const campaign::CollectOptions& co, const campaign::RenderOptions& render, const std::string& shard,
                const std::string& out, const std::string& units, const std::string& then);

}  // namespace afsmc::cli
