#include "campaign/gating_groups.hpp"

#include "campaign/campaign.hpp"
#include "campaign/collect.hpp"
#include "campaign/groups.hpp"
#include "campaign/guarded_group.hpp"
#include "control/compute_control.hpp"
#include "control/controller_config.hpp"
#include "model/structural_checks.hpp"
#include "simulation/monte_carlo.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"

namespace afsmc::campaign {
namespace {

model::StateBox box_of(const proofs::Region& r) {
  model::StateBox b;
  b.q_lo = r.q_lo;
  b.q_hi = r.q_hi;
  b.qd_max = r.qd_max;
  return b;
}

}  // namespace

std::vector<Evidence> model_checks(const model::Model<double>& m, const study::Study& s, const std::string& role,
                                   const model::StateBox& box) {
  auto ev =
      model::run_structural_checks(m, box, model::SampleSpec{static_cast<std::size_t>(s.proof.samples), s.proof.seed});
  for (auto& e : ev) e.notes.insert(e.notes.begin(), role + ": " + model::to_string(m.variant()) + " variant");
  return ev;
}

std::vector<EvidenceGroup> model_gating_groups(const study::Study& s) {
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  const model::Model<double> nominal = control::nominal_model(s.controller);
  return {{groups::kModelPlant, "Plant model (" + std::string(model::to_string(s.plant.variant)) + ")", true,
           model_checks(plant, s, "plant", box_of(s.region))},
          {groups::kModelNominal, "Nominal model (" + std::string(model::to_string(s.controller.nominal_variant)) + ")",
           true, model_checks(nominal, s, "nominal", box_of(s.region))}};
}

std::string paper_figures_of(const sim::Scenario& sc) {
  switch (sc.trajectory.kind) {
    case control::TrajectoryKind::Constant: return "3-4";
    case control::TrajectoryKind::Uncertain: return "5-6";
    default: return "";
  }
}

std::string scenario_equation(const sim::Scenario& sc) {
  const std::string f = paper_figures_of(sc);
  return f.empty() ? "Section 4" : "Section 4, Figures " + f;
}

PaperItems scenario_paper_items(const sim::Scenario& sc) {
  switch (sc.trajectory.kind) {
    case control::TrajectoryKind::Constant: return {PaperItem::Section4Constant};
    case control::TrajectoryKind::Uncertain: return {PaperItem::Section4Uncertain};
    default: return {};
  }
}

ScenarioRun run_scenario_once(const model::Model<double>& plant, const control::ControllerConfig& c,
                              const sim::Scenario& sc, const sim::IntegratorConfig& integrator, bool under_test,
                              const Vec3<double>& torque_limit) {
  ScenarioRun r;
  r.scenario = sc.name;
  r.controller = control::to_string(c.kind);
  r.under_test = under_test;
  r.paper_figures = paper_figures_of(sc);
  sim::SimulationResult sr = sim::run_scenario(plant, c, sc, integrator, torque_limit);
  r.metrics = sim::compute_metrics_or_fail(sr, sim::boundary_layer(c));
  r.status = sim::to_string(sr.status);
  r.message = sr.message;
  r.ok = sr.ok();
  r.end_time = sr.end_time;
  r.torque_limit = torque_limit;
  r.series = std::move(sr.series);
  return r;
}

EvidenceGroup scenarios_under_test_group(const study::Study& s) {
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  EvidenceGroup g{groups::kScenarios, groups::kScenariosTitle, true, {}};
  for (const auto& sc : s.scenarios) {
    const ScenarioRun run = run_scenario_once(plant, s.controller, sc, s.integrator, true, s.plant.torque_limit);
    g.items.push_back(
        scenario_evidence(run, scenario_equation(sc), scenario_paper_items(sc), tracking_requirement(s, sc)));
  }
  return g;
}

MonteCarloReport monte_carlo_report(const study::Study& s, const model::Model<double>& plant, const ProgressFn& runs) {
  const sim::Scenario& sc = study::find_scenario(s, s.monte_carlo.scenario, "monte_carlo.scenario");
  const sim::MonteCarloResult r =
      sim::run_monte_carlo(plant, s.controller, sc, s.integrator, s.monte_carlo, s.plant.torque_limit, {}, runs);
  return monte_carlo_report_of(s, r.runs);
}

EvidenceGroup obligations_group(const study::Study& s, const proofs::Progress& progress, const ProgressFn& starts,
                                int workers, proofs::SearchLedger* ledger) {
  if (s.controller.kind == control::ControllerKind::Ctc) {
    // The stability argument of eqs. (5)-(10) is about a sliding surface: nothing to prove for CTC.
    Evidence e =
        make_evidence("obligations.not_applicable", "eqs. (5)-(10)",
                      {PaperItem::Eq5, PaperItem::Eq6, PaperItem::Eq7, PaperItem::Eq8, PaperItem::Eq9, PaperItem::Eq10},
                      "the obligations O5-O10 apply to a sliding mode controller");
    e.notes.push_back("the controller under test is computed-torque PD: it has no sliding surface");
    return EvidenceGroup{groups::kObligations, groups::kObligationsTitle, false, {e}};
  }
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  return guarded_group(groups::kObligations, groups::kObligationsTitle, true, [&] {
    return EvidenceGroup{groups::kObligations, groups::kObligationsTitle, true,
                         proofs::prove_all(plant, s.controller, s.region, s.proof, progress, starts, workers, ledger)};
  });
}

}  // namespace afsmc::campaign
