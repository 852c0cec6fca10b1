#pragma once
// The sensitivity campaign: every fault of fault_campaign() through the staged gate (quick mode, no
// baseline), as structured evidence: one per fault ("sensitivity.<fault id>") and the kill rate
// ("sensitivity.kill_rate"), in the group "sensitivity" (not gating: it judges the gate, not the study).
//
// A fault's evidence PASSes when the gate did what is expected of it: rejected a fault that breaks tracking
// or the stability argument (at its expected stage or earlier), accepted the unmodified study; a documented
// limit PASSes either way and says what the gate did. It FAILs when a breaking fault was missed or the
// unmodified study rejected, and is INCONCLUSIVE when the stages run stopped before its expected stage.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "campaign/results.hpp"
#include "sensitivity/faults.hpp"

namespace afsmc::sensitivity {

struct CampaignOptions {
  std::uint64_t seed = 1;
  Stage last = Stage::Obligations;   // stop every fault's gate after this stage (tests: the cheap stages)
  std::vector<std::string> only;     // fault ids to run (empty: all)
  std::ostream* progress = nullptr;  // one line per fault, with its wall time (never in the evidence)
  int workers = 0;                   // faults run side by side in forked processes (0: one per core); the
                                     // evidence does not depend on it
};

struct Campaign {
  campaign::EvidenceGroup group;
  std::vector<std::pair<std::string, double>> seconds;  // wall time per fault, apart from the evidence
  double wall_seconds = 0.0;                            // of the whole campaign (faults run side by side)
};

// The evidence of one fault's staged gate.
Evidence fault_evidence(const Fault& f, const StagedOutcome& g, Stage last, std::uint64_t seed);
// The kill rate over the fault evidence of a campaign.
Evidence kill_rate_evidence(const std::vector<Evidence>& faults, std::uint64_t seed);

// The faults of the campaign on `base` (the seeded ones, then the harmless changes), those of `only` when given:
// InputError for a base study the components refuse, and for an id in `only` that names no fault. Cheap: the
// command line calls it before it creates anything.
std::vector<Fault> campaign_faults(const study::Study& base, const CampaignOptions& o);

// Throws InputError for a base study the components refuse, and for an id in `only` that names no fault.
Campaign run_campaign(const study::Study& base, const CampaignOptions& o);

}  // namespace afsmc::sensitivity
