// The enclosure of the differential inclusion |f_ext,i| ≤ W_i (enclose/sampled_enclosure.hpp, Force::Bound)
// against high-accuracy simulations of the same sampled-data loop driven by disturbance signals within the
// bound: piecewise constant at random switching times and bang-bang ones (seeded, replayable); their states
// and the controller's s and τ at every sample lie inside it. Each signal
// is constant over every RK4 substep (switching times on the substep grid), so the reference has no error
// from the signal's jumps.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <functional>

#include "common/rng.hpp"
#include "control/compute_control.hpp"
#include "control/trajectory.hpp"
#include "enclose/study_loop.hpp"
#include "simulation/run_scenario.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::enclose;

namespace {

constexpr double kInclusionTolerance = 1e-9;  // far above the references' own error (checked below), far below a miss
constexpr int kTicks = 100;                   // the signals' grid: Ts/100, on which they switch

LoopSpec inclusion_loop(double duration) {
  const study::Study s = study::default_study();
  LoopSpec loop = loop_spec(s, study::find_scenario(s, "uncertain"));
  loop.scenario.duration = duration;
  return loop;
}

// f_ext over tick n of the run (tick = Ts/kTicks; the signal is constant over it), from the controller's s at
// the sample. Called with non-decreasing n.
using Signal = std::function<Vec3<double>(long n, const Vec3<double>& s)>;

struct Trace {
  std::vector<Vec6<double>> x;    // at every sample
  std::vector<Vec3<double>> s;    // the controller's s at every sample but the last
  std::vector<Vec3<double>> tau;  // and its torque
};

// The sampled-data loop (torque held over the sample, the controller as the simulator runs it) by classical RK4
// at Ts/substeps, f_ext from `signal` at each substep's start tick (exact for substeps a multiple of kTicks;
// fewer substeps drive the loop with another signal within the bound).
Trace simulate_inclusion(const LoopSpec& loop, const Signal& signal, int substeps, long samples) {
  const control::Trajectory traj(loop.scenario.trajectory);
  const model::Model<double> nominal = control::nominal_model(loop.controller);
  Vec6<double> x;
  x << loop.scenario.q0, loop.scenario.qd0;
  const auto rhs = [&](const Vec6<double>& y, const Vec3<double>& tau, const Vec3<double>& f) {
    const Vec3<double> q = y.head<3>(), v = y.tail<3>();
    Vec6<double> d;
    d << v, loop.plant.acceleration(loop.plant.M(q), q, v, tau, f);  // eq. (1)
    return d;
  };
  Trace tr;
  tr.x.push_back(x);
  const double h = loop.sample_time / substeps;

  for (long k = 0; k < samples; ++k) {
    const control::Reference<double> ref = traj.at(static_cast<double>(k) * loop.sample_time);
    control::ControlOutput<double> out =
        control::compute_control(loop.controller, nominal, Vec3<double>(x.head<3>()), Vec3<double>(x.tail<3>()), ref);
    out.tau = out.tau.cwiseMax(-loop.torque_limit).cwiseMin(loop.torque_limit);
    tr.s.push_back(out.s);
    tr.tau.push_back(out.tau);
    for (int j = 0; j < substeps; ++j) {
      const Vec3<double> f = signal(k * kTicks + j * kTicks / substeps, out.s);
      const Vec6<double> k1 = rhs(x, out.tau, f), k2 = rhs(x + h / 2 * k1, out.tau, f);
      const Vec6<double> k3 = rhs(x + h / 2 * k2, out.tau, f), k4 = rhs(x + h * k3, out.tau, f);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    tr.x.push_back(x);
  }
  return tr;
}

// Signals within |f_i| ≤ W_i: constant corners; bang-bang on the sign of s (pushing it out, or in); random
// piecewise constant, per joint a value uniform in ±W (or a corner ±W) held for a random number of ticks
// (uniform in 1 .. 2·hold).
Signal constant_signal(const Vec3<double>& f) {
  return [f](long, const Vec3<double>&) { return f; };
}
Signal sign_of_s_signal(const Vec3<double>& w, double direction) {
  return [w, direction](long, const Vec3<double>& s) {
    Vec3<double> f;
    for (int i = 0; i < 3; ++i) f[i] = direction * w[i] * (s[i] >= 0 ? 1.0 : -1.0);
    return f;
  };
}
Signal random_signal(const Vec3<double>& w, std::uint64_t seed, long hold, bool bang_bang) {
  struct State {
    Rng rng;
    Vec3<double> f = Vec3<double>::Zero();
    Vec3<long> until = Vec3<long>::Constant(-1);  // the first tick of the next piece, per joint
  };
  auto st = std::make_shared<State>(State{Rng(seed)});
  return [w, hold, bang_bang, st](long n, const Vec3<double>&) {
    for (int i = 0; i < 3; ++i)
      while (n >= st->until[i]) {
        st->f[i] = bang_bang ? (st->rng.uniform() < 0.5 ? -w[i] : w[i]) : st->rng.uniform(-w[i], w[i]);
        st->until[i] = std::max(st->until[i], 0L) + 1 + static_cast<long>(st->rng.uniform() * 2 * hold);
      }
    return st->f;
  };
}

// The signals of the soundness checks, seeded: the 8 corners, bang-bang on s both ways, and `random` random
// ones (every other one bang-bang; holds of 10, 100 and 1000 ticks in turn).
std::vector<Signal> test_signals(const Vec3<double>& w, std::uint64_t seed, int random) {
  std::vector<Signal> signals;
  for (int c = 0; c < 8; ++c)
    signals.push_back(
        constant_signal(Vec3<double>((c & 1 ? 1 : -1) * w[0], (c & 2 ? 1 : -1) * w[1], (c & 4 ? 1 : -1) * w[2])));
  signals.push_back(sign_of_s_signal(w, 1.0));
  signals.push_back(sign_of_s_signal(w, -1.0));
  const long holds[3] = {10, 100, 1000};
  for (int r = 0; r < random; ++r)
    signals.push_back(random_signal(w, seed + static_cast<std::uint64_t>(r), holds[r % 3], r % 2 == 0));
  return signals;
}

// The largest distance by which a sample of `tr` lies outside `enc` (0: all inside), over the samples both have:
// the state, and the controller's s and τ relative to kOutputScale (the reference computes them in double from
// its state, whose error the law's gain K/φ multiplies).
constexpr double kOutputScale = 1e3;
double largest_miss(const EnclosureResult& enc, const Trace& tr) {
  const std::size_t n = std::min(enc.samples.size(), tr.x.size());
  const auto outside = [](const Interval& x, double v) { return std::max(x.lower() - v, v - x.upper()); };
  double miss = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    for (int i = 0; i < 6; ++i) miss = std::max(miss, outside(enc.samples[k].x[i], tr.x[k][i]));
    if (k < tr.s.size())
      for (int i = 0; i < 3; ++i)
        miss = std::max({miss, outside(enc.samples[k].s[i], tr.s[k][i]) / kOutputScale,
                         outside(enc.samples[k].tau[i], tr.tau[k][i]) / kOutputScale});
  }
  return miss;
}

EnclosureResult inclusion_enclosure(const LoopSpec& loop, const Vec3<double>& w) {
  EnclosureOptions o;
  o.force = EnclosureOptions::Force::Bound;
  o.disturbance_bound = w;
  return enclose_run(loop, o);
}

// The largest miss of `enc` over the runs of `signals` at Ts/substeps, to the last sample it reaches.
double largest_miss(const LoopSpec& loop, const EnclosureResult& enc, const std::vector<Signal>& signals,
                    int substeps) {
  double miss = 0.0;
  for (const Signal& sig : signals)
    miss = std::max(
        miss, largest_miss(enc, simulate_inclusion(loop, sig, substeps, static_cast<long>(enc.samples.size()) - 1)));
  return miss;
}

const Vec3<double> kBound(5.0, 10.0, 5.0);  // the uncertain scenario's |f_ext| ≤ W

}  // namespace

TEST_CASE("The reference of the inclusion checks is the simulator's RK4, and accurate", "[enclose]") {
  LoopSpec loop = inclusion_loop(0.2);
  loop.scenario.disturbance.kind = control::DisturbanceKind::None;
  sim::IntegratorConfig in;
  in.method = sim::Method::Rk4;
  in.rk4_substeps = kTicks;
  in.sample_time = loop.sample_time;
  const sim::SimulationResult sim =
      sim::run_scenario(loop.plant, loop.controller, loop.scenario, in, loop.torque_limit);
  REQUIRE(sim.ok());
  const Trace mine = simulate_inclusion(loop, constant_signal(Vec3<double>::Zero()), kTicks, 200);
  REQUIRE(mine.x.size() == sim.series.size());
  double apart = 0.0;
  for (std::size_t k = 0; k < mine.x.size(); ++k)
    for (int i = 0; i < 3; ++i)
      apart = std::max(
          {apart, std::abs(mine.x[k][i] - sim.series[k].q[i]), std::abs(mine.x[k][3 + i] - sim.series[k].qd[i])});
  CHECK(apart < 1e-11);
  // A switching signal at Ts/100 against the same signal at Ts/200: the reference's own error.
  const Trace coarse = simulate_inclusion(loop, random_signal(kBound, 3, 10, true), kTicks, 200);
  const Trace fine = simulate_inclusion(loop, random_signal(kBound, 3, 10, true), 2 * kTicks, 200);
  double self = 0.0;
  for (std::size_t k = 0; k < coarse.x.size(); ++k)
    self = std::max(self, (coarse.x[k] - fine.x[k]).cwiseAbs().maxCoeff());
  CHECK(self < 1e-11);
}

TEST_CASE("Runs driven by signals within the bound stay inside the enclosure of the inclusion", "[enclose]") {
  const LoopSpec loop = inclusion_loop(0.3);
  const EnclosureResult enc = inclusion_enclosure(loop, kBound);
  CHECK_FALSE(enc.complete);        // it stops in the reaching phase (docs/robustness.md)
  CHECK(enc.samples.size() > 140);  // not before 0.14 s
  const std::vector<Signal> signals = test_signals(kBound, 20261224, 14);
  CHECK(largest_miss(loop, enc, signals, kTicks) <= kInclusionTolerance);
  // The check can fail: the enclosure of the inclusion with half the bound misses the same runs (in 0.05 s).
  const LoopSpec shorter = inclusion_loop(0.05);
  const EnclosureResult half = inclusion_enclosure(shorter, kBound / 2);
  REQUIRE(half.complete);
  const double half_miss = largest_miss(shorter, half, signals, kTicks);
  INFO("the half bound's enclosure misses the runs by " << half_miss);
  CHECK(half_miss > 1e-4);
}

TEST_CASE("1000 runs driven by random signals within the bound stay inside the enclosure of the inclusion",
          "[enclose][long]") {
  const LoopSpec loop = inclusion_loop(0.3);
  const EnclosureResult enc = inclusion_enclosure(loop, kBound);
  CHECK(largest_miss(loop, enc, test_signals(kBound, 1000, 990), 2 * kTicks) <= kInclusionTolerance);
}

// At a hundredth of the bound the enclosure reaches the end of the run: across joint 3's layer edge at ≈ 2.1 s
// it takes the law's spread over the set as generators along the torque's columns (the factored form of
// enclose/sampled_enclosure.cpp), where the interval product stopped it at 2.227 s (docs/robustness.md).
TEST_CASE("Runs driven by signals within a hundredth of the bound stay inside its enclosure of the whole run",
          "[enclose][long]") {
  const LoopSpec loop = inclusion_loop(5.0);
  const Vec3<double> w = kBound / 100;
  const EnclosureResult enc = inclusion_enclosure(loop, w);
  INFO(enc.failure);
  REQUIRE(enc.complete);
  CHECK(largest_miss(loop, enc, test_signals(w, 20261225, 10), kTicks) <= kInclusionTolerance);
}

namespace {

// The hull of the runs of `signals` at every sample (an inner estimate of the reachable set) against the
// enclosure of the inclusion |f_i| ≤ w_i, printed at a few times.
void print_widths(const LoopSpec& loop, const Vec3<double>& w, const std::vector<double>& times) {
  const long n = static_cast<long>(std::lround(loop.scenario.duration / loop.sample_time));
  const std::vector<Signal> signals = test_signals(w, 1, 8);
  const auto size = static_cast<std::size_t>(n + 1);
  std::vector<Vec6<double>> lo(size, Vec6<double>::Constant(1e300)), hi(size, Vec6<double>::Constant(-1e300));
  std::vector<Vec3<double>> slo(size, Vec3<double>::Constant(1e300)), shi(size, Vec3<double>::Constant(-1e300));
  for (const Signal& sig : signals) {
    const Trace tr = simulate_inclusion(loop, sig, 10, n);
    for (std::size_t k = 0; k < tr.x.size(); ++k) {
      lo[k] = lo[k].cwiseMin(tr.x[k]);
      hi[k] = hi[k].cwiseMax(tr.x[k]);
    }
    for (std::size_t k = 0; k < tr.s.size(); ++k) {
      slo[k] = slo[k].cwiseMin(tr.s[k]);
      shi[k] = shi[k].cwiseMax(tr.s[k]);
    }
  }
  const EnclosureResult enc = inclusion_enclosure(loop, w);
  std::printf("W = [%g, %g, %g] enclosure: %s\n", w[0], w[1], w[2], enc.complete ? "complete" : enc.failure.c_str());
  for (double t : times) {
    const auto k = std::min(static_cast<std::size_t>(std::lround(t / loop.sample_time)), size - 2);
    std::printf("t=%.3f runs' hull widths:", t);
    for (int i = 0; i < 6; ++i) std::printf(" %.3g", hi[k][i] - lo[k][i]);
    std::printf(" s:");
    for (int i = 0; i < 3; ++i) std::printf(" %.3g", shi[k][i] - slo[k][i]);
    if (k < enc.samples.size()) {
      for (int i = 0; i < 6; ++i) {  // the runs' hull lies in the enclosure (RK4 at Ts/10: error ≪ 1e-7)
        CHECK(lo[k][i] >= enc.samples[k].x[i].lower() - 1e-7);
        CHECK(hi[k][i] <= enc.samples[k].x[i].upper() + 1e-7);
      }
      std::printf("  enclosure:");
      for (int i = 0; i < 6; ++i) std::printf(" %.3g", boost::numeric::width(enc.samples[k].x[i]));
      std::printf(" s:");
      for (int i = 0; i < 3; ++i) std::printf(" %.3g", boost::numeric::width(enc.samples[k].s[i]));
    }
    std::printf("\n");
  }
}

}  // namespace

// The diagnosis of the inclusion's enclosure, printed, with the runs' hull checked inside it (hidden: run with
// "[inclusion_widths]", ≈ 1.5 min): at W scaled by ε the reachable set scales by ε while the nonlinearity over it
// fades, so what still grows at small ε is the linear part of the method (the wrapping of the disturbance's effect),
// and what grows only at large ε is the Jacobian's radius over a wide set.
TEST_CASE("Widths of the reachable set under the bounded disturbance against its enclosure",
          "[.inclusion_widths][long]") {
  const LoopSpec loop = inclusion_loop(5.0);
  for (double eps : {1e-6, 1e-3, 1e-2, 0.1, 0.3, 1.0})
    print_widths(loop, eps * Vec3<double>(5.0, 10.0, 5.0),
                 {0.01, 0.05, 0.09, 0.1, 0.2, 0.3, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0});
}
