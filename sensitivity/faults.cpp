#include "sensitivity/faults.hpp"

#include "common/rng.hpp"
#include "common/text_format.hpp"
#include "study/enum_names.hpp"

namespace afsmc::sensitivity {
namespace {

Fault make(const study::Study& base, std::string id, std::string breaks, std::optional<Stage> stage) {
  Fault f;
  f.id = std::move(id);
  f.breaks = std::move(breaks);
  f.expected_stage = stage;
  f.study = base;
  return f;
}

Fault limit(Fault f, std::string reason) {
  f.expected_stage.reset();
  f.limit = std::move(reason);
  return f;
}

std::string rule_cells(const control::RuleTable& t, const control::RuleTable& was) {
  std::string out;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) {
      const auto i = static_cast<std::size_t>(a), j = static_cast<std::size_t>(b);
      if (t[i][j] == was[i][j]) continue;
      if (!out.empty()) out.append(", ");
      out.append("[").append(std::to_string(a + 1)).append("][").append(std::to_string(b + 1)).append("] ");
      out.append(study::kOutputSetNames[static_cast<std::size_t>(was[i][j])])
          .append(" -> ")
          .append(study::kOutputSetNames[static_cast<std::size_t>(t[i][j])]);
    }
  return out.empty() ? "no cell changed" : out;
}

// The nominal model's masses and inertia scaled: the controller believes in a wrong plant.
Fault nominal_scaled(const study::Study& base, double factor, const std::string& id, const std::string& breaks,
                     std::optional<Stage> stage) {
  Fault f = make(base, id, breaks, stage);
  auto& p = f.study.controller.nominal;
  p.m1 *= factor;
  p.m2 *= factor;
  p.m3 *= factor;
  p.Iz *= factor;
  f.change = "controller.nominal m1, m2, m3, Iz x " + afsmc::fmt_num(factor) + " (plant unchanged)";
  return f;
}

}  // namespace

std::vector<Fault> fault_campaign(const study::Study& base, std::uint64_t seed) {
  std::vector<Fault> out;
  const auto& K = base.controller.switching.K;
  const auto& phi = base.controller.switching.phi;
  const std::string tuning_limit =
      "any rule table of positive singletons keeps lambda in [S, L] > 0, so the sliding surface and the argument of "
      "eqs. (5)-(10) stay valid and the loop still tracks: a rule table is tuning, and a worse one needs a baseline";
  {
    Fault f = make(base, "none", "", std::nullopt);
    f.change = "none: the study as given";
    out.push_back(std::move(f));
  }
  {  // eq. (3): K below what the reaching phase needs (seeded factors in [0.1, 0.3))
    Fault f = make(base, "K.scaled_down", "tracking (the reaching phase of eq. 3 too slow)", Stage::Scenarios);
    Rng rng(derive_seed(seed, 0));
    for (int i = 0; i < 3; ++i) f.study.controller.switching.K[i] = K[i] * rng.uniform(0.1, 0.3);
    f.change = "controller.switching.K = " + afsmc::fmt_vec3(f.study.controller.switching.K) + " (was " +
               afsmc::fmt_vec3(K) + ")";
    out.push_back(std::move(f));
  }
  {  // a plausible-looking K under which joints 2 and 3 never settle
    Fault f = make(base, "K.issue17", "tracking (joints 2 and 3 never settle)", Stage::Scenarios);
    f.study.controller.switching.K = Vec3<double>(30.0, 60.0, 40.0);
    f.change = "controller.switching.K = [30, 60, 40] (was " + afsmc::fmt_vec3(K) + ")";
    out.push_back(std::move(f));
  }
  {
    Fault f = make(base, "K.joint1_off", "tracking and eq. (10) on joint 1 (no switching term)", Stage::Scenarios);
    f.study.controller.switching.K[0] = 0.0;
    f.change = "controller.switching.K[1] = 0 (was " + afsmc::fmt_num(K[0]) + ")";
    out.push_back(std::move(f));
  }
  {
    Fault f = make(base, "K.joint1_halved", "tracking on joint 1 (it stalls short of the target)", Stage::Scenarios);
    f.study.controller.switching.K[0] = K[0] / 2;
    f.change = "controller.switching.K[1] = " + afsmc::fmt_num(K[0] / 2) + " (was " + afsmc::fmt_num(K[0]) + ")";
    out.push_back(std::move(f));
  }
  {
    Fault f =
        make(base, "phi.x10", "the tracking promise (boundary layer phi/lambda_min 10 x wider)", Stage::Properties);
    f.study.controller.switching.phi = phi * 10.0;
    f.change = "controller.switching.phi = " + afsmc::fmt_vec3(f.study.controller.switching.phi) + " (was " +
               afsmc::fmt_vec3(phi) + ")";
    out.push_back(std::move(f));
  }
  {
    Fault f = make(base, "phi.x100", "tracking (joint 1 never settles)", Stage::Scenarios);
    f.study.controller.switching.phi = phi * 100.0;
    f.change = "controller.switching.phi = " + afsmc::fmt_vec3(f.study.controller.switching.phi) + " (was " +
               afsmc::fmt_vec3(phi) + ")";
    out.push_back(std::move(f));
  }
  {
    Fault f = make(base, "lambda.x0.1", "tracking (the sliding surface converges 10 x slower)", Stage::Scenarios);
    for (auto& o : f.study.controller.fuzzy.output) o *= 0.1;
    const auto& o = f.study.controller.fuzzy.output;
    f.change = "controller.fuzzy.output = " + afsmc::fmt_vec({o[0], o[1], o[2], o[3], o[4]}) + " (x 0.1)";
    out.push_back(std::move(f));
  }
  {
    Fault f =
        make(base, "law.printed", "the stability argument and tracking (eq. 3 as printed: wrong sign of lambda e_dot)",
             Stage::Scenarios);
    f.study.controller.law = control::Law::Printed;
    f.change = "controller.law = \"printed\" (was \"" + std::string(control::to_string(base.controller.law)) + "\")";
    out.push_back(std::move(f));
  }
  {
    Fault f = make(base, "rules.transposed", "", std::nullopt);
    auto& t = f.study.controller.fuzzy.rules;
    for (std::size_t a = 0; a < 5; ++a)
      for (std::size_t b = 0; b < 5; ++b) t[a][b] = base.controller.fuzzy.rules[b][a];
    f.change = "controller.fuzzy.rules transposed (rows read as e_dot): " + rule_cells(t, base.controller.fuzzy.rules);
    out.push_back(limit(std::move(f), tuning_limit));
  }
  {  // five seeded cells set to a seeded other output set
    Fault f = make(base, "rules.perturbed", "", std::nullopt);
    Rng rng(derive_seed(seed, 1));
    auto& t = f.study.controller.fuzzy.rules;
    for (int k = 0; k < 5; ++k) {
      const auto a = static_cast<std::size_t>(rng.next() % 5), b = static_cast<std::size_t>(rng.next() % 5);
      t[a][b] = static_cast<int>((static_cast<std::uint64_t>(t[a][b]) + 1 + rng.next() % 4) % 5);
    }
    f.change = "controller.fuzzy.rules: " + rule_cells(t, base.controller.fuzzy.rules);
    out.push_back(limit(std::move(f), tuning_limit));
  }
  out.push_back(nominal_scaled(base, 1.3, "nominal.mass_plus30",
                               "tracking on joint 2 (the model's gravity error, held by K s/phi inside the layer, "
                               "leaves a final error beyond the requirement) and eq. (9) on the region",
                               Stage::Scenarios));
  out.push_back(nominal_scaled(base, 0.7, "nominal.mass_minus30", "tracking on the uncertain trajectory (joint 1)",
                               Stage::Scenarios));
  {
    Fault f = make(base, "nominal.printed",
                   "the model the controller evaluates (eq. 2 as printed: M asymmetric, indefinite)", Stage::Model);
    f.study.controller.nominal_variant = model::Variant::Printed;
    f.change = "controller.nominal.variant = \"printed\" (was \"" +
               std::string(model::to_string(base.controller.nominal_variant)) + "\")";
    out.push_back(std::move(f));
  }
  {
    Fault f = make(base, "switching.sign", "V decreasing along the sampled loop (sign chatters at the sample rate)",
                   Stage::Properties);
    f.study.controller.switching.kind = control::Switching::Sign;
    f.change = "controller.switching.kind = \"sign\" at Ts = " + afsmc::fmt_num(base.integrator.sample_time) +
               " s (was \"" + std::string(control::to_string(base.controller.switching.kind)) + "\")";
    out.push_back(std::move(f));
  }
  // Faults a reviewer tried on the gate (none tuned for it): each breaks a requirement or the argument.
  out.push_back(nominal_scaled(base, 0.55, "nominal.mass_minus45", "tracking (the controller's model 45 % light)",
                               Stage::Scenarios));
  {
    Fault f = make(base, "nominal.g_zero", "tracking on joint 2 (gravity (m2 + m3) g = 356 N uncompensated, above K2)",
                   Stage::Scenarios);
    f.study.controller.nominal.g = 0.0;
    f.change = "controller.nominal.g = 0 (was " + afsmc::fmt_num(base.controller.nominal.g) + "; plant unchanged)";
    out.push_back(std::move(f));
  }
  {
    Fault f =
        make(base, "K.joint3_5", "tracking on joint 3 (the 3.1 m step cannot be reached in time)", Stage::Scenarios);
    f.study.controller.switching.K[2] = 5.0;
    f.change = "controller.switching.K[3] = 5 (was " + afsmc::fmt_num(K[2]) + ")";
    out.push_back(std::move(f));
  }
  {
    Fault f = make(base, "K.joint1_0.5", "tracking on joint 1 (the reaching phase stalls)", Stage::Scenarios);
    f.study.controller.switching.K[0] = 0.5;
    f.change = "controller.switching.K[1] = 0.5 (was " + afsmc::fmt_num(K[0]) + ")";
    out.push_back(std::move(f));
  }
  {
    Fault f = make(base, "switching.sign_Kx10", "the torque requirement (sign switching with ten times the gain)",
                   Stage::Scenarios);
    f.study.controller.switching.kind = control::Switching::Sign;
    f.study.controller.switching.K = K * 10.0;
    f.change = "controller.switching.kind = \"sign\", K = " + afsmc::fmt_vec3(f.study.controller.switching.K) +
               " (was \"" + std::string(control::to_string(base.controller.switching.kind)) + "\", " +
               afsmc::fmt_vec3(K) + ")";
    out.push_back(std::move(f));
  }
  {
    Fault f = make(base, "phi.x100_joints23", "tracking on joints 2-3 (a boundary layer 100 x wider loosens them)",
                   Stage::Scenarios);
    f.study.controller.switching.phi[1] *= 100.0;
    f.study.controller.switching.phi[2] *= 100.0;
    f.change = "controller.switching.phi = " + afsmc::fmt_vec3(f.study.controller.switching.phi) + " (was " +
               afsmc::fmt_vec3(phi) + ")";
    out.push_back(std::move(f));
  }
  {
    Fault f = make(base, "singletons.spread",
                   "eq. (10) at the study's K (steeper slopes of lambda: beta2 of eq. (9) grows past what K covers)",
                   Stage::Obligations);
    f.study.controller.fuzzy.output = {4.3, 5.6, 8.5, 10.4, 11.2};
    const auto& o = base.controller.fuzzy.output;
    f.change = "controller.fuzzy.output = [4.3, 5.6, 8.5, 10.4, 11.2] (was " +
               afsmc::fmt_vec({o[0], o[1], o[2], o[3], o[4]}) + ")";
    out.push_back(std::move(f));
  }
  {
    Fault f = make(base, "sample_time.x10", "", std::nullopt);
    f.study.integrator.sample_time = base.integrator.sample_time * 10;
    f.change = "integrator.sample_time = " + afsmc::fmt_num(f.study.integrator.sample_time) + " s (was " +
               afsmc::fmt_num(base.integrator.sample_time) + ")";
    out.push_back(limit(std::move(f),
                        "the stability argument is continuous-time (it does not see Ts) and the runs still end within "
                        "the bound; the chattering it causes is a baseline metric"));
  }
  {
    Fault f = make(base, "sample_time.x50", "tracking (the sampled switching overshoots the layer)", Stage::Scenarios);
    f.study.integrator.sample_time = base.integrator.sample_time * 50;
    f.change = "integrator.sample_time = " + afsmc::fmt_num(f.study.integrator.sample_time) + " s (was " +
               afsmc::fmt_num(base.integrator.sample_time) + ")";
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace afsmc::sensitivity
