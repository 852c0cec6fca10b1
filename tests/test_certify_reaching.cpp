// The trajectory certificates (certify/reaching.hpp): the structured ṡ equals the closed loop's, the
// invariance certificate holds on the default study and fails with a counterexample on a face for a K too
// small, entry times, and the settling bound never below the simulated settling time from states in B.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

#include "campaign/study_systems.hpp"
#include "certify/certificate_registry.hpp"
#include "certify/entry_time.hpp"
#include "certify/problems_reaching.hpp"
#include "certify/reaching.hpp"
#include "certify/region_enclosure.hpp"
#include "certify/sliding_rate.hpp"
#include "common/rng.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::certify;

namespace {

study::Study default_study() { return study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/default.toml"); }
CertifyConfig small_budget(long boxes = 4000) {
  CertifyConfig c;
  c.max_boxes = boxes;
  c.threads = 2;
  return c;
}

// ė_i with s_i(e_i, ė_i) = s by bisection over ±bound (s_i is increasing in ė_i on B: ∂s/∂ė = 1 + e ∂λ/∂ė).
Vec3<double> error_rate_for(const control::ControllerConfig& c, const Vec3<double>& e, const Vec3<double>& s,
                            const Vec3<double>& bound) {
  Vec3<double> lo = -bound, hi = bound;
  for (int it = 0; it < 100; ++it) {
    const Vec3<double> mid = 0.5 * (lo + hi);
    const Vec3<double> sm = control::sliding_surface(e, mid, control::controller_lambda(c, e, mid));
    for (int i = 0; i < 3; ++i) (sm[i] < s[i] ? lo[i] : hi[i]) = mid[i];
  }
  return 0.5 * (lo + hi);
}

sim::Scenario at_rest_target(const Vec3<double>& target, const Vec3<double>& q0, const Vec3<double>& qd0,
                             double duration) {
  sim::Scenario sc;
  sc.name = "in_set";
  sc.duration = duration;
  sc.q0 = q0;
  sc.qd0 = qd0;
  sc.trajectory.kind = control::TrajectoryKind::Constant;
  sc.trajectory.target = target;
  sc.disturbance.kind = control::DisturbanceKind::None;
  return sc;
}

// The simulated settling time on the sample grid, as a lower bound of the true one: the last sample time
// with some |e_i| > band_i (0 if none; +inf if the last sample is outside). The first sample inside for good
// may come up to Ts after the true crossing, which a continuous-time bound need not cover.
double simulated_settling(const std::vector<sim::Sample>& series, const Vec3<double>& band) {
  std::size_t k = series.size();
  while (k > 0 && (series[k - 1].e.cwiseAbs().array() <= band.array()).all()) --k;
  if (k == series.size()) return std::numeric_limits<double>::infinity();
  return k == 0 ? 0.0 : series[k - 1].t;
}

sim::Sample sample_at(double t, const Vec3<double>& e, const Vec3<double>& s) {
  sim::Sample x;
  x.t = t;
  x.e = e;
  x.s = s;
  return x;
}

}  // namespace

TEST_CASE("explore: the trajectory certificates of the default study", "[.explore][long]") {
  const study::Study s = default_study();
  const TrajectorySets r = certify_trajectory_sets(campaign::proof_system(s), s.certify,
                                                   [](const std::string& m) { std::cerr << m << "\n"; });
  for (const Evidence& e : r.evidence) {
    std::cerr << e.id << ": " << to_string(e.verdict) << " " << to_string(e.strength) << " worst " << e.worst << "\n";
    for (const auto& n : e.notes) std::cerr << "  " << n << "\n";
    for (const auto& n : e.solver_status) std::cerr << "  " << n << "\n";
  }
}

TEST_CASE("the structured sdot equals the closed loop's (dual numbers) in double", "[certify][reaching]") {
  const proofs::ProofSystem sys = campaign::proof_system(default_study());
  REQUIRE(structured_rate_applies(sys));
  const Box box = set_box(sys.controller, sys.region, scaled_set(sys.controller, 1.4));
  Rng rng(5);
  for (int k = 0; k < 500; ++k) {
    std::vector<double> x(kVars);
    for (int j = 0; j < kVars; ++j) x[j] = rng.uniform(box.lo[j], box.hi[j]);
    const auto p = proofs::unpack_point(x);
    const SlidingRate<double> r = sliding_rate(sys, p);
    const proofs::ClosedLoopPoint<double> c = proofs::closed_loop(sys, p);
    REQUIRE(r.ok);
    REQUIRE(c.ok);
    for (int i = 0; i < 3; ++i) {
      CHECK(r.s[i] == Approx(c.u.s[i]).margin(1e-12));
      CHECK(r.sdot[i] == Approx(c.sdot_true[i]).epsilon(1e-9).margin(1e-9));
    }
  }
}

TEST_CASE("R.invariant is certified on the default study and fails on a face for a K too small",
          "[certify][reaching]") {
  const study::Study s = default_study();
  proofs::ProofSystem sys = campaign::proof_system(s);
  const TrajectorySet set = scaled_set(sys.controller, 1.0);
  const Evidence ok = invariance_certificate(sys, small_budget(), set);
  CHECK(ok.verdict == Verdict::Pass);
  CHECK(ok.strength == Strength::Certified);
  // K1 = 0.001: joint 1's switching cannot dominate lambdadot_1 e_1, so the field leaves B through |s_1| = sigma_1.
  sys.controller.switching.K[0] = 0.001;
  const Evidence bad = invariance_certificate(sys, small_budget(), set);
  REQUIRE(bad.verdict == Verdict::Fail);
  REQUIRE(bad.counterexample.count("face") == 1);
  CHECK(bad.counterexample.at("face") == std::vector<double>{1.0, 1.0});  // joint 1, an s-face
  const std::vector<double>& e = bad.counterexample.at("e");
  const std::vector<double>& ed = bad.counterexample.at("ed");
  const Vec3<double> ev(e[0], e[1], e[2]), edv(ed[0], ed[1], ed[2]);
  const Vec3<double> sv = control::sliding_surface(ev, edv, control::controller_lambda(sys.controller, ev, edv));
  CHECK(std::abs(sv[0]) == Approx(set.sigma[0]).epsilon(1e-9));  // on the face
  CHECK(std::abs(ev[0]) <= set.epsilon[0]);
  CHECK(bad.worst >= 0.0);  // s_1 sdot_1 / |s_1| >= 0 there: outward
}

TEST_CASE("entry_time: 0 from inside, the first time of the final stay, NaN when the run ends outside",
          "[certify][reaching]") {
  TrajectorySet b;
  b.epsilon = Vec3<double>::Constant(0.1);
  b.sigma = Vec3<double>::Constant(0.2);
  const Vec3<double> in = Vec3<double>::Constant(0.05), out(0.05, 0.25, 0.05);  // outside as e and as s
  CHECK(entry_time({sample_at(0.0, in, in), sample_at(0.1, in, in)}, b) == 0.0);
  CHECK(entry_time({sample_at(0.0, out, in), sample_at(0.1, in, in), sample_at(0.2, in, out), sample_at(0.3, in, in)},
                   b) == 0.3);
  CHECK(std::isnan(entry_time({sample_at(0.0, in, in), sample_at(0.1, out, in)}, b)));
  CHECK(std::isnan(entry_time({}, b)));
}

TEST_CASE("settling bound >= simulated settling time, and runs stay in B, from random states in B (rapidcheck)",
          "[certify][reaching]") {
  study::Study st = default_study();
  const proofs::ProofSystem sys = campaign::proof_system(st);
  const TrajectorySet set = scaled_set(sys.controller, largest_scale(sys.controller, sys.region));
  REQUIRE(invariance_certificate(sys, small_budget(), set).verdict == Verdict::Pass);
  // η over B with a small budget: weaker lower bounds are still bounds.
  SettlingInputs in;
  in.phi = sys.controller.switching.phi;
  in.lambda_lo = lambda_range(sys.controller).lo;
  const Box box = set_box(sys.controller, sys.region, set);
  // η_i ≥ ½ of the attained value, proven (cheaper than a tight bracket; a weaker η only raises the bound).
  Budget b;
  b.max_boxes = 200;
  b.threads = 2;
  for (int i = 0; i < 3; ++i) {
    const Problem p = sliding_rate_problem(sys, i, box, in.phi[i], false);
    const double attained = bracket_sup(p, 0.01, b).attained;
    b.max_boxes = 4000;
    const Result r = prove_below(p, 0.5 * attained, b);
    REQUIRE(r.outcome == Outcome::Certified);
    in.eta[i] = -0.5 * attained;
    b.max_boxes = 200;
  }
  REQUIRE(in.eta.minCoeff() > 0);
  const Vec3<double> band = 2.0 * in.phi.cwiseQuotient(in.lambda_lo);
  const Vec3<double> target = 0.5 * (sys.region.q_lo + sys.region.q_hi);
  st.integrator.mode = sim::Mode::Continuous;  // the certificates are continuous-time statements
  const Vec3<double> ed_bound = error_rate_bound(sys.controller, set);
  rc::prop("from (e0, s0) in B", [&] {
    Vec3<double> e0, s0;
    for (int i = 0; i < 3; ++i) {
      // Up to the faces (0.9999: the bisection for ė0 must not round s0 out of B).
      e0[i] = 0.9999 * set.epsilon[i] * (*rc::gen::inRange(-1000, 1001)) / 1000.0;
      s0[i] = 0.9999 * set.sigma[i] * (*rc::gen::inRange(-1000, 1001)) / 1000.0;
    }
    const Vec3<double> ed0 = error_rate_for(sys.controller, e0, s0, ed_bound);
    const double bound = settling_time_bound(in, e0, s0, band);
    RC_ASSERT(std::isfinite(bound));
    sim::SimulationResult run = sim::run_scenario(
        sys.plant, sys.controller, at_rest_target(target, target - e0, -ed0, bound + 0.1), st.integrator);
    RC_ASSERT(run.ok());
    RC_ASSERT(entry_time(run.series, set) == 0.0);  // B is invariant along the run
    const double simulated = simulated_settling(run.series, band);
    RC_LOG() << "bound " << bound << " s, simulated " << simulated << " s\n";
    RC_ASSERT(simulated <= bound);
  });
}

TEST_CASE("explore: entry times of the study's scenarios into B at the largest scale", "[.explore][long]") {
  const study::Study s = default_study();
  const proofs::ProofSystem sys = campaign::proof_system(s);
  const TrajectorySet set = scaled_set(sys.controller, largest_scale(sys.controller, sys.region));
  for (const sim::Scenario& sc : s.scenarios) {
    const sim::SimulationResult run = sim::run_scenario(sys.plant, sys.controller, sc, s.integrator);
    std::cerr << sc.name << ": entry time " << entry_time(run.series, set) << " s (run " << run.end_time << " s)\n";
  }
}

TEST_CASE("the trajectory certificates are INCONCLUSIVE, not run, without a boundary layer", "[certify][reaching]") {
  study::Study s = default_study();
  s.controller.switching.kind = control::Switching::Sign;
  const TrajectorySets r = certify_trajectory_sets(campaign::proof_system(s), small_budget());
  REQUIRE(r.evidence.size() ==
          certificate_ids(CertificateFamily::Trajectory).size());  // R.reaching, R.invariant, R.settling, R.sampled
  for (const Evidence& e : r.evidence) CHECK(e.verdict == Verdict::Inconclusive);
  CHECK_FALSE(r.set_certified);
}
