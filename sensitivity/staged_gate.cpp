#include "sensitivity/staged_gate.hpp"

#include "campaign/collect.hpp"
#include "campaign/gating_groups.hpp"
#include "campaign/groups.hpp"
#include "properties/properties.hpp"

namespace afsmc::sensitivity {
namespace {

std::vector<campaign::EvidenceGroup> run_stage(const study::Study& s, Stage stage, campaign::Results& r) {
  switch (stage) {
    case Stage::Model: return campaign::model_gating_groups(s);
    case Stage::Scenarios: return {campaign::scenarios_under_test_group(s)};
    case Stage::Properties:
      return {{campaign::groups::kProperties, campaign::groups::kPropertiesTitle, true,
               properties::run_property_suite(s, s.properties.cases, s.properties.seed).gating}};
    case Stage::MonteCarlo: {
      const model::Model<double> plant(s.plant.variant, s.plant.params);
      r.monte_carlo = campaign::monte_carlo_report(s, plant);
      return {{campaign::groups::kMonteCarlo,
               campaign::groups::kMonteCarloTitle,
               true,
               {campaign::monte_carlo_evidence(r.monte_carlo)}}};
    }
    case Stage::Obligations: return {campaign::obligations_group(s)};
  }
  return {};
}

}  // namespace

const char* to_string(Stage s) {
  switch (s) {
    case Stage::Model: return "model";
    case Stage::Scenarios: return campaign::groups::kScenarios;
    case Stage::Properties: return campaign::groups::kProperties;
    case Stage::MonteCarlo: return campaign::groups::kMonteCarlo;
    case Stage::Obligations: return campaign::groups::kObligations;
  }
  return "?";
}

StagedOutcome staged_gate(const study::Study& loaded, Stage last) {
  StagedOutcome out;
  campaign::Results& r = out.results;
  r.study = campaign::quick_study(loaded, nullptr);
  r.study_name = r.study.name;
  r.controller = control::to_string(r.study.controller.kind);
  r.repro.quick = true;  // no certificates: their requirement is not judged (certificates_text.hpp)
  for (const Stage stage : kStages) {
    const std::size_t before = gate::gate_cases(r).size();
    for (auto& g : run_stage(r.study, stage, r)) r.groups.push_back(std::move(g));
    out.last_run = stage;
    const std::vector<gate::GateCase> cases = gate::judge_gate(r, {}).cases;
    out.cases = static_cast<int>(cases.size());
    for (std::size_t i = before; i < cases.size(); ++i)
      if (cases[i].verdict != Verdict::Pass) {
        out.rejected_by = cases[i];
        out.rejected_at = stage;
        return out;
      }
    if (stage == last) break;
  }
  return out;
}

}  // namespace afsmc::sensitivity
