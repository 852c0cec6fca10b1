#pragma once
// The gate without a baseline, in quick mode, run stage by stage from the cheapest check to the dearest and
// stopped at the first stage with a case that does not pass. Stopping early does not change the verdict: any
// FAIL or INCONCLUSIVE case fails the gate (gate.hpp), so the first one found already decides it. What the
// stages compute and how they are judged is exactly what `afsmc gate --quick` computes and judges
// (campaign/gating_groups.hpp, gate/gate.hpp); only the comparison baselines and the information-only
// groups (errata, claims, reference models) are left out, since the gate does not judge them.
#include <array>
#include <optional>

#include "campaign/results.hpp"
#include "gate/gate.hpp"
#include "study/study.hpp"

namespace afsmc::sensitivity {

// In the order they run (measured cost on the default study: ms, < 1 s, ≈ 10 s, ≈ 15 s, ≈ 30-60 s).
enum class Stage { Model, Scenarios, Properties, MonteCarlo, Obligations };
inline constexpr std::array<Stage, 5> kStages{Stage::Model, Stage::Scenarios, Stage::Properties, Stage::MonteCarlo,
                                              Stage::Obligations};
const char* to_string(Stage s);

struct StagedOutcome {
  campaign::Results results;                  // the quick study and the groups computed, in stage order
  std::optional<gate::GateCase> rejected_by;  // the first case that did not pass, in stage order
  std::optional<Stage> rejected_at;
  Stage last_run = Stage::Model;  // the last stage that ran
  int cases = 0;                  // gate cases judged over the stages that ran
  bool rejected() const { return rejected_by.has_value(); }
};

// Runs the stages of quick_study(s) up to `last` (or until one rejects). Throws InputError for a study the
// components refuse.
StagedOutcome staged_gate(const study::Study& s, Stage last = Stage::Obligations);

}  // namespace afsmc::sensitivity
