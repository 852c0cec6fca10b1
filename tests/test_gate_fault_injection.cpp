// Fault injection: each way a computation can fail without telling the truth is provoked on purpose
// (Ipopt stopped before it converges, CVODE giving up, a model that returns NaN, a Monte Carlo thread
// that throws) and the evidence built from it must be INCONCLUSIVE (or FAIL), never PASS, and the gate
// must exit 1 on it.
#include <catch2/catch.hpp>

#include <atomic>
#include <limits>
#include <new>
#include <stdexcept>

#include "campaign/collect.hpp"
#include "gate/gate.hpp"
#include "model/structural_checks.hpp"
#include "proofs/prove.hpp"
#include "simulation/monte_carlo.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"
#include "test_report_fixtures.hpp"

using namespace afsmc;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The hand-made passing results with the gating group `key` replaced by `items`: the gate's exit code
// then depends on those items only.
int gate_exit_with(const std::string& key, const std::vector<Evidence>& items) {
  campaign::Results r = test::results(Verdict::Pass);
  REQUIRE(gate::judge_gate(r, {}).exit_code() == 0);  // the fixture itself passes
  if (campaign::EvidenceGroup* g = r.group(key)) g->items = items;
  else r.groups.push_back({key, key, true, items});
  return gate::judge_gate(r, {}).exit_code();
}

campaign::ScenarioRun scenario_run(const sim::SimulationResult& sr, const control::ControllerConfig& cc) {
  campaign::ScenarioRun r;
  r.scenario = "constant";
  r.controller = "afsmc";
  r.under_test = true;
  sim::SimulationResult copy = sr;
  r.metrics = sim::compute_metrics_or_fail(copy, sim::boundary_layer(cc));
  r.status = sim::to_string(copy.status);
  r.message = copy.message;
  r.ok = copy.ok();
  r.end_time = copy.end_time;
  r.series = copy.series;
  return r;
}

study::Study small_proof_study() {
  study::Study s = study::default_study();
  s.proof.starts = 1;
  s.proof.samples = 32;
  return s;
}

model::Parameters<double> nan_parameters() {
  model::Parameters<double> p;
  p.m3 = kNaN;  // what validation refuses in a file; here the model itself returns NaN
  return p;
}

}  // namespace

TEST_CASE("fault: Ipopt stopped after one iteration is never a PASS of an obligation", "[fault][proofs]") {
  study::Study s = small_proof_study();
  s.proof.max_iterations = 1;
  // Sign switching: 8 sign cells of s per search instead of sat's 56 (a seventh of the Ipopt runs). Every
  // obligation still runs its searches, each start stopped after one iteration, with the same verdicts as
  // under sat (the identities PASS without Ipopt, every searched one INCONCLUSIVE).
  s.controller.switching.kind = control::Switching::Sign;
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  const std::vector<Evidence> ev = proofs::prove_all(plant, s.controller, s.region, s.proof);
  int searched = 0;
  for (const Evidence& e : ev) {
    if (e.solver_runs == 0) continue;  // identities checked by sampling: no Ipopt involved
    ++searched;
    INFO(e.id << ": " << to_string(e.verdict));
    CHECK(e.verdict != Verdict::Pass);
  }
  CHECK(searched > 0);
  CHECK(overall(ev) != Verdict::Pass);
  CHECK(gate_exit_with("obligations", ev) == 1);
}

TEST_CASE("fault: CVODE giving up (too much work) is an INCONCLUSIVE scenario and gate exit 1", "[fault][sim]") {
  const control::ControllerConfig cc;
  sim::Scenario sc;
  sc.duration = 0.1;
  sim::IntegratorConfig ic;
  ic.max_steps = 1;
  ic.rtol = 1e-13;
  ic.atol = 1e-15;
  const sim::SimulationResult sr = sim::run_scenario(model::Model<double>(model::Variant::Lagrangian, {}), cc, sc, ic);
  INFO(sr.message);
  REQUIRE(sr.status == sim::RunStatus::IntegratorError);
  const Evidence e = campaign::scenario_evidence(scenario_run(sr, cc), "Section 4", {});
  CHECK(e.verdict == Verdict::Inconclusive);
  CHECK(gate_exit_with("scenarios", {e}) == 1);
}

TEST_CASE("fault: a model that returns NaN gives no PASS anywhere", "[fault][model]") {
  const model::Model<double> plant(model::Variant::Lagrangian, nan_parameters());

  // The structural checks of the model over a box.
  const auto checks = model::run_structural_checks(plant, model::StateBox{}, model::SampleSpec{32, 1});
  for (const Evidence& e : checks) {
    INFO(e.id << ": " << to_string(e.verdict));
    CHECK(e.verdict != Verdict::Pass);
  }
  CHECK(gate_exit_with("model.plant", checks) == 1);

  // The closed loop on that plant.
  const control::ControllerConfig cc;
  sim::Scenario sc;
  sc.duration = 0.1;
  // run_scenario() refuses NaN parameters as bad input; the loop is wired on a valid plant, then swapped.
  sim::ClosedLoopSystem loop = sim::make_closed_loop(model::Model<double>(model::Variant::Lagrangian, {}), cc, sc, {});
  loop.plant = plant;
  const sim::SimulationResult sr = sim::simulate_closed_loop(loop);
  INFO(sr.message);
  CHECK(sr.status == sim::RunStatus::MassMatrixNonFinite);
  const Evidence run = campaign::scenario_evidence(scenario_run(sr, cc), "Section 4", {});
  CHECK(run.verdict == Verdict::Inconclusive);
  CHECK(gate_exit_with("scenarios", {run}) == 1);

  // The obligations searched over that plant.
  const study::Study s = small_proof_study();
  const std::vector<Evidence> ev = proofs::prove_all(plant, s.controller, s.region, s.proof);
  for (const Evidence& e : ev) {
    INFO(e.id << ": " << to_string(e.verdict));
    // O8.nominal is identity (8) with the plant replaced by the controller's (valid) nominal model.
    if (e.id == "O8.nominal") continue;
    CHECK(e.verdict != Verdict::Pass);
  }
  CHECK(gate_exit_with("obligations", ev) == 1);
}

TEST_CASE("fault: a Monte Carlo run that throws in a worker thread is INCONCLUSIVE, not a crash",
          "[fault][monte_carlo]") {
  const study::Study s = study::default_study();
  sim::Scenario sc = study::find_scenario(s, "constant");
  sc.duration = 0.05;
  sim::MonteCarloConfig mc = s.monte_carlo;
  mc.runs = 6;
  mc.threads = 2;
  std::atomic<int> calls{0};
  const sim::ScenarioRunner throwing = [&](const model::Model<double>& p, const control::ControllerConfig& c,
                                           const sim::Scenario& scenario, const sim::IntegratorConfig& i) {
    if (calls++ == 3) throw std::bad_alloc();
    return sim::run_scenario(p, c, scenario, i);
  };
  const model::Model<double> plant(s.plant.variant, s.plant.params);
  sim::MonteCarloResult r;
  REQUIRE_NOTHROW(
      r = sim::run_monte_carlo(plant, s.controller, sc, s.integrator, mc, sim::no_torque_limit(), throwing));
  int exceptions = 0, ok = 0;
  for (const auto& run : r.runs) {
    exceptions += run.status == sim::RunStatus::Exception;
    ok += run.status == sim::RunStatus::Ok;
  }
  CHECK(exceptions == 1);
  CHECK(ok == 5);
  CHECK(r.summary.failures == 1);

  campaign::MonteCarloReport report;
  report.ran = true;
  report.scenario = sc.name;
  report.config = mc;
  report.summary = r.summary;
  const Evidence e = campaign::monte_carlo_evidence(report);
  CHECK(e.verdict == Verdict::Inconclusive);
  CHECK(gate_exit_with("monte_carlo", {e}) == 1);

  // A run that genuinely fails beside it keeps the campaign a FAIL (unknown does not hide a failure).
  report.summary.failures = 2;
  report.summary.by_status["diverged"] = 1;
  CHECK(campaign::monte_carlo_evidence(report).verdict == Verdict::Fail);
}
