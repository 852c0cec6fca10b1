// The tuning search (tuning/): deterministic from its seed and independent of the thread count, finds a known
// feasible tuning in a small space where one exists, reports infeasibility where the claim is impossible (an
// actuator limit below the gravity load of joint 2), fails closed on integrator errors, and refuses bad [tuning]
// input naming the key.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "campaign/claims.hpp"
#include "campaign/tuning_evidence.hpp"
#include "common/errors.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"
#include "tuning/tune.hpp"

using namespace afsmc;
using control::ControllerKind;

namespace {

const tuning::Requirements kClaims{0.5, 0.1};  // the claims table's thresholds (campaign::claim_settings)

// The constant-target scenario alone, 2 s long (settling "for good" is judged on 1.5 s after the claim's 0.5 s).
study::Study small_study() {
  study::Study s = study::default_study();
  s.scenarios = {s.scenarios.front()};
  s.scenarios.front().duration = 2.0;
  s.monte_carlo.scenario = s.scenarios.front().name;
  return s;
}

// Every setting of the AFSMC fixed at a tuning the full default search found feasible, except K, which starts
// at the default [30, 300, 200] (far too slow: settling 2.2 s) and is searched over [30, 1e4].
study::Study known_feasible_space() {
  study::Study s = small_study();
  auto& c = s.controller;
  c.switching.phi = {1.586, 0.3421, 0.03007};
  for (double& x : c.fuzzy.output) x *= 1.814;
  c.fuzzy.e_universe = {0.2272, 8.225, 0.275};
  c.fuzzy.ed_universe = {0.2522, 4.214, 0.2412};
  c.fuzzy.gaussian_width = 0.9403;
  s.tuning.vary = {"K"};
  s.tuning.K_min = {30.0, 30.0, 30.0};
  s.tuning.K_max = {10000.0, 10000.0, 10000.0};
  s.tuning.evaluations = 40;
  s.tuning.latin_hypercube = 12;
  return s;
}

tuning::SearchOptions options(const study::Study& s, int threads) {
  tuning::SearchOptions o = tuning::search_options(s, kClaims);
  o.threads = threads;
  return o;
}

}  // namespace

TEST_CASE("tuning: the search is deterministic from its seed, whatever the thread count", "[tuning]") {
  study::Study s = known_feasible_space();
  s.tuning.evaluations = 10;
  s.tuning.latin_hypercube = 6;
  const tuning::SearchResult a = tuning::search(s, ControllerKind::Afsmc, options(s, 1));
  const tuning::SearchResult b = tuning::search(s, ControllerKind::Afsmc, options(s, 2));
  REQUIRE(a.evaluations.size() == 10);
  REQUIRE(b.evaluations.size() == a.evaluations.size());
  for (std::size_t k = 0; k < a.evaluations.size(); ++k) {
    INFO("evaluation " << k);
    CHECK(a.evaluations[k].unit == b.evaluations[k].unit);
    CHECK(a.evaluations[k].cost == b.evaluations[k].cost);
    CHECK(a.evaluations[k].stage == b.evaluations[k].stage);
  }
  CHECK(a.evaluations[0].stage == "start");
  CHECK(a.evaluations[1].stage == "latin-hypercube");
  // Another seed draws another hypercube: the comparison above could fail.
  s.tuning.seed = 2;
  const tuning::SearchResult c = tuning::search(s, ControllerKind::Afsmc, options(s, 2));
  CHECK(c.evaluations[1].unit != a.evaluations[1].unit);
  CHECK(c.evaluations[0].unit == a.evaluations[0].unit);  // the study's own point, seed-independent
}

TEST_CASE("tuning: the Latin hypercube puts one point in each stratum of every coordinate", "[tuning]") {
  study::Study s = known_feasible_space();
  s.tuning.evaluations = 9;
  s.tuning.latin_hypercube = 8;
  const tuning::SearchResult r = tuning::search(s, ControllerKind::Afsmc, options(s, 0));
  REQUIRE(r.evaluations.size() == 9);
  for (std::size_t j = 0; j < r.space.dims.size(); ++j) {
    std::vector<int> hits(8, 0);
    for (std::size_t k = 1; k < 9; ++k) ++hits[static_cast<std::size_t>(r.evaluations[k].unit[j] * 8)];
    CHECK(std::count(hits.begin(), hits.end(), 1) == 8);
  }
}

TEST_CASE("tuning: finds a feasible tuning in a small space where one exists, confirmed by the study's integrator",
          "[tuning]") {
  const study::Study s = known_feasible_space();
  // The study's own point does not meet the claims: the search has something to find.
  const tuning::ParameterSpace space = tuning::parameter_space(s, ControllerKind::Afsmc);
  REQUIRE(space.dims.size() == 3);
  const tuning::Evaluation at_start = tuning::evaluate(tuning::apply(s, space, {30.0, 300.0, 200.0}), kClaims, false);
  CHECK(at_start.outcome == tuning::Outcome::Infeasible);

  const tuning::SearchResult r = tuning::search(s, ControllerKind::Afsmc, options(s, 0));
  CHECK(r.evaluations.size() <= 40);
  REQUIRE(r.best);
  REQUIRE(r.best_verified);
  CHECK(r.feasible > 0);
  // Independently of the search's bookkeeping: run the tuning it returned and read the metrics.
  const study::Study tuned = tuning::apply(s, r.space, r.best_verified->values);
  const sim::SimulationResult run =
      sim::run_scenario(model::Model<double>(tuned.plant.variant, tuned.plant.params), tuned.controller,
                        tuned.scenarios.front(), tuned.integrator, tuned.plant.torque_limit);
  REQUIRE(run.ok());
  const sim::Metrics m = sim::compute_metrics(run, sim::boundary_layer(tuned.controller));
  for (const auto& j : m.joint) {
    CHECK(j.settled);
    CHECK(j.settling_time <= 0.5);
    CHECK(j.overshoot_pct <= 0.1);
    CHECK(j.peak_torque <= 5000.0);
  }
  // The best is the cheapest feasible one: no other feasible evaluation needs less torque.
  for (const auto& e : r.evaluations)
    if (e.outcome == tuning::Outcome::Feasible) CHECK(e.cost >= r.evaluations[static_cast<std::size_t>(*r.best)].cost);

  tuning::TuneResult t;
  t.requirements = kClaims;
  t.limit = tuning::actuator_limit(s);
  t.controllers.push_back({ControllerKind::Afsmc, r, {}});
  const campaign::EvidenceGroup g = campaign::tuning_group(t, "test");
  REQUIRE(g.items.size() == 1);
  CHECK(g.items[0].verdict == Verdict::Pass);
  CHECK(g.items[0].strength == Strength::Simulated);
  CHECK(g.items[0].notes.front().rfind("holds for tuning K.joint1 = ", 0) == 0);
  const auto ready = tuning::tuned_study(s, t.controllers[0]);
  REQUIRE(ready);
  CHECK(study::parse_study(study::to_toml(*ready), "ready.toml") == *ready);  // a valid, ready TOML
}

TEST_CASE(
    "tuning: an actuator limit below the gravity load of joint 2 is infeasible for every tuning, stated as a fact",
    "[tuning]") {
  study::Study s = known_feasible_space();
  const double gravity = (s.plant.params.m2 + s.plant.params.m3) * s.plant.params.g;  // 356.4 N
  s.tuning.torque_limit = {5000.0, 0.8 * gravity, 5000.0};
  s.tuning.evaluations = 8;
  s.tuning.latin_hypercube = 7;
  tuning::TuneOptions o;
  o.baselines = false;
  o.sensitivity = false;
  const tuning::TuneResult t = tuning::tune(s, kClaims, o);
  REQUIRE(t.controllers.size() == 1);
  CHECK(t.controllers[0].search.feasible == 0);
  CHECK_FALSE(t.controllers[0].search.best_verified);
  REQUIRE(t.holding.size() == 1);
  CHECK(t.holding[0].torque[1] == Approx(gravity).epsilon(1e-12));
  const Evidence e = campaign::tuning_group(t, "test").items.at(0);
  CHECK(e.verdict == Verdict::Fail);
  CHECK(e.strength == Strength::Fact);
  bool fact = false;
  for (const auto& n : e.notes) fact = fact || n.rfind("fact: resting at the target", 0) == 0;
  CHECK(fact);
  // The same search with the limit above the load is not declared impossible.
  s.tuning.torque_limit = {5000.0, 5000.0, 5000.0};
  const Evidence ok = campaign::tuning_group(tuning::tune(s, kClaims, o), "test").items.at(0);
  CHECK(ok.strength == Strength::Simulated);
}

TEST_CASE("tuning: runs the integrator gave up on are unknown, never feasible, and leave the verdict INCONCLUSIVE",
          "[tuning]") {
  study::Study s = known_feasible_space();
  s.integrator.method = sim::Method::Cvode;  // max_steps is CVODE's: RK4 never gives up
  s.integrator.max_steps = 1;                // CVODE gives up in the first sample interval
  s.tuning.evaluations = 3;
  s.tuning.latin_hypercube = 2;
  tuning::SearchOptions o = options(s, 1);
  o.screen_rk4 = false;
  const tuning::SearchResult r = tuning::search(s, ControllerKind::Afsmc, o);
  CHECK(r.unknown == 3);
  CHECK(r.feasible == 0);
  for (const auto& e : r.evaluations) {
    CHECK(e.outcome == tuning::Outcome::Unknown);
    CHECK(std::isinf(e.cost));
  }
  tuning::TuneResult t;
  t.requirements = kClaims;
  t.limit = tuning::actuator_limit(s);
  t.controllers.push_back({ControllerKind::Afsmc, r, {}});
  CHECK(campaign::tuning_group(t, "test").items.at(0).verdict == Verdict::Inconclusive);
}

TEST_CASE("tuning: the Pareto front keeps exactly the non-dominated evaluations", "[tuning]") {
  auto ev = [](double peak, double settle) {
    tuning::Evaluation e;
    e.outcome = tuning::Outcome::Infeasible;
    e.peak_torque = Vec3<double>::Constant(peak);
    e.settling = Vec3<double>::Constant(settle);
    return e;
  };
  std::vector<tuning::Evaluation> v{ev(10, 1.0), ev(20, 0.5), ev(15, 2.0), ev(30, 0.5), ev(5, 3.0)};
  v.push_back(ev(1, std::numeric_limits<double>::infinity()));  // never settled: not on the front
  v.back().outcome = tuning::Outcome::Unknown;
  const auto f = tuning::pareto_fronts(v, Vec3<double>::Constant(100.0));
  REQUIRE(f[0].size() == 3);
  CHECK(f[0][0].evaluation == 4);
  CHECK(f[0][1].evaluation == 0);
  CHECK(f[0][2].evaluation == 1);
  CHECK(f[0][2].torque_ratio == Approx(0.2));
}

TEST_CASE("tuning: the parameter space maps the unit cube onto the ranges on a log scale and applies to the study",
          "[tuning]") {
  const study::Study s = study::default_study();
  const tuning::ParameterSpace afsmc = tuning::parameter_space(s, ControllerKind::Afsmc);
  const tuning::ParameterSpace smc = tuning::parameter_space(s, ControllerKind::Smc);
  const tuning::ParameterSpace ctc = tuning::parameter_space(s, ControllerKind::Ctc);
  CHECK(afsmc.dims.size() == 14);
  CHECK(smc.dims.size() == 7);
  CHECK(ctc.dims.size() == 6);
  const tuning::Dimension& k1 = afsmc.dims.front();
  CHECK(k1.name == "K.joint1");
  CHECK(tuning::to_value(k1, 0.0) == 1.0);
  CHECK(tuning::to_value(k1, 1.0) == 10000.0);
  CHECK(tuning::to_value(k1, 0.5) == Approx(100.0));
  CHECK(tuning::to_unit(k1, 30.0) == Approx(std::log10(30.0) / 4));
  std::vector<double> values;
  for (const auto& d : ctc.dims) values.push_back(d.parameter == "omega" ? 20.0 : 0.5);
  const study::Study t = tuning::apply(s, ctc, values);
  CHECK(t.controller.kind == ControllerKind::Ctc);
  CHECK(t.controller.kp[2] == Approx(400.0));
  CHECK(t.controller.kd[2] == Approx(20.0));
  CHECK(t.plant.torque_limit == s.tuning.torque_limit);
}

TEST_CASE("tuning: bad [tuning] values are refused naming the key", "[tuning][study]") {
  auto field_of = [](const std::string& toml) {
    try {
      study::parse_study(toml, "t.toml");
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("accepted");
  };
  CHECK(field_of("[tuning]\nvary = [\"K\", \"Q\"]\n") == "tuning.vary[1]");
  CHECK(field_of("[tuning]\nvary = [\"K\", \"K\"]\n") == "tuning.vary[1]");
  CHECK(field_of("[tuning]\nK_min = [1.0, 20000.0, 1.0]\n") == "tuning.K_min[1]");
  CHECK(field_of("[tuning]\nphi_min = [0.0, 0.1, 0.1]\n") == "tuning.phi_min[0]");
  CHECK(field_of("[tuning]\ntorque_limit = [1.0, inf, 1.0]\n") == "tuning.torque_limit[1]");
  CHECK(field_of("[tuning]\nevaluations = 0\n") == "tuning.evaluations");
  CHECK(field_of("[tuning]\nlatin_hypercube = 500\n") == "tuning.latin_hypercube");
  CHECK(field_of("[tuning]\nsweep_points = 1\n") == "tuning.sweep_points");
  CHECK(field_of("[tuning]\ngaussian_width_min = 0.01\n") == "tuning.gaussian_width_min");
  CHECK(field_of("[tuning]\nbudget = 3\n") == "tuning.budget");  // unknown key
  CHECK(field_of("[tuning]\nevaluations = 1.5\n") == "tuning.evaluations");
  CHECK(field_of("[tuning]\nvary = [\"sample_time\"]\nsample_time_min = 1e-6\n") == "tuning.sample_time_min");
  CHECK(field_of("[tuning]\nvary = []\nevaluations = 1\nlatin_hypercube = 1\n") == "accepted");
}

TEST_CASE("tuning: the claims table cites the search, and the equal-limits comparison can go either way",
          "[tuning][report]") {
  auto tuned = [](const std::string& id, Verdict v, double fastest) {
    Evidence e = make_evidence(id, "Section 4, Figures 3-6", {}, "test");
    e.verdict = v;
    e.worst = fastest;
    e.notes.push_back("not met by any tuning in the searched space under actuator limit [1, 2, 3] (9 evaluations)");
    return e;
  };
  auto claim = [](const campaign::Results& r, const std::string& id) {
    for (const auto& e : campaign::judge_claims(r, campaign::ClaimSettings{}))
      if (e.id == id) return e;
    FAIL("no claim " << id);
    return Evidence{};
  };
  campaign::Results r;
  CHECK(claim(r, "claim.section4_some_tuning").verdict == Verdict::Inconclusive);  // the search did not run
  CHECK(claim(r, "claim.better_tuned_equal_limits").verdict == Verdict::Inconclusive);
  r.groups.push_back({"tuning",
                      "t",
                      false,
                      {tuned("tuning.afsmc", Verdict::Fail, 0.6), tuned("tuning.smc", Verdict::Pass, 0.4),
                       tuned("tuning.ctc", Verdict::Pass, 0.45)}});
  const Evidence some = claim(r, "claim.section4_some_tuning");
  CHECK(some.verdict == Verdict::Fail);
  CHECK(std::find(some.notes.begin(), some.notes.end(), r.groups[0].items[0].notes[0]) != some.notes.end());
  const Evidence slower = claim(r, "claim.better_tuned_equal_limits");
  CHECK(slower.verdict == Verdict::Fail);
  CHECK(slower.worst == Approx(0.6 / 0.4));
  r.groups[0].items[0] = tuned("tuning.afsmc", Verdict::Pass, 0.3);
  CHECK(claim(r, "claim.section4_some_tuning").verdict == Verdict::Pass);
  CHECK(claim(r, "claim.better_tuned_equal_limits").verdict == Verdict::Pass);
}
