#include "cli/campaign_steps.hpp"

#include <iostream>
#include <utility>

#include "cli/common_options.hpp"
#include "cli/load_study.hpp"
#include "common/errors.hpp"
#include "common/progress.hpp"
#include "common/shard.hpp"

namespace afsmc::cli {

campaign::CollectOptions campaign_options(const std::string& config, bool quick, bool certificates) {
  campaign::CollectOptions co;
  co.quick = quick;
  co.certificates = certificates;
  co.tuning = false;
  co.monte_carlo_comparison = false;
  co.config_source = config_source(config);
  return co;
}

CampaignOrStudy campaign_or_study(const std::string& config, const std::string& from, const std::string& command) {
  if (from.empty()) return {std::nullopt, load_study(config)};
  campaign::CampaignPart part = campaign::read_merged_part(from, command);
  study::Study s = campaign::campaign_study(part.header);
  return {std::move(part), std::move(s)};
}

campaign::Collected collect_with_progress(const study::Study& s, campaign::CollectOptions o, bool quiet) {
  o.progress = &std::cerr;
  o.detailed_progress = ProgressReporter::wanted(quiet);      // every Ipopt search, on a terminal only
  ProgressReporter reporter(std::cerr, o.detailed_progress);  // and the counts of the long steps
  o.counts = reporter.callback();
  campaign::Collected c = campaign::collect(s, o);
  reporter.clear();
  return c;
}

int write_shard(const std::string& command, const std::string& campaign, const study::Study& s,
                const campaign::CollectOptions& co, const campaign::RenderOptions& render, const std::string& shard,
                const std::string& out, const std::string& units, const std::string& then) {
  const ShardSpec spec = parse_shard(shard);
  const std::size_t n = campaign::write_shard_part(out, campaign, s, co, render, spec);
  std::cout << "afsmc " << command << ": shard " << spec.text() << ", " << n << " " << units << " written to " << out
            << "; " << then << " the merged campaign with afsmc " << command << " --from\n";
  return kExitOk;
}

}  // namespace afsmc::cli
