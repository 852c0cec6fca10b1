// The relaxation of eq. (10) in s (certify/problems_reduced.cpp): the proven hull of s contains s at sampled
// region points, the relaxed value dominates the 22-variable value there, the default study's (10) is
// certified by it, and it is not when K is too small. The paper as printed is never certified V̇ < 0.
#include <catch2/catch.hpp>

#include <random>

#include "campaign/study_systems.hpp"
#include "certify/certify.hpp"
#include "certify/problems.hpp"
#include "certify/region_enclosure.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::certify;

namespace {

// The default study's constants, proven upper ends (proofs/README.md) with 1 % slack.
const proofs::Constants kConstants{86.433868 * 1.01, 0.712783 * 1.01, 315.75694 * 1.01, 0.0};

Budget reduced_budget(std::size_t boxes) {
  Budget b;
  b.max_boxes = boxes;
  b.threads = 2;
  return b;
}

}  // namespace

TEST_CASE("relaxation in s: the hull contains s and the relaxed value dominates at region points",
          "[certify][reduced]") {
  const proofs::ProofSystem sys = campaign::proof_system(study::default_study());
  const SurfaceHull hull = surface_hull(sys, reduced_budget(2000));
  REQUIRE(hull.ok);
  const Problem full = adequacy_problem(sys, kConstants), reduced = adequacy_reduced_problem(sys, kConstants, hull);
  std::vector<double> lo, hi;
  proofs::region_bounds(sys.region, lo, hi);
  std::mt19937 g(11);
  int in_d = 0;
  for (int n = 0; n < 2000; ++n) {
    std::vector<double> x(lo.size());
    for (std::size_t j = 0; j < lo.size(); ++j) x[j] = std::uniform_real_distribution<double>(lo[j], hi[j])(g);
    if (n % 4 == 0)
      for (int j = 6; j < 9; ++j) x[j] = hi[j];  // e at a corner: the relaxation's ‖e*‖
    const Vec3<double> s = proofs::closed_loop(sys, proofs::unpack_point(x)).u.s;
    for (int i = 0; i < 3; ++i) {
      CHECK(hull.s[i].lower() <= s[i]);
      CHECK(s[i] <= hull.s[i].upper());
    }
    const PointValue f = full.point(x), r = reduced.point({s[0], s[1], s[2]});
    REQUIRE(f.ok);
    REQUIRE(r.ok);
    CHECK(f.in_domain == r.in_domain);
    if (f.in_domain) ++in_d;
    CHECK(f.value <= r.value + 1e-12 * std::max(1.0, std::abs(r.value)));
  }
  CHECK(in_d > 100);
}

TEST_CASE("relaxation in s: certifies (10) on the default study, not with K too small", "[certify][reduced]") {
  study::Study st = study::default_study();
  {
    const proofs::ProofSystem sys = campaign::proof_system(st);
    const Result r = prove_below(adequacy_reduced_problem(sys, kConstants, surface_hull(sys, reduced_budget(2000))),
                                 0.0, reduced_budget(5000));
    CHECK(r.outcome == Outcome::Certified);
    CHECK(r.upper < 0.0);
  }
  {
    st.controller.switching.K = {15.0, 300.0, 200.0};  // K1 |s1| < ½ β1 s1² at the largest s1
    const proofs::ProofSystem sys = campaign::proof_system(st);
    const Result r = prove_below(adequacy_reduced_problem(sys, kConstants, surface_hull(sys, reduced_budget(2000))),
                                 0.0, reduced_budget(5000));
    CHECK(r.outcome != Outcome::Certified);
    CHECK(r.attained >= 0.0);  // a point of the hull where (10) fails: not a certificate either way
    // and the certificate does not pass on it: the 22-variable problem decides
    CertifyConfig c;
    c.max_boxes = 1000;
    c.threads = 2;
    const std::vector<Evidence> ev = certify_obligations(sys, c, {}, {}, {"C.O10.adequacy"});
    REQUIRE(ev.size() == 1);
    CHECK_FALSE((ev[0].verdict == Verdict::Pass && ev[0].strength == Strength::Certified));
    CHECK(ev[0].figures.at("relaxation") == 0.0);
  }
}

TEST_CASE("the paper as printed is never certified dV/dt < 0 (structured path, printed law)", "[certify][reduced]") {
  const proofs::ProofSystem sys =
      campaign::proof_system(study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/paper-printed.toml"));
  const Result r = prove_below(decrease_problem(sys), 0.0, reduced_budget(3000));
  CHECK(r.outcome != Outcome::Certified);
}
