// What collect() adds on top of the components: scenario and Monte Carlo evidence from run statuses, the
// --quick study, and the experiments deciding the eq. (3) erratum (each shown to fail where it must).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "campaign/collect.hpp"
#include "campaign/errata_experiments.hpp"
#include "study/load.hpp"
#include "test_report_fixtures.hpp"

using namespace afsmc;
using namespace afsmc::campaign;

TEST_CASE("scenario evidence: ok PASS, diverged or refused FAIL, integrator error INCONCLUSIVE", "[report]") {
  auto run = test::run("constant", "afsmc", true, "3-4", 0.3, 0.0, 0.1);
  CHECK(scenario_evidence(run, "Section 4", {}).verdict == Verdict::Pass);
  run.ok = false;
  run.status = "diverged";
  CHECK(scenario_evidence(run, "Section 4", {}).verdict == Verdict::Fail);
  run.status = "mass_matrix_indefinite";
  CHECK(scenario_evidence(run, "Section 4", {}).verdict == Verdict::Fail);
  run.status = "integrator_error";
  CHECK(scenario_evidence(run, "Section 4", {}).verdict == Verdict::Inconclusive);
  run = test::run("constant", "afsmc", true, "3-4", 0.3, 0.0, 0.1);
  run.metrics.complete = false;  // ok status but partial metrics: not a pass
  CHECK(scenario_evidence(run, "Section 4", {}).verdict == Verdict::Fail);
}

TEST_CASE("Monte Carlo evidence fails on one failed run and is inconclusive when none ran", "[report]") {
  MonteCarloReport mc;
  mc.ran = true;
  mc.summary.runs = 4;
  mc.summary.complete = 4;
  CHECK(monte_carlo_evidence(mc).verdict == Verdict::Pass);
  mc.summary.complete = 3;
  mc.summary.failures = 1;
  CHECK(monte_carlo_evidence(mc).verdict == Verdict::Fail);
  MonteCarloReport none;
  CHECK(monte_carlo_evidence(none).verdict == Verdict::Inconclusive);
}

TEST_CASE("Monte Carlo: the failure rate carries its Clopper-Pearson 95 % upper bound", "[report]") {
  MonteCarloReport mc;
  mc.ran = true;
  mc.summary.runs = 64;
  mc.summary.complete = 64;
  // 0 of n: 1 - 0.025^(1/n); 64 runs bound the rate below 5.6 %.
  CHECK(monte_carlo_evidence(mc).figures.at("failure_rate_upper_95") ==
        Approx(1 - std::pow(0.025, 1.0 / 64)).epsilon(1e-9));
  mc.summary.complete = 62;
  mc.summary.failures = 2;
  const double two = monte_carlo_evidence(mc).figures.at("failure_rate_upper_95");
  // The exact interval's defining property: P(X <= 2 | n = 64, p = upper) = 0.025.
  double cdf = 0.0;
  for (int k = 0; k <= 2; ++k)
    cdf += std::exp(std::lgamma(65.0) - std::lgamma(k + 1.0) - std::lgamma(65.0 - k) + k * std::log(two) +
                    (64 - k) * std::log1p(-two));
  CHECK(cdf == Approx(0.025).epsilon(1e-6));
  mc.summary.complete = 0;
  mc.summary.failures = 64;
  CHECK(monte_carlo_evidence(mc).figures.at("failure_rate_upper_95") == 1.0);
}

TEST_CASE("quick mode caps the costly settings and lists what it changed", "[report]") {
  std::vector<std::string> changes;
  const study::Study q = quick_study(study::default_study(), &changes);
  CHECK(q.proof.starts == 1);
  CHECK(q.proof.samples == 512);
  CHECK(q.properties.cases == 20);
  CHECK(q.monte_carlo.runs == 64);  // the default already: enough runs for an informative failure-rate bound
  CHECK(changes.size() == 3);
  study::Study small = study::default_study();
  small.proof.starts = 1;
  changes.clear();
  quick_study(small, &changes);
  CHECK(changes.size() == 2);  // nothing raised, unchanged values not listed
}

TEST_CASE("eq. (3): the printed law fails identity (8) and diverges, the derived law does neither", "[report]") {
  study::Study s = study::default_study();
  s.proof.samples = 128;
  const auto ev = errata_experiments(s);
  auto verdict = [&](const std::string& id) {
    for (const auto& e : ev)
      if (e.id == id) return e.verdict;
    FAIL("no " << id);
    return Verdict::Inconclusive;
  };
  CHECK(verdict("errata.eq3.printed_law.O8") == Verdict::Fail);
  CHECK(verdict("errata.eq3.derived_law.O8") == Verdict::Pass);
  CHECK(verdict("errata.eq3.printed_law.simulation") == Verdict::Fail);
  CHECK(verdict("errata.eq3.derived_law.simulation") == Verdict::Pass);

  s.scenarios.erase(s.scenarios.begin());  // no constant-target scenario left: not judged, not passed
  for (const auto& e : errata_experiments(s))
    if (e.id.find("simulation") != std::string::npos) CHECK(e.verdict == Verdict::Inconclusive);
}

TEST_CASE(
    "scenario evidence judges the requirement: every metric beyond its bound, or a joint that never settles, "
    "fails",
    "[report]") {
  auto run = test::run("constant", "afsmc", true, "3-4", 0.3, 0.0, 0.1);  // final |e| = 1e-4, settled at 0.3 s
  TrackingRequirement req;                                                // the default requirement on a step response
  req.step_response = true;
  CHECK(scenario_evidence(run, "Section 4", {}, req).verdict == Verdict::Pass);
  run.metrics.joint[1].steady_state_error = 0.71;  // K too small: joint 2 stalls 0.71 m short
  const Evidence far = scenario_evidence(run, "Section 4", {}, req);
  CHECK(far.verdict == Verdict::Fail);
  CHECK(far.worst == Approx(710.0));
  CHECK(far.figures.at("required_final_error_joint2") == 1e-3);
  CHECK(scenario_evidence(run, "Section 4", {}).verdict == Verdict::Pass);  // "ran to its end" alone passes it
  run.metrics.joint[1].steady_state_error = 1e-4;
  run.metrics.joint[2].settled = false;
  CHECK(scenario_evidence(run, "Section 4", {}, req).verdict == Verdict::Fail);
  CHECK(std::isinf(scenario_evidence(run, "Section 4", {}, req).worst));
  req.step_response = false;  // a moving target: settling and overshoot are not asked
  CHECK(scenario_evidence(run, "Section 4", {}, req).verdict == Verdict::Pass);
  req.step_response = true;
  run.metrics.joint[2].settled = true;
  run.metrics.joint[2].settling_time = 3.5;  // later than the 3 s required
  CHECK(scenario_evidence(run, "Section 4", {}, req).worst == Approx(3.5 / 3.0));
  run.metrics.joint[2].settling_time = 0.3;
  run.metrics.joint[0].overshoot_pct = 2.0;  // twice the 1 % allowed
  CHECK(scenario_evidence(run, "Section 4", {}, req).worst == Approx(2.0));
  run.metrics.joint[0].overshoot_pct = 0.0;
  run.metrics.joint[2].peak_torque = 1400.0;  // twice joint 3's 700 N
  CHECK(scenario_evidence(run, "Section 4", {}, req).worst == Approx(2.0));
  req.limits.peak_torque[2] = std::numeric_limits<double>::infinity();  // not required
  CHECK(scenario_evidence(run, "Section 4", {}, req).verdict == Verdict::Pass);
}

TEST_CASE("the requirement does not move with the controller: phi x 100 or a smaller lambda leave it as it is",
          "[report]") {
  const study::Study s = study::default_study();
  const auto c = tracking_requirement(s, s.scenarios[0]);
  CHECK(c.step_response);
  CHECK(c.limits.final_error == Vec3<double>::Constant(1e-3));
  CHECK_FALSE(tracking_requirement(s, s.scenarios[1]).step_response);  // the uncertain trajectory moves
  study::Study loose = s;
  loose.controller.switching.phi *= 100.0;
  for (auto& o : loose.controller.fuzzy.output) o *= 0.1;
  loose.controller.switching.K *= 0.5;
  for (std::size_t k = 0; k < s.scenarios.size(); ++k) {
    const auto a = tracking_requirement(s, s.scenarios[k]), b = tracking_requirement(loose, loose.scenarios[k]);
    CHECK(a.limits.final_error == b.limits.final_error);
    CHECK(a.limits.settling_time == b.limits.settling_time);
    CHECK(a.limits.overshoot == b.limits.overshoot);
    CHECK(a.limits.peak_torque == b.limits.peak_torque);
  }
}

TEST_CASE("[[requirements.scenario]] overrides one scenario's keys, the omitted ones come from [requirements]",
          "[report]") {
  const study::Study s = study::parse_study(
      "[requirements]\nfinal_error = [0.002, 0.002, 0.002]\npeak_torque = [100.0, 200.0, 300.0]\n"
      "[[requirements.scenario]]\nname = \"uncertain\"\nfinal_error = [0.01, 0.02, 0.03]\n",
      "req.toml");
  const auto constant = tracking_requirement(s, s.scenarios[0]), uncertain = tracking_requirement(s, s.scenarios[1]);
  CHECK(constant.limits.final_error == Vec3<double>::Constant(0.002));
  CHECK(uncertain.limits.final_error == Vec3<double>(0.01, 0.02, 0.03));
  CHECK(uncertain.limits.peak_torque == Vec3<double>(100.0, 200.0, 300.0));  // inherited
  CHECK(study::parse_study(study::to_toml(s), "printed.toml") == s);
}
