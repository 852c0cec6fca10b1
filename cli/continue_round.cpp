#include "cli/continue_round.hpp"

#include <iostream>

#include "campaign/campaign_part.hpp"
#include "campaign/collect.hpp"
#include "common/errors.hpp"
#include "common/shard.hpp"

namespace afsmc::cli {

int continue_round(const ContinueOptions& o) {
  if (o.shard.empty() || o.out.empty())
    throw InputError("--continue", "needs --shard K/N and --out, the part file of the next round");
  const ShardSpec shard = parse_shard(o.shard);
  const campaign::CampaignPart base = campaign::read_unfinished_merge(o.merged, o.command);
  campaign::CollectOptions co = campaign::campaign_options(base.header);
  co.workers = o.workers;
  campaign::write_shard_part(o.out, o.command, campaign::campaign_study(base.header), co, base.header.render, shard,
                             &base);
  std::cout << "afsmc " << o.command << ": round " << base.round + 1 << ", shard " << shard.text()
            << " of the proof chain written to " << o.out << "; merge the round's parts with afsmc merge\n";
  return kExitOk;
}

}  // namespace afsmc::cli
