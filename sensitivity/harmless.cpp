#include "sensitivity/harmless.hpp"

#include "common/rng.hpp"
#include "common/text_format.hpp"

namespace afsmc::sensitivity {
namespace {

Fault harmless(const study::Study& base, std::string id) {
  Fault f;
  f.id = std::move(id);
  f.harmless = true;
  f.study = base;
  return f;
}

std::string was(const Vec3<double>& v) { return " (was " + afsmc::fmt_vec3(v) + ")"; }

std::string singletons(const std::array<double, 5>& o) { return afsmc::fmt_vec({o[0], o[1], o[2], o[3], o[4]}); }

// The singletons pulled towards the middle one by `u` ≤ 1: every slope of λ(e, ė) shrinks by u, so β2 of
// eq. (9) can only fall and the order S < MS < M < ML < L stays.
std::array<double, 5> compressed(const std::array<double, 5>& o, double u) {
  std::array<double, 5> out = o;
  for (double& x : out) x = o[2] + (x - o[2]) * u;
  return out;
}

}  // namespace

std::vector<Fault> harmless_changes(const study::Study& base, std::uint64_t seed) {
  std::vector<Fault> out;
  const auto& sw = base.controller.switching;
  const auto& fz = base.controller.fuzzy;
  auto gains = [&](const std::string& id, const Vec3<double>& factor) {
    Fault f = harmless(base, id);
    f.study.controller.switching.K = sw.K.cwiseProduct(factor);
    f.change = "controller.switching.K = " + afsmc::fmt_vec3(f.study.controller.switching.K) + was(sw.K);
    out.push_back(std::move(f));
  };
  gains("K.x1.5", Vec3<double>::Constant(1.5));
  gains("K.x2", Vec3<double>::Constant(2.0));
  {
    Rng rng(derive_seed(seed, 100));
    Vec3<double> factor;
    for (int i = 0; i < 3; ++i) factor[i] = rng.uniform(1.0, 2.0);
    gains("K.seeded_up", factor);
  }
  for (const double factor : {0.8, 1.5}) {
    Fault f = harmless(base, "phi.x" + afsmc::fmt_num(factor));
    f.study.controller.switching.phi = sw.phi * factor;
    f.change = "controller.switching.phi = " + afsmc::fmt_vec3(f.study.controller.switching.phi) + was(sw.phi);
    out.push_back(std::move(f));
  }
  {
    Fault f = harmless(base, "singletons.narrowed");
    f.study.controller.fuzzy.output = {4.5, 6.5, 8.0, 9.5, 11.0};
    f.change = "controller.fuzzy.output = " + singletons(f.study.controller.fuzzy.output) + " (was " +
               singletons(fz.output) + ")";
    out.push_back(std::move(f));
  }
  {
    Fault f = harmless(base, "singletons.seeded_compressed");
    Rng rng(derive_seed(seed, 101));
    f.study.controller.fuzzy.output = compressed(fz.output, rng.uniform(0.8, 1.0));
    f.change = "controller.fuzzy.output = " + singletons(f.study.controller.fuzzy.output) + " (was " +
               singletons(fz.output) + ")";
    out.push_back(std::move(f));
  }
  for (const double width : {0.22, 0.3}) {
    Fault f = harmless(base, "gaussian_width." + afsmc::fmt_num(width));
    f.study.controller.fuzzy.gaussian_width = width;
    f.change = "controller.fuzzy.gaussian_width = " + afsmc::fmt_num(width) + " (was " +
               afsmc::fmt_num(fz.gaussian_width) + ")";
    out.push_back(std::move(f));
  }
  {
    Fault f = harmless(base, "e_universe.x1.25");
    f.study.controller.fuzzy.e_universe = fz.e_universe * 1.25;
    f.change =
        "controller.fuzzy.e_universe = " + afsmc::fmt_vec3(f.study.controller.fuzzy.e_universe) + was(fz.e_universe);
    out.push_back(std::move(f));
  }
  {
    Fault f = harmless(base, "ed_universe.x0.8");
    f.study.controller.fuzzy.ed_universe = fz.ed_universe * 0.8;
    f.change =
        "controller.fuzzy.ed_universe = " + afsmc::fmt_vec3(f.study.controller.fuzzy.ed_universe) + was(fz.ed_universe);
    out.push_back(std::move(f));
  }
  {  // every membership parameter at once, each drawn within its range
    Fault f = harmless(base, "fuzzy.seeded");
    Rng rng(derive_seed(seed, 102));
    auto& z = f.study.controller.fuzzy;
    z.gaussian_width = rng.uniform(0.22, 0.3);
    for (int i = 0; i < 3; ++i) z.e_universe[i] = fz.e_universe[i] * rng.uniform(1.0, 1.25);
    for (int i = 0; i < 3; ++i) z.ed_universe[i] = fz.ed_universe[i] * rng.uniform(0.8, 1.25);
    f.change = "controller.fuzzy.gaussian_width = " + afsmc::fmt_num(z.gaussian_width) +
               ", e_universe = " + afsmc::fmt_vec3(z.e_universe) + ", ed_universe = " + afsmc::fmt_vec3(z.ed_universe);
    out.push_back(std::move(f));
  }
  for (const double ts : {0.8e-3, 1.1e-3}) {
    Fault f = harmless(base, "sample_time." + afsmc::fmt_num(ts * 1e3) + "ms");
    f.study.integrator.sample_time = ts;
    f.change = "integrator.sample_time = " + afsmc::fmt_num(ts) + " s (was " +
               afsmc::fmt_num(base.integrator.sample_time) + ")";
    out.push_back(std::move(f));
  }
  {  // the comparison baselines only: the controller under test is untouched
    Fault f = harmless(base, "baselines.retuned");
    auto& c = f.study.controller;
    c.lambda = c.lambda * 1.25;
    c.kp = c.kp * 1.5;
    c.kd = c.kd * std::sqrt(1.5);  // still critically damped
    f.change = "controller.lambda = " + afsmc::fmt_vec3(c.lambda) + ", kp = " + afsmc::fmt_vec3(c.kp) +
               ", kd = " + afsmc::fmt_vec3(c.kd) + " (the SMC and CTC baselines; the AFSMC unchanged)";
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace afsmc::sensitivity
