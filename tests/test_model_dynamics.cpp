// The model: values of both variants, scalar types, and the structural checks (each shown to pass on
// the consistent model and to fail where it must).
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <bit>
#include <cstdint>
#include <iomanip>

#include "common/errors.hpp"
#include "common/rng.hpp"
#include "model/structural_checks.hpp"

using namespace afsmc;
using namespace afsmc::model;

namespace {
const Parameters<double> kPaper{};
const Model<double> kLagrangian(Variant::Lagrangian, kPaper);
const Model<double> kPrinted(Variant::Printed, kPaper);
const SampleSpec kSpec{512, 3};

const Evidence& find(const std::vector<Evidence>& ev, const std::string& id) {
  for (const auto& e : ev)
    if (e.id == id) return e;
  throw std::runtime_error("no evidence " + id);
}
}  // namespace

TEST_CASE("printed eq. (2) coefficients at a hand-computed state", "[model]") {
  // θ1 = π/6: sin = 1/2, cos = √3/2; q3 = 2.
  const double s = 0.5, c = std::sqrt(3.0) / 2.0, q3 = 2.0;
  const double m1 = kPaper.m1, m2 = kPaper.m2, m3 = kPaper.m3;
  const Vec3<double> q(M_PI / 6.0, 0.7, q3);
  const Mat3<double> A = kPrinted.M(q);
  CHECK(A(0, 0) == Approx((4 * m1 * s - 4 * m2 * c) * q3 + 1.0));
  CHECK(A(0, 2) == Approx((m1 + m2) * s * c * q3));
  CHECK(A(1, 1) == Approx(m3));
  CHECK(A(2, 0) == Approx(m1 * s * c));
  CHECK(A(2, 2) == Approx(2 * (m1 * s + m2 * c)));
  CHECK(A(0, 1) == 0.0);
  CHECK(A(1, 0) == 0.0);
  CHECK(A(1, 2) == 0.0);
  CHECK(A(2, 1) == 0.0);
  // Velocity terms with θ̇1 = 1, q̇2 = 2, q̇3 = 3:
  // B[θ̇1², q̇2², q̇3²] = B[1, 4, 9], C[θ̇1q̇2, θ̇1q̇3, q̇2q̇3] = C[2, 3, 6].
  const Vec3<double> qd(1.0, 2.0, 3.0);
  const Vec3<double> h = kPrinted.h(q, qd);
  CHECK(h[0] == Approx((m1 * s - 4 * m2 * c) * q3 * 1.0 + (-m1 * c + m2 * s) * 9.0 - (m1 + m2) * s * c * q3 * 3.0));
  CHECK(h[1] == Approx(0.0).margin(1e-12));
  CHECK(h[2] == Approx(2 * q3 * (m1 * s - m2 * c) * 1.0 - (m1 + m2) * s * c * 3.0));
  CHECK(kPrinted.G(q)[1] == Approx(9.8 * (m2 + m3)));
}

TEST_CASE("lagrangian model matches the consistent-model note", "[model]") {
  Parameters<double> p = kPaper;
  p.c3 = 0.1;
  const Model<double> m(Variant::Lagrangian, p);
  const Vec3<double> q(0.3, 0.5, 1.2), qd(0.7, -0.2, 0.4);
  const double r = 1.3;
  CHECK(m.M(q)(0, 0) == Approx(1.0 + p.m3 * r * r));
  CHECK(m.M(q)(1, 1) == Approx(p.m2 + p.m3));
  CHECK(m.M(q)(2, 2) == Approx(p.m3));
  const Vec3<double> h = m.h(q, qd);
  CHECK(h[0] == Approx(2 * p.m3 * r * qd[2] * qd[0]));
  CHECK(h[1] == Approx(0.0).margin(1e-15));
  CHECK(h[2] == Approx(-p.m3 * r * qd[0] * qd[0]));
  CHECK(m.Mdot(q, qd)(0, 0) == Approx(2 * p.m3 * r * qd[2]));
  CHECK(m.Mdot(q, qd).cwiseAbs().sum() == Approx(std::abs(2 * p.m3 * r * qd[2])));
}

TEST_CASE("AutoDiff gradient of M11 agrees with central differences", "[model][autodiff]") {
  for (const auto* m : {&kPrinted, &kLagrangian}) {
    const Vec3<double> q(0.4, 0.3, 1.1);
    const auto ad = m->cast<AutoDiff>();
    Vec3<AutoDiff> qa;
    for (int i = 0; i < 3; ++i) qa[i] = make_variable(q[i], i);
    const AutoDiff m11 = ad.M(qa)(0, 0);
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-6;
      Vec3<double> qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      const double fd = (m->M(qp)(0, 0) - m->M(qm)(0, 0)) / (2 * h);
      CHECK(m11.derivatives()[k] == Approx(fd).margin(1e-6));
    }
  }
}

TEST_CASE("interval enclosure of M over a box contains sampled values", "[model][interval]") {
  const Vec3<double> lo(0.2, 0.1, 0.5), hi(0.6, 0.9, 1.5);
  for (const auto* m : {&kPrinted, &kLagrangian}) {
    const auto mi = m->cast<Interval>();
    Vec3<Interval> box;
    for (int i = 0; i < 3; ++i) box[i] = Interval(lo[i], hi[i]);
    const Mat3<Interval> enclosure = mi.M(box);
    Rng rng(5);
    for (int n = 0; n < 200; ++n) {
      Vec3<double> q;
      for (int i = 0; i < 3; ++i) q[i] = rng.uniform(lo[i], hi[i]);
      const Mat3<double> M = m->M(q);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          INFO(std::setprecision(17) << i << j << " " << M(i, j) << " in [" << enclosure(i, j).lower() << ", "
                                     << enclosure(i, j).upper() << "]");
          REQUIRE(M(i, j) >= enclosure(i, j).lower());
          REQUIRE(M(i, j) <= enclosure(i, j).upper());
        }
    }
    // The enclosure is not vacuous: it is finite.
    CHECK(std::isfinite(enclosure(0, 0).upper()));
  }
}

TEST_CASE("interval enclosures of h and Mdot contain sampled values", "[model][interval]") {
  const Vec3<double> lo(0.2, 0.1, 0.5), hi(0.6, 0.9, 1.5), vlo(-1.0, -0.5, 0.2), vhi(1.0, 0.5, 0.8);
  for (const auto* m : {&kPrinted, &kLagrangian}) {
    const auto mi = m->cast<Interval>();
    Vec3<Interval> q, qd;
    for (int i = 0; i < 3; ++i) {
      q[i] = Interval(lo[i], hi[i]);
      qd[i] = Interval(vlo[i], vhi[i]);
    }
    const Vec3<Interval> h = mi.h(q, qd);
    const Mat3<Interval> Md = mi.Mdot(q, qd);
    Rng rng(8);
    for (int n = 0; n < 200; ++n) {
      Vec3<double> x, v;
      for (int i = 0; i < 3; ++i) {
        x[i] = rng.uniform(lo[i], hi[i]);
        v[i] = rng.uniform(vlo[i], vhi[i]);
      }
      const Vec3<double> hx = m->h(x, v);
      const Mat3<double> Mdx = m->Mdot(x, v);
      for (int i = 0; i < 3; ++i) {
        REQUIRE(boost::numeric::in(hx[i], h[i]));
        for (int j = 0; j < 3; ++j) REQUIRE(boost::numeric::in(Mdx(i, j), Md(i, j)));
      }
    }
  }
}

// The same bits, not close ones: the committed report holds the printed plant's run to 17 digits, and the
// benchmark's straight-line reference must match the tool's run exactly.
TEST_CASE("eigen_mat_vec is Eigen's m * v bit for bit: eq. (1)'s M⁻¹u and the lagrangian C q̇", "[model]") {
  const auto same_bits = [](const Vec3<double>& a, const Vec3<double>& b) {
    for (int i = 0; i < 3; ++i)
      if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
    return true;
  };
  Rng rng(13);
  for (int k = 0; k < 2000; ++k) {
    INFO("k " << k);
    Mat3<double> m;  // a random dense M, and the printed M (A13 != A31) at a random q
    for (int i = 0; i < 9; ++i) m(i) = rng.uniform(-2.0, 2.0);
    const Vec3<double> q(rng.uniform(-3.0, 3.0), rng.uniform(-1.0, 1.0), rng.uniform(-3.0, 3.0));
    const Vec3<double> v(rng.uniform(-1e3, 1e3), rng.uniform(-1e3, 1e3), rng.uniform(-1e3, 1e3));
    REQUIRE(same_bits(eigen_mat_vec(m, v), m * v));
    const Mat3<double> inv = m.inverse();
    REQUIRE(same_bits(eigen_mat_vec(inv, v), inv * v));
    const Mat3<double> a = kPrinted.M(q);
    REQUIRE(same_bits(kPrinted.acceleration(a, q, v, v, v),
                      Mat3<double>(a.inverse()) * kPrinted.unbalanced_force(q, v, v, v)));
    REQUIRE(same_bits(kLagrangian.h(q, v), lagrangian::coriolis_matrix(kPaper, q, v) * v));
  }
}

TEST_CASE("Mdot from dual numbers equals a time finite difference of M", "[model]") {
  for (const auto* m : {&kPrinted, &kLagrangian}) {
    const Vec3<double> q(0.4, 0.3, 1.1), qd(0.9, -0.5, 0.6);
    const double h = 1e-6;
    const Mat3<double> fd = (m->M(q + h * qd) - m->M(q - h * qd)) / (2 * h);
    CHECK((m->Mdot(q, qd) - fd).cwiseAbs().maxCoeff() < 1e-6);
  }
}

TEST_CASE("forward dynamics refuses an indefinite or singular mass matrix", "[model]") {
  // Printed A11 = (4 m1 sinθ1 − 4 m2 cosθ1) q3 + 1 < 0 at θ1 = 0, q3 = 1.
  const Vec3<double> q(0.0, 0.0, 1.0), zero = Vec3<double>::Zero();
  const auto a = kPrinted.forward_dynamics(q, zero, zero);
  CHECK_FALSE(a.ok());
  CHECK(a.mass.status == MassStatus::Indefinite);
  CHECK_FALSE(a.qdd.allFinite());
  // A matrix with a zero row is singular.
  Mat3<double> S = Mat3<double>::Identity();
  S(2, 2) = 0.0;
  CHECK(check_mass_matrix(S).status == MassStatus::Singular);
  Mat3<double> N = Mat3<double>::Identity();
  N(0, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK(check_mass_matrix(N).status == MassStatus::NonFinite);
  CHECK(kLagrangian.forward_dynamics(q, zero, zero).ok());
}

TEST_CASE("mass_status (the simulator's per-sample test) agrees with the least eigenvalue it does not compute",
          "[model]") {
  // The printed A11 changes sign with θ1 and q3: both verdicts occur on these states.
  int ok = 0, indefinite = 0;
  for (int k = 0; k < 2000; ++k) {
    const double th = -3.0 + 6.0 * (k % 97) / 96.0, q3 = 0.05 + 3.0 * (k % 89) / 88.0;
    const Mat3<double> m = kPrinted.M(Vec3<double>(th, 0.3, q3));
    const MassStatus status = mass_status(m);
    const MassCheck c = check_mass_matrix(m);
    INFO("θ1 = " << th << ", q3 = " << q3 << ", least eigenvalue " << c.min_eig_sym);
    REQUIRE(status == c.status);
    if (status == MassStatus::Ok) {
      ++ok;
      CHECK(c.min_eig_sym > 0.0);
    } else if (status == MassStatus::Indefinite) {
      ++indefinite;
      CHECK(c.min_eig_sym <= 1e-9 * m.cwiseAbs().maxCoeff());
    }
  }
  CHECK(ok > 100);
  CHECK(indefinite > 100);
  Mat3<double> S = Mat3<double>::Identity();
  S(2, 2) = 0.0;
  CHECK(mass_status(S) == MassStatus::Singular);
  S(2, 2) = std::numeric_limits<double>::infinity();
  CHECK(mass_status(S) == MassStatus::NonFinite);
}

TEST_CASE("singularity_ratio is |det M| over the column norms: 1 diagonal, 0 singular, blind to column scales",
          "[model]") {
  CHECK(singularity_ratio(Vec3<double>(2.0, 5e-3, 7e4).asDiagonal()) == Approx(1.0).epsilon(1e-15));
  Mat3<double> rank2;
  rank2 << 1, 2, 3, 4, 5, 6, 7, 8, 9;  // col 3 = 2 col 2 − col 1
  CHECK(singularity_ratio(rank2) < 1e-15);
  CHECK(is_singular(rank2));
  Mat3<double> zero_col = Mat3<double>::Identity();
  zero_col.col(1).setZero();
  CHECK(singularity_ratio(zero_col) == 0.0);
  // Random matrices: within [0, 1] (Hadamard), and the same ratio when a column is scaled, also by factors
  // whose products would overflow or underflow (the columns are normalised first).
  Rng rng(11);
  for (int k = 0; k < 500; ++k) {
    Mat3<double> m;
    for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = rng.uniform(-1.0, 1.0);
    const double r = singularity_ratio(m);
    REQUIRE(r >= 0.0);
    REQUIRE(r <= 1.0 + 1e-15);
    for (double scale : {1e-3, 1e40, 1e-250, 1e250}) {
      Mat3<double> scaled = m;
      scaled.col(k % 3) *= scale;
      INFO("scale " << scale << ", ratio " << r);
      CHECK(singularity_ratio(scaled) == Approx(r).epsilon(1e-12).margin(1e-15));
    }
  }
}

TEST_CASE("is_singular decides singularity_ratio <= kSingularRatio, also next to the threshold", "[model]") {
  // Columns e1, e2 and e1 + eps e3 rotated and scaled: the ratio is eps / |col 3| ≈ eps, swept across
  // 1e-12 (both sides of the threshold), with column scales in and outside the squared form's range.
  Rng rng(5);
  int singular = 0, regular = 0;
  for (int k = 0; k < 4000; ++k) {
    const double eps = std::pow(10.0, rng.uniform(-13.0, -11.0));
    Mat3<double> m;
    m.col(0) = Vec3<double>(1.0, 0.0, 0.0);
    m.col(1) = Vec3<double>(0.0, 1.0, 0.0);
    m.col(2) = Vec3<double>(1.0, 0.0, eps);
    const Eigen::Matrix3d q =
        Eigen::Quaterniond(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))
            .normalized()
            .toRotationMatrix();
    m = q * m;
    const double scale = k % 4 == 0 ? 1e60 : k % 4 == 1 ? 1e-60 : rng.uniform(0.1, 10.0);
    m.col(k % 3) *= scale;
    const double r = singularity_ratio(m);
    INFO("eps " << eps << ", scale " << scale << ", ratio " << r);
    if (std::abs(r / kSingularRatio - 1.0) < 1e-12) continue;  // the two may round differently there
    CHECK(is_singular(m) == (r <= kSingularRatio));
    (r <= kSingularRatio ? singular : regular) += 1;
  }
  CHECK(singular > 1000);
  CHECK(regular > 1000);
  Mat3<double> nan = Mat3<double>::Identity();
  nan(1, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK(is_singular(nan));
  // Every non-finite M counts as singular (the simulator's right-hand side relies on it), a finite one
  // with huge entries does not.
  Mat3<double> inf = Mat3<double>::Identity();
  inf(0, 0) = std::numeric_limits<double>::infinity();
  CHECK(is_singular(inf));
  CHECK_FALSE(is_singular(1e200 * Mat3<double>::Identity()));
  CHECK_FALSE(is_singular(1e-200 * Mat3<double>::Identity()));
}

TEST_CASE("parameters are validated with the field named", "[model][config]") {
  Parameters<double> p;
  p.m2 = -1.0;
  try {
    validate(p, "plant");
    FAIL("negative mass accepted");
  } catch (const InputError& e) {
    CHECK(e.field() == "plant.m2");
  }
  p = Parameters<double>{};
  p.Iz = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(validate(p, "plant"), InputError);
  CHECK_NOTHROW(validate(Parameters<double>{}, "plant"));
}

TEST_CASE("the lagrangian variant passes every structural check", "[model][checks]") {
  const auto ev = run_structural_checks(kLagrangian, StateBox{}, kSpec);
  REQUIRE(ev.size() == 6);
  for (const auto& e : ev) {
    INFO(e.id << " worst " << e.worst);
    CHECK(e.verdict == Verdict::Pass);
    CHECK(e.samples == 64 + kSpec.samples);
  }
}

TEST_CASE("the printed variant fails symmetry, definiteness, Christoffel and energy checks", "[model][checks]") {
  const auto ev = run_structural_checks(kPrinted, StateBox{}, kSpec);
  CHECK(find(ev, "model.symmetry").verdict == Verdict::Fail);
  CHECK(find(ev, "model.positive_definite").verdict == Verdict::Fail);
  CHECK(find(ev, "model.positive_definite").worst < 0.0);
  CHECK(find(ev, "model.christoffel").verdict == Verdict::Fail);
  CHECK(find(ev, "model.energy_balance").verdict == Verdict::Fail);
  // C is not defined by eq. (2): the skew check cannot run and says so, never PASS.
  CHECK(find(ev, "model.skew_symmetry").verdict == Verdict::Inconclusive);
  // Forward dynamics is refused where M is indefinite: the round trip cannot cover the box.
  CHECK(find(ev, "model.round_trip").verdict == Verdict::Inconclusive);
  CHECK(find(ev, "model.round_trip").figures.at("points_not_evaluated") > 0);
}

namespace {
// Broken models for the checks that the printed variant cannot exercise.
template <class T>
struct BrokenModel : Model<T> {
  enum Fault { WrongC, WrongInverse };
  Fault fault;
  BrokenModel(const Model<T>& m, Fault f) : Model<T>(m), fault(f) {}
  template <class U>
  BrokenModel<U> cast() const {
    return BrokenModel<U>(Model<T>::template cast<U>(), static_cast<typename BrokenModel<U>::Fault>(fault));
  }
  std::optional<Mat3<T>> C(const Vec3<T>& q, const Vec3<T>& qd) const {
    auto c = Model<T>::C(q, qd);
    if (c && fault == WrongC) (*c)(2, 0) = T((*c)(2, 0) * 2.0);  // breaks skew-symmetry and C q̇ = h
    return c;
  }
  Acceleration<T> forward_dynamics(const Vec3<T>& q, const Vec3<T>& qd, const Vec3<T>& tau,
                                   const Vec3<T>& f = Vec3<T>::Zero()) const {
    auto a = Model<T>::forward_dynamics(q, qd, tau, f);
    if (fault == WrongInverse) a.qdd[1] = T(a.qdd[1] * 1.01);  // a 1 % error in the solve
    return a;
  }
};
}  // namespace

TEST_CASE("skew-symmetry and Christoffel checks fail on a model with a wrong C", "[model][checks]") {
  const BrokenModel<double> broken(kLagrangian, BrokenModel<double>::WrongC);
  const auto set = sample_box(StateBox{}, kSpec);
  CHECK(check_skew_symmetry(broken, set).verdict == Verdict::Fail);
  CHECK(check_christoffel(broken, set).verdict == Verdict::Fail);
}

TEST_CASE("round-trip and energy checks fail on a model with a wrong solve", "[model][checks]") {
  const BrokenModel<double> broken(kLagrangian, BrokenModel<double>::WrongInverse);
  const auto set = sample_box(StateBox{}, kSpec);
  CHECK(check_round_trip(broken, set).verdict == Verdict::Fail);
  CHECK(check_energy_balance(broken, set).verdict == Verdict::Fail);
}

TEST_CASE("sampling is deterministic for a seed and differs across seeds", "[model][checks]") {
  const auto a = sample_box(StateBox{}, SampleSpec{16, 9});
  const auto b = sample_box(StateBox{}, SampleSpec{16, 9});
  const auto c = sample_box(StateBox{}, SampleSpec{16, 10});
  REQUIRE(a.points.size() == 80);
  CHECK(a.points.back().q == b.points.back().q);
  CHECK(a.points.back().q != c.points.back().q);
}

TEST_CASE("structural identities hold at random states (rapidcheck)", "[model][property]") {
  rc::prop("lagrangian: symmetric PD M, skew Mdot-2C, Christoffel h", [] {
    const auto th = *rc::gen::inRange(-3141, 3141);
    const auto q3 = *rc::gen::inRange(0, 3500);
    const auto v = *rc::gen::container<std::vector<int>>(3, rc::gen::inRange(-3000, 3000));
    const Vec3<double> q(th * 1e-3, 0.5, q3 * 1e-3), qd(v[0] * 1e-3, v[1] * 1e-3, v[2] * 1e-3);
    const auto ev = pointwise_checks(kLagrangian, q, qd);
    for (const auto& e : ev) RC_ASSERT(e.verdict == Verdict::Pass);
  });
}

TEST_CASE("M, h and G are linear in m1, m2, m3, Iz: the plant minus the nominal is the model of the differences",
          "[model]") {
  // proofs/structured_loop.hpp's mismatch force rests on this for both variants: X(p(1 + δ)) − X(n) = X(Δ),
  // Δ = deviation_difference(p, n, δ). A term non-linear in a deviated parameter (the negative control: m3
  // squared) breaks it.
  Rng rng(41);
  double worst = 0.0, control = 0.0;
  for (int k = 0; k < 300; ++k) {
    Parameters<double> p = kPaper;
    p.m2 *= rng.uniform(0.8, 1.2);
    p.Iz *= rng.uniform(0.8, 1.2);
    p.c3 = 0.05;
    Parameters<double> n = p;
    n.m3 *= rng.uniform(0.9, 1.1);  // the nominal differs from the plant's base in m3 as well
    REQUIRE(differs_only_in_deviated(p, n));
    std::array<double, kDeviatedParameters> dev;
    for (double& d : dev) d = rng.uniform(-0.3, 0.3);
    const Vec3<double> q(rng.uniform(-3, 3), rng.uniform(0, 1), rng.uniform(0.1, 1.5));
    const Vec3<double> qd(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
    for (const Variant v : {Variant::Lagrangian, Variant::Printed}) {
      const Model<double> plant(v, deviate(p, dev)), nominal(v, n), delta(v, deviation_difference(p, n, dev));
      const double scale = 1.0 + plant.M(q).cwiseAbs().maxCoeff() * (1.0 + qd.squaredNorm()) + plant.G(q).norm();
      worst = std::max(worst, (plant.M(q) - nominal.M(q) - delta.M(q)).cwiseAbs().maxCoeff() / scale);
      worst = std::max(worst, (plant.h(q, qd) - nominal.h(q, qd) - delta.h(q, qd)).cwiseAbs().maxCoeff() / scale);
      worst = std::max(worst, (plant.G(q) - nominal.G(q) - delta.G(q)).cwiseAbs().maxCoeff() / scale);
      // the control: a "model" with m3² in M11 is not linear in m3
      const auto nonlinear = [&](const Parameters<double>& x) { return x.m3 * x.m3 * q[2]; };
      control = std::max(control, std::abs(nonlinear(plant.parameters()) - nonlinear(nominal.parameters()) -
                                           nonlinear(delta.parameters())) /
                                      scale);
    }
  }
  CHECK(worst < 1e-13);
  CHECK(control > 1e-3);
  // what else differs has no such model
  Parameters<double> other = kPaper;
  other.g = 9.81;
  CHECK_FALSE(differs_only_in_deviated(other, kPaper));
  other = kPaper;
  other.coulomb[0] = 0.1;
  CHECK_FALSE(differs_only_in_deviated(other, kPaper));
}
