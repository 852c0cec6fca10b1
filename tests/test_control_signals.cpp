// Desired trajectories (analytic derivatives, stated bounds, determinism) and disturbances (bounds).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "common/rng.hpp"
#include "control/disturbance.hpp"
#include "control/sum_of_sines.hpp"
#include "control/trajectory.hpp"

using namespace afsmc;
using namespace afsmc::control;

namespace {

TrajectoryConfig trajectory(TrajectoryKind k) {
  TrajectoryConfig c;
  c.kind = k;
  return c;
}

// Central differences of q_d and q̇_d against the analytic q̇_d, q̈_d; returns the worst mismatch.
double derivative_mismatch(const Trajectory& tr, double t0, double t1) {
  double worst = 0.0;
  const double h = 1e-5;
  for (double t = t0; t < t1; t += 0.0137) {
    const Reference<double> r = tr.at(t), rp = tr.at(t + h), rm = tr.at(t - h);
    worst = std::max(worst, ((rp.q - rm.q) / (2 * h) - r.qd).cwiseAbs().maxCoeff());
    worst = std::max(worst, ((rp.qd - rm.qd) / (2 * h) - r.qdd).cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace

TEST_CASE("constant trajectory is Section 4's target at rest") {
  const Reference<double> r = desired(trajectory(TrajectoryKind::Constant), 0.7);
  CHECK(r.q[0] == Approx(std::numbers::pi / 3));
  CHECK(r.q[1] == Approx(std::numbers::pi / 2));
  CHECK(r.q[2] == Approx(std::numbers::pi));
  CHECK(r.qd.norm() == 0.0);
  CHECK(r.qdd.norm() == 0.0);
  CHECK(qdd_bound(trajectory(TrajectoryKind::Constant), 0) == 0.0);
}

TEST_CASE("quintic: endpoints at rest, holds the target, midpoint halfway") {
  TrajectoryConfig c = trajectory(TrajectoryKind::Quintic);
  c.duration = 2.0;
  const Trajectory tr(c);
  const Reference<double> a = tr.at(0.0), mid = tr.at(1.0), b = tr.at(2.0), late = tr.at(5.0), early = tr.at(-1.0);
  CHECK((a.q - c.start).norm() < 1e-15);
  CHECK((b.q - c.target).norm() < 1e-12);
  CHECK((late.q - c.target).norm() < 1e-12);
  CHECK((early.q - c.start).norm() < 1e-15);
  CHECK(a.qd.norm() == 0.0);
  CHECK(b.qdd.norm() < 1e-12);
  CHECK(late.qd.norm() == 0.0);
  CHECK((mid.q - 0.5 * (c.start + c.target)).norm() < 1e-12);
  // Peak speed 15/8·Δ/T at the midpoint.
  CHECK(mid.qd[2] == Approx(15.0 / 8.0 * (c.target[2] - c.start[2]) / 2.0));
  CHECK(derivative_mismatch(tr, 0.01, 1.99) < 1e-5);
}

TEST_CASE("every trajectory's derivatives are the analytic ones") {
  for (auto k : {TrajectoryKind::Quintic, TrajectoryKind::Sinusoidal, TrajectoryKind::Uncertain}) {
    const Trajectory tr(trajectory(k));
    INFO("kind " << static_cast<int>(k));
    CHECK(derivative_mismatch(tr, 0.005, 0.995) < 1e-5);
    if (k != TrajectoryKind::Quintic) CHECK(derivative_mismatch(tr, 1.0, 6.0) < 1e-5);
  }
}

TEST_CASE("stated bounds of q̇_d and q̈_d hold, and are not loose for the exact kinds") {
  for (auto k : {TrajectoryKind::Quintic, TrajectoryKind::Sinusoidal, TrajectoryKind::Uncertain}) {
    TrajectoryConfig c = trajectory(k);
    c.components = 8;
    const Trajectory tr(c);
    Vec3<double> max_qd = Vec3<double>::Zero(), max_qdd = Vec3<double>::Zero();
    for (double t = 0.0; t < 20.0; t += 1e-3) {
      const Reference<double> r = tr.at(t);
      max_qd = max_qd.cwiseMax(r.qd.cwiseAbs());
      max_qdd = max_qdd.cwiseMax(r.qdd.cwiseAbs());
    }
    for (int i = 0; i < 3; ++i) {
      INFO("kind " << static_cast<int>(k) << " joint " << i << " max |qdd| " << max_qdd[i] << " bound "
                   << tr.qdd_bound(i));
      CHECK(max_qd[i] <= tr.qd_bound(i) * (1 + 1e-12));
      CHECK(max_qdd[i] <= tr.qdd_bound(i) * (1 + 1e-12));
      CHECK(tr.qdd_bound(i) == qdd_bound(c, i));
      if (k != TrajectoryKind::Uncertain) {  // exact suprema: attained up to the sampling step
        CHECK(max_qd[i] >= 0.999 * tr.qd_bound(i));
        CHECK(max_qdd[i] >= 0.999 * tr.qdd_bound(i));
      } else {
        CHECK(max_qdd[i] > tr.qdd_bound(i) / 4);  // the sum bound is not absurdly loose
      }
    }
  }
}

TEST_CASE("uncertain trajectory: seeded, bounded perturbation, frequencies within the band") {
  TrajectoryConfig c = trajectory(TrajectoryKind::Uncertain);
  const Trajectory a(c), b(c);
  c.seed = 2;
  const Trajectory other(c);
  CHECK(a.at(1.234).q == b.at(1.234).q);      // same seed, same numbers
  CHECK(a.at(1.234).q != other.at(1.234).q);  // another seed, another path
  const TrajectoryConfig sin_c = trajectory(TrajectoryKind::Sinusoidal);
  for (int i = 0; i < 3; ++i) {
    double sum = 0.0;
    REQUIRE(a.perturbation(i).size() == static_cast<std::size_t>(c.components));
    for (const Sinusoid& s : a.perturbation(i)) {
      sum += s.amplitude;
      CHECK(s.omega <= 2 * std::numbers::pi * c.perturbation_bandwidth);
    }
    CHECK(sum == Approx(c.perturbation_amplitude[i]));
    double worst = 0.0;
    for (double t = 0.0; t < 30.0; t += 0.01) worst = std::max(worst, std::abs(a.at(t).q[i] - desired(sin_c, t).q[i]));
    CHECK(worst <= c.perturbation_amplitude[i]);
    CHECK(worst > 0.3 * c.perturbation_amplitude[i]);  // a real perturbation, not zero
  }
}

TEST_CASE("disturbances stay within their stated bound, which each kind reaches or approaches") {
  for (auto k : {DisturbanceKind::None, DisturbanceKind::Constant, DisturbanceKind::Sinusoidal, DisturbanceKind::Noise,
                 DisturbanceKind::Step}) {
    DisturbanceConfig c;
    c.kind = k;
    const Disturbance d(c);
    const Vec3<double> bound = disturbance_bound(c);
    Vec3<double> seen = Vec3<double>::Zero();
    const Vec3<double> q(0.1, 0.2, 0.3), qd(0.0, 0.0, 0.0);
    for (double t = 0.0; t < 60.0; t += 1e-3) seen = seen.cwiseMax(d.at(t, q, qd).cwiseAbs());
    INFO("kind " << static_cast<int>(k));
    for (int i = 0; i < 3; ++i) {
      CHECK(seen[i] <= bound[i] * (1 + 1e-12));
      if (k == DisturbanceKind::None) CHECK(bound[i] == 0.0);
      else if (k == DisturbanceKind::Noise) CHECK(seen[i] > 0.4 * bound[i]);
      else CHECK(seen[i] >= 0.999 * bound[i]);
    }
  }
}

TEST_CASE("disturbance kinds: step switches on at step_time, noise is seeded and band-limited") {
  DisturbanceConfig c;
  c.kind = DisturbanceKind::Step;
  c.step_time = 1.5;
  const Vec3<double> z = Vec3<double>::Zero();
  CHECK(disturbance(c, 1.499, z, z).norm() == 0.0);
  CHECK(disturbance(c, 1.5, z, z) == c.amplitude);
  c.kind = DisturbanceKind::Sinusoidal;
  CHECK(disturbance(c, 0.25, z, z)[1] == Approx(c.amplitude[1] * std::sin(2 * std::numbers::pi * 0.25)));
  c.kind = DisturbanceKind::Noise;
  const Disturbance a(c), b(c);
  CHECK(a.at(3.21, z, z) == b.at(3.21, z, z));
  c.seed = 9;
  CHECK(Disturbance(c).at(3.21, z, z) != a.at(3.21, z, z));
  for (int i = 0; i < 3; ++i)
    for (const Sinusoid& s : a.components(i)) CHECK(s.omega <= 2 * std::numbers::pi * c.bandwidth);
}

namespace {
// Seeded terms with the noise's shapes: amplitudes of either sign, frequencies up to 50 Hz, any phase.
std::vector<Sinusoid> random_terms(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Sinusoid> terms(n);
  for (Sinusoid& s : terms) {
    s.amplitude = rng.uniform(-3.0, 3.0);
    s.omega = 2 * std::numbers::pi * rng.uniform(0.0, 50.0);
    s.phase = rng.uniform(0.0, 2 * std::numbers::pi);
  }
  return terms;
}

double plain_sum(const std::vector<Sinusoid>& terms, double t) {
  double f = 0.0;
  for (const Sinusoid& s : terms) f += s.amplitude * std::sin(s.omega * t + s.phase);
  return f;
}
}  // namespace

TEST_CASE("the noise's sum of sines equals libm's to the sines' stated error (3.5 ulp of each term)") {
  // Even and odd counts: the pairs and the lone last term; times up to 600 s (arguments to ~2e5 rad).
  for (std::size_t n : {0u, 1u, 2u, 3u, 16u, 17u}) {
    const std::vector<Sinusoid> terms = random_terms(n, 40 + n);
    double weight = 0.0;
    for (const Sinusoid& s : terms) weight += std::abs(s.amplitude);
    const SumOfSines sum(terms);
    double worst = 0.0;
    for (double t = 0.0; t < 600.0; t += 0.0371) worst = std::max(worst, std::abs(sum.at(t) - plain_sum(terms, t)));
    INFO(n << " terms: worst |difference| " << worst << ", weight " << weight);
    // 3.5 ulp (SLEEF) + 1 ulp (libm) of |sin| ≤ 1 per term, and the partial sums' roundings that follow.
    CHECK(worst <= 8 * std::numeric_limits<double>::epsilon() * weight);
    if (n == 0) CHECK(sum.at(1.0) == 0.0);
  }
}

TEST_CASE("the sum of sines gives SLEEF's portable kernel's bits on the SSE2 and the AVX kernel") {
  // 1 to 7 terms: every tail of the two- and four-lane loops; 16: the default noise; 64 and more: at()'s
  // chunks of 64 terms.
  for (std::size_t n : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 16u, 64u, 130u}) {
    const std::vector<Sinusoid> terms = random_terms(n, 7 * n);
    const SumOfSines sum(terms);
    long differing_at = 0, differing_sse2 = 0;
    for (double t = 0.0; t < 60.0; t += 0.0013) {
      const double portable = sum.at_portable(t);
      differing_at += sum.at(t) != portable;
      differing_sse2 += sum.at_sse2(t) != portable;
    }
    INFO(n << " terms; at() takes the " << (sum.uses_avx() ? "AVX" : "SSE2") << " kernel");
    CHECK(differing_at == 0);
    CHECK(differing_sse2 == 0);
  }
#if defined(__x86_64__)
  // On the machines this project runs on, the AVX kernel is the one under test above.
  CHECK(SumOfSines(std::vector<Sinusoid>{}).uses_avx() == static_cast<bool>(__builtin_cpu_supports("avx")));
#endif
}

TEST_CASE("the noise disturbance is the sum of its drawn components at every time") {
  DisturbanceConfig c;
  c.kind = DisturbanceKind::Noise;
  const Disturbance d(c);
  const Vec3<double> z = Vec3<double>::Zero();
  double worst = 0.0;
  for (double t = 0.0; t < 10.0; t += 0.0007) {
    const Vec3<double> f = d.at(t, z, z);
    for (int i = 0; i < 3; ++i)  // each joint's terms sum to |amplitude_i| in absolute value
      worst = std::max(worst, std::abs(f[i] - plain_sum(d.components(i), t)) / std::abs(c.amplitude[i]));
  }
  CHECK(worst <= 8 * std::numeric_limits<double>::epsilon());
}
