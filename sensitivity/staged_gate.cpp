#include "sensitivity/staged_gate.hpp"

#include "properties/properties.hpp"
#include "reports/collect.hpp"
#include "reports/gating_groups.hpp"
#include "reports/groups.hpp"

namespace afsmc::sensitivity {
namespace {

std::vector<reports::EvidenceGroup> run_stage(const study::Study& s, Stage stage, reports::Results& r) {
  switch (stage) {
    case Stage::Model: return reports::model_gating_groups(s);
    case Stage::Scenarios: return {reports::scenarios_under_test_group(s)};
    case Stage::Properties:
      return {{reports::groups::kProperties, reports::groups::kPropertiesTitle, true,
               properties::run_property_suite(s, s.properties.cases, s.properties.seed).gating}};
    case Stage::MonteCarlo: {
      const model::Model<double> plant(s.plant.variant, s.plant.params);
      r.monte_carlo = reports::monte_carlo_report(s, plant);
      return {{reports::groups::kMonteCarlo,
               reports::groups::kMonteCarloTitle,
               true,
               {reports::monte_carlo_evidence(r.monte_carlo)}}};
    }
    case Stage::Obligations: return {reports::obligations_group(s)};
  }
  return {};
}

}  // namespace

const char* to_string(Stage s) {
  switch (s) {
    case Stage::Model: return "model";
    case Stage::Scenarios: return reports::groups::kScenarios;
    case Stage::Properties: return reports::groups::kProperties;
    case Stage::MonteCarlo: return reports::groups::kMonteCarlo;
    case Stage::Obligations: return reports::groups::kObligations;
  }
  return "?";
}

StagedOutcome staged_gate(const study::Study& loaded, Stage last) {
  StagedOutcome out;
  reports::Results& r = out.results;
  r.study = reports::quick_study(loaded, nullptr);
  r.study_name = r.study.name;
  r.controller = control::to_string(r.study.controller.kind);
  r.repro.quick = true;  // no certificates: their requirement is not judged (certificates_text.hpp)
  for (const Stage stage : kStages) {
    const std::size_t before = reports::gate_cases(r).size();
    for (auto& g : run_stage(r.study, stage, r)) r.groups.push_back(std::move(g));
    out.last_run = stage;
    const std::vector<reports::GateCase> cases = reports::judge_gate(r, {}).cases;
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
