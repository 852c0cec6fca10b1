// Soundness of the run enclosures (enclose/sampled_enclosure.hpp): high-accuracy simulations of the same
// sampled-data loop (RK4 at Ts/substeps) from points of the initial box stay inside the enclosure at every
// sample, and so do simulations of plants anywhere in the parameter box and runs with a 20 ms sample (where
// the remainder weighs; its a-priori box checked directly); the negative control (the Taylor remainder
// dropped, the series cut at order 1) is caught by the same comparison; bad options are refused with the
// field named.
#include <catch2/catch.hpp>
#include <cmath>

#include "common/errors.hpp"
#include "common/rng.hpp"
#include "control/compute_control.hpp"
#include "control/trajectory.hpp"
#include "enclose/run_claims.hpp"
#include "enclose/sample_map.hpp"
#include "enclose/study_loop.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::enclose;

namespace {

// A run's agreement with the reference simulations is judged to this absolute tolerance: far above their own
// error (two references at Ts/100 and Ts/200 agree to < 1e-11, checked below), far below the negative
// control's miss.
constexpr double kReferenceTolerance = 1e-9;

LoopSpec loop_of(const std::string& scenario, double duration) {
  const study::Study s = study::default_study();
  LoopSpec loop = loop_spec(s, study::find_scenario(s, scenario));
  loop.scenario.duration = duration;
  return loop;
}

sim::SimulationResult reference_run(const LoopSpec& loop, const Vec3<double>& q0, const Vec3<double>& qd0,
                                    int substeps) {
  sim::Scenario sc = loop.scenario;
  sc.q0 = q0;
  sc.qd0 = qd0;
  sim::IntegratorConfig in;
  in.method = sim::Method::Rk4;
  in.rk4_substeps = substeps;
  in.sample_time = loop.sample_time;
  return sim::run_scenario(loop.plant, loop.controller, sc, in, loop.torque_limit);
}

// The largest distance by which a sample of the run lies outside the enclosure (0: all inside).
double largest_miss(const EnclosureResult& enc, const sim::SimulationResult& run) {
  REQUIRE(run.ok());
  const std::size_t n = std::min(enc.samples.size(), run.series.size());
  double miss = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    REQUIRE(enc.samples[k].t == run.series[k].t);
    for (int i = 0; i < 6; ++i) {
      const double v = i < 3 ? run.series[k].q[i] : run.series[k].qd[i - 3];
      const Interval& x = enc.samples[k].x[i];
      miss = std::max({miss, x.lower() - v, v - x.upper()});
    }
  }
  return miss;
}

// The same for the controller's s and τ at each sample (the simulator's are at the sampled state).
double largest_output_miss(const EnclosureResult& enc, const sim::SimulationResult& run) {
  REQUIRE(run.ok());
  const std::size_t n = std::min(enc.samples.size(), run.series.size());
  double miss = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    for (int i = 0; i < 3; ++i) {
      const Interval& s = enc.samples[k].s[i];
      const Interval& tau = enc.samples[k].tau[i];
      miss = std::max({miss, s.lower() - run.series[k].s[i], run.series[k].s[i] - s.upper(),
                       tau.lower() - run.series[k].tau[i], run.series[k].tau[i] - tau.upper()});
    }
  return miss;
}

// A start in the box q0 ± r, q̇0 ± r: uniform, or (corner) a random corner of it.
std::pair<Vec3<double>, Vec3<double>> start_in_box(const LoopSpec& loop, double r, Rng& rng, bool corner) {
  const auto draw = [&] { return corner ? (rng.uniform(0.0, 1.0) < 0.5 ? -r : r) : rng.uniform(-r, r); };
  Vec3<double> q0, qd0;
  for (int i = 0; i < 3; ++i) {
    q0[i] = loop.scenario.q0[i] + draw();
    qd0[i] = loop.scenario.qd0[i] + draw();
  }
  return {q0, qd0};
}

// The enclosure of `loop` from the box q0 ± r, q̇0 ± r, which reaches the end of the run.
EnclosureResult box_enclosure(const LoopSpec& loop, double r) {
  EnclosureOptions o;
  o.x0_radius = r;
  EnclosureResult enc = enclose_run(loop, o);
  REQUIRE(enc.complete);
  return enc;
}

// The largest misses of `enc` (state; s and τ) over `runs` simulations (RK4 at `substeps` per sample) from
// starts drawn from `seed` in the box q0 ± r, q̇0 ± r: uniform, or every other one a corner when `corners`.
std::pair<double, double> misses_from_box(const LoopSpec& loop, const EnclosureResult& enc, double r,
                                          std::uint64_t seed, int runs, int substeps, bool corners) {
  Rng rng(seed);
  double miss = 0.0, output_miss = 0.0;
  for (int run = 0; run < runs; ++run) {
    const auto [q0, qd0] = start_in_box(loop, r, rng, corners && run % 2 == 0);
    const sim::SimulationResult ref = reference_run(loop, q0, qd0, substeps);
    miss = std::max(miss, largest_miss(enc, ref));
    output_miss = std::max(output_miss, largest_output_miss(enc, ref));
  }
  return {miss, output_miss};
}

double largest_width(const EnclosureResult& enc) {
  double w = 0.0;
  for (const SampleEnclosure& s : enc.samples)
    for (int i = 0; i < 6; ++i) w = std::max(w, boost::numeric::width(s.x[i]));
  return w;
}

// The uncertain scenario over 0.1 s with a 20 ms sample, under its own noise or a 10 Hz sinusoid.
LoopSpec long_sample_loop(bool sinusoid) {
  LoopSpec loop = loop_of("uncertain", 0.1);
  loop.sample_time = 0.02;
  if (sinusoid) {
    loop.scenario.disturbance.kind = control::DisturbanceKind::Sinusoidal;
    loop.scenario.disturbance.amplitude = Vec3<double>(10.0, 20.0, 10.0);
    loop.scenario.disturbance.frequency = Vec3<double>::Constant(10.0);
  }
  return loop;
}

}  // namespace

TEST_CASE("The point enclosure of the constant run holds the high-accuracy simulation, and the cut series does not",
          "[enclose]") {
  const LoopSpec loop = loop_of("constant", 0.6);  // reaching, the layer entry of joint 1 (≈ 0.2 s)
  const EnclosureResult enc = enclose_run(loop, EnclosureOptions{});
  REQUIRE(enc.complete);
  CHECK(enc.samples.size() == 601);
  CHECK(largest_width(enc) < 1e-9);  // not vacuous
  const sim::SimulationResult ref = reference_run(loop, loop.scenario.q0, loop.scenario.qd0, 100);
  const sim::SimulationResult finer = reference_run(loop, loop.scenario.q0, loop.scenario.qd0, 200);
  REQUIRE(ref.series.size() == enc.samples.size());
  double self = 0.0;
  for (std::size_t k = 0; k < ref.series.size(); ++k)
    self = std::max(self, (ref.series[k].q - finer.series[k].q).cwiseAbs().maxCoeff());
  CHECK(self < 1e-11);
  CHECK(largest_miss(enc, ref) <= kReferenceTolerance);

  EnclosureOptions cut;
  cut.cut_order = 1;  // negative control: Euler taken as exact
  const EnclosureResult wrong = enclose_run(loop, cut);
  CHECK(largest_miss(wrong, ref) > 1e3 * kReferenceTolerance);
}

TEST_CASE("The box enclosure holds simulations from random points of the initial box", "[enclose]") {
  const LoopSpec loop = loop_of("constant", 0.4);
  const double r = 1e-5;
  const EnclosureResult enc = box_enclosure(loop, r);
  CHECK(misses_from_box(loop, enc, r, 20261224, 24, 50, false).first <= kReferenceTolerance);
  CHECK(largest_width(enc) < 1e-3);

  EnclosureOptions cut;
  cut.x0_radius = r;
  cut.cut_order = 1;
  const EnclosureResult wrong = enclose_run(loop, cut);
  CHECK(largest_miss(wrong, reference_run(loop, loop.scenario.q0, loop.scenario.qd0, 50)) > 1e3 * kReferenceTolerance);
}

TEST_CASE("Over a box the controller is enclosed in centred form: tighter than over the box, and sound", "[enclose]") {
  // ±1e-4 through joint 1's boundary-layer entry (≈ 0.21 s): s over the box would straddle the layer's edge.
  const LoopSpec loop = loop_of("constant", 0.24);
  const double r = 1e-4;
  const EnclosureResult enc = box_enclosure(loop, r);
  const auto [miss, output_miss] = misses_from_box(loop, enc, r, 20261224, 16, 50, true);
  CHECK(miss <= kReferenceTolerance);
  CHECK(output_miss <= kReferenceTolerance);
  // The same law over the sample's box: s_1 several times wider, straddling the edge where the centred form
  // is inside the layer.
  const control::ControlOutput<Interval> over_box = control::compute_control(
      loop.controller, control::nominal_model(loop.controller).cast<Interval>(),
      Vec3<Interval>(enc.samples[215].x.head<3>()), Vec3<Interval>(enc.samples[215].x.tail<3>()),
      control::Trajectory(loop.scenario.trajectory).at<Interval>(enc.samples[215].t));
  const double phi = loop.controller.switching.phi[0];
  CHECK(boost::numeric::width(over_box.s[0]) > 3 * boost::numeric::width(enc.samples[215].s[0]));
  CHECK(enc.samples[215].s[0].upper() < phi);
  // The output check can fail: s and τ taken at the centre only miss the runs from the box.
  EnclosureResult centre_only = enc;
  for (SampleEnclosure& x : centre_only.samples)
    for (int i = 0; i < 3; ++i) {
      x.s[i] = Interval(boost::numeric::median(x.s[i]));
      x.tau[i] = Interval(boost::numeric::median(x.tau[i]));
    }
  const sim::SimulationResult corner = reference_run(loop, loop.scenario.q0 + Vec3<double>::Constant(r),
                                                     loop.scenario.qd0 - Vec3<double>::Constant(r), 50);
  CHECK(largest_output_miss(centre_only, corner) > 1e3 * kReferenceTolerance);
}

TEST_CASE("The parameter-box enclosure holds simulations whose m1, m2, m3, Iz lie anywhere in the box", "[enclose]") {
  const LoopSpec loop = loop_of("constant", 0.3);
  const double d = 1e-4;
  EnclosureOptions o;
  o.parameter_deviation = d;
  const EnclosureResult enc = enclose_run(loop, o);
  REQUIRE(enc.complete);
  const EnclosureResult nominal_only = enclose_run(loop, EnclosureOptions{});
  // Deviations uniform in the box, every other run a corner (just inside: m_k (1 + δ_k) is rounded).
  Rng rng(20261225);
  double miss = 0.0, nominal_miss = 0.0;
  for (int run = 0; run < 12; ++run) {
    std::array<double, model::kDeviatedParameters> delta;
    for (double& x : delta) x = run % 2 == 0 ? (rng.uniform() < 0.5 ? -d : d) * (1 - 1e-9) : rng.uniform(-d, d);
    LoopSpec deviated = loop;
    deviated.plant = model::Model<double>(loop.plant.variant(), model::deviate(loop.plant.parameters(), delta));
    const sim::SimulationResult ref = reference_run(deviated, loop.scenario.q0, loop.scenario.qd0, 100);
    miss = std::max(miss, largest_miss(enc, ref));
    nominal_miss = std::max(nominal_miss, largest_miss(nominal_only, ref));
  }
  CHECK(miss <= kReferenceTolerance);
  // The check can fail: the runs leave the enclosure of the nominal plant (the deviations are really in it).
  CHECK(nominal_miss > 1e3 * kReferenceTolerance);
}

// A sample of 20 ms: the order-8 remainder, the a-priori box and the signal's series over the whole span then
// weigh in the enclosure (at 1 ms they sit far below round-off, where no simulation can see them). Two signals:
// the uncertain scenario's own band-limited noise, and a 10 Hz sinusoid whose derivatives make its variation
// over the sample count in the remainder.
TEST_CASE("With a 20 ms sample the Taylor remainder matters, and the enclosure still holds the simulation",
          "[enclose]") {
  for (const bool sinusoid : {false, true}) {
    const LoopSpec loop = long_sample_loop(sinusoid);
    INFO((sinusoid ? "10 Hz sinusoid" : "the scenario's noise"));
    EnclosureOptions o;
    o.force = EnclosureOptions::Force::Signal;
    const EnclosureResult enc = enclose_run(loop, o);
    REQUIRE(enc.complete);
    REQUIRE(enc.samples.size() == 6);
    const sim::SimulationResult ref = reference_run(loop, loop.scenario.q0, loop.scenario.qd0, 2000);
    const sim::SimulationResult finer = reference_run(loop, loop.scenario.q0, loop.scenario.qd0, 4000);
    double self = 0.0;
    for (std::size_t k = 0; k < ref.series.size(); ++k)
      self = std::max({self, (ref.series[k].q - finer.series[k].q).cwiseAbs().maxCoeff(),
                       (ref.series[k].qd - finer.series[k].qd).cwiseAbs().maxCoeff()});
    CHECK(self < 1e-13);               // measured: 9.1e-15 and 8.4e-15
    CHECK(largest_width(enc) < 1e-3);  // not vacuous; measured 2.1e-6 and 3.9e-4, the remainder's share
    // Far above the reference's error, far below what a wrong remainder moves: the signal's series taken at
    // the sample's start instead of over its span misses the sinusoid's run by 2.1e-6 (enclose/README.md).
    CHECK(largest_miss(enc, ref) <= 1e-12);
  }
}

// The a-priori box only bounds the remainder, so a wrong one hides from every run (enclose/README.md, the
// seeded bugs): checked here directly. The flow from x at t + j·Ts/10 (the image over a sample that long, the
// same torque held) meets the box at every j, and a box without the disturbance signal misses it.
TEST_CASE("The a-priori box of a 20 ms sample holds the flow over the whole sample, the signal's share included",
          "[enclose]") {
  const LoopSpec loop = long_sample_loop(true);
  EnclosureOptions o;
  o.force = EnclosureOptions::Force::Signal;
  EnclosureOptions unforced = o;
  unforced.force = EnclosureOptions::Force::None;
  const sim::SimulationResult run = reference_run(loop, loop.scenario.q0, loop.scenario.qd0, 2000);
  REQUIRE(run.ok());
  int apart = 0, apart_unforced = 0;
  for (const std::size_t k : {0, 2, 4}) {
    Vec6<double> x;
    x << run.series[k].q, run.series[k].qd;
    const double t = run.series[k].t;
    const IVec6 box = sample_map_apriori(loop, o, t, x), without = sample_map_apriori(loop, unforced, t, x);
    for (int j = 1; j <= 10; ++j) {
      LoopSpec part = loop;
      part.sample_time = loop.sample_time * j / 10;
      const IVec6 flow = sample_map_image(part, o, t, x, {});
      for (int i = 0; i < 6; ++i) {
        apart += boost::numeric::overlap(flow[i], box[i]) ? 0 : 1;
        apart_unforced += boost::numeric::overlap(flow[i], without[i]) ? 0 : 1;
      }
    }
    CHECK(boost::numeric::width(box[3]) < 1.0);  // not vacuous
  }
  CHECK(apart == 0);
  CHECK(apart_unforced > 0);
}

TEST_CASE("The uncertain run with its own disturbance signal is enclosed around the simulation", "[enclose]") {
  const LoopSpec loop = loop_of("uncertain", 0.3);
  EnclosureOptions o;
  o.force = EnclosureOptions::Force::Signal;
  const EnclosureResult enc = enclose_run(loop, o);
  REQUIRE(enc.complete);
  CHECK(largest_width(enc) < 1e-9);
  CHECK(largest_miss(enc, reference_run(loop, loop.scenario.q0, loop.scenario.qd0, 100)) <= kReferenceTolerance);
  // Without the disturbance the same enclosure misses the disturbed run: the signal is really in it.
  const EnclosureResult undisturbed = enclose_run(loop, EnclosureOptions{});
  CHECK(largest_miss(undisturbed, reference_run(loop, loop.scenario.q0, loop.scenario.qd0, 100)) >
        1e3 * kReferenceTolerance);
}

TEST_CASE("An enclosure that cannot close stops, says where, and certifies nothing", "[enclose]") {
  LoopSpec loop = loop_of("uncertain", 0.3);
  EnclosureOptions o;
  o.force = EnclosureOptions::Force::Bound;  // any f_ext within [5, 10, 5]: the set outgrows the boundary layer
  o.disturbance_bound = Vec3<double>(5.0, 10.0, 5.0);
  const EnclosureResult enc = enclose_run(loop, o);
  CHECK_FALSE(enc.complete);
  CHECK(enc.failed_sample > 0);
  CHECK(enc.failure.find("sample " + std::to_string(enc.failed_sample)) == 0);
  const std::vector<Evidence> ev = judge_enclosed_run(enc, loop, ClaimThresholds{}, SetToMeet{}, "scope");
  for (const Evidence& e : ev) CHECK(e.verdict != Verdict::Pass);
}

TEST_CASE("Certified Section 4 verdicts on the enclosed constant run", "[enclose]") {
  const LoopSpec loop = loop_of("constant", 1.0);
  const EnclosureResult enc = enclose_run(loop, EnclosureOptions{});
  REQUIRE(enc.complete);
  // Joint 1 settles at 0.651 s (the simulated metric): certified on both sides, so "< 0.5 s" is a certified FAIL.
  const Bracket b = settling_bracket(enc, loop, 0);
  CHECK(b.lo == Approx(0.651));
  CHECK(b.hi == Approx(0.651));
  const std::vector<Evidence> ev = judge_enclosed_run(enc, loop, ClaimThresholds{}, SetToMeet{}, "scope");
  const auto find = [&](const std::string& id) {
    for (const Evidence& e : ev)
      if (e.id == id) return e;
    FAIL("no " << id);
    return Evidence{};
  };
  CHECK(find("enclose.settling").verdict == Verdict::Fail);
  CHECK(find("enclose.settling").strength == Strength::Certified);
  CHECK(find("enclose.no_overshoot").verdict == Verdict::Pass);
  CHECK(find("enclose.run").verdict == Verdict::Pass);
  // With a limit the run meets, the same check passes; with a peak-torque limit below the run's, it fails.
  ClaimThresholds loose;
  loose.settling_limit = Vec3<double>::Constant(0.7);
  loose.peak_torque = Vec3<double>(1.0, 1e4, 1e4);
  const std::vector<Evidence> ev2 = judge_enclosed_run(enc, loop, loose, SetToMeet{}, "scope");
  for (const Evidence& e : ev2) {
    if (e.id == "enclose.peak_torque") CHECK(e.verdict == Verdict::Fail);
    // Joints 2 and 3 have not settled when this 1 s run ends: certified not settled within 0.7 s.
    if (e.id == "enclose.settling") CHECK(e.verdict == Verdict::Fail);
  }
  // meets_set without a certified set: INCONCLUSIVE, never PASS.
  CHECK(find("enclose.meets_set").verdict == Verdict::Inconclusive);
}

TEST_CASE("Enclosure options out of range are refused naming the field", "[enclose]") {
  const LoopSpec loop = loop_of("constant", 0.01);
  const auto refused = [&](EnclosureOptions o, const std::string& field) {
    try {
      (void)enclose_run(loop, o);
    } catch (const InputError& e) {
      CHECK(e.field() == field);
      return;
    }
    FAIL("accepted a bad " << field);
  };
  EnclosureOptions o;
  o.x0_radius = -1.0;
  refused(o, "x0_radius");
  o = {};
  o.parameter_deviation = 1.0;
  refused(o, "parameter_deviation");
  o = {};
  o.disturbance_bound[1] = std::numeric_limits<double>::quiet_NaN();
  refused(o, "disturbance_bound[1]");
  LoopSpec stepped = loop;
  stepped.scenario.disturbance.kind = control::DisturbanceKind::Step;
  o = {};
  o.force = EnclosureOptions::Force::Signal;
  try {
    (void)enclose_run(stepped, o);
    FAIL("a step signal was accepted");
  } catch (const InputError& e) {
    CHECK(e.field() == "scenarios.disturbance.kind");
  }
}

TEST_CASE("1000 simulations from the initial box stay inside the enclosure of the whole constant run",
          "[enclose][long]") {
  const LoopSpec loop = loop_of("constant", 5.0);
  const double r = 1e-5;
  const EnclosureResult enc = box_enclosure(loop, r);
  // The corners of the box half of the time: where the enclosure is tightest against the runs.
  CHECK(misses_from_box(loop, enc, r, 1000, 1000, 20, true).first <= kReferenceTolerance);
}

// The widest initial box whose enclosure reaches the end (the law's derivatives in centred form and along the
// set's basis: enclose/README.md): through joint 1's and joint 3's layer entries (0.2 s, 2.05 s).
TEST_CASE("Simulations from the ±1e-4 initial box stay inside the enclosure of the whole constant run",
          "[enclose][long]") {
  const LoopSpec loop = loop_of("constant", 5.0);
  const double r = 1e-4;
  const EnclosureResult enc = box_enclosure(loop, r);
  REQUIRE(enc.complete);
  const auto [miss, output_miss] = misses_from_box(loop, enc, r, 1001, 200, 20, true);
  CHECK(miss <= kReferenceTolerance);
  CHECK(output_miss <= kReferenceTolerance);
}
