#pragma once
// The TOML schema of a study, written once: each visit() lists the keys of one struct, in file order.
// The reader (toml_reader.hpp), the writer (toml_writer.hpp) and the tests' perturbation visitor all walk
// these lists, so a key cannot be read without being written or the other way round.
//
// A visitor V provides:
//   v.field(key, x)                    a scalar, a 3- or 5-vector, an enum, a rule table, a string
//   v.required(key, x)                 the same, but the reader refuses a missing key
//   v.table(key, fn)                   a sub-table; fn(V&) visits its keys
//   v.array_of_tables(key, vec, fn)    [[key]] entries; fn(V&, element) visits one
// S is the struct or const struct (the writer visits const).
#include <concepts>
#include <type_traits>

#include "study/study.hpp"

namespace afsmc::study::schema {

template <class S, class X>
concept Is = std::same_as<std::remove_const_t<S>, X>;

// Parameters<double> (model/parameters.hpp): shared by [plant] and [controller.nominal].
template <class V, Is<model::Parameters<double>> S>
void visit(V& v, S& p) {
  v.field("m1", p.m1);
  v.field("m2", p.m2);
  v.field("m3", p.m3);
  v.field("g", p.g);
  v.field("Iz", p.Iz);
  v.field("c3", p.c3);
  v.field("viscous", p.viscous);
  v.field("coulomb", p.coulomb);
  v.field("coulomb_smoothing", p.coulomb_smoothing);
}

template <class V, Is<PlantConfig> S>
void visit(V& v, S& p) {
  v.field("variant", p.variant);
  visit(v, p.params);
  v.field("torque_limit", p.torque_limit);
}

template <class V, Is<control::SwitchingConfig> S>
void visit(V& v, S& c) {
  v.field("kind", c.kind);
  v.field("K", c.K);
  v.field("phi", c.phi);
}

template <class V, Is<control::FuzzyConfig> S>
void visit(V& v, S& c) {
  v.field("membership", c.membership);
  v.field("e_universe", c.e_universe);
  v.field("ed_universe", c.ed_universe);
  v.field("output", c.output);
  v.field("gaussian_width", c.gaussian_width);
  v.field("rules", c.rules);
}

template <class V, Is<control::ControllerConfig> S>
void visit(V& v, S& c) {
  v.field("kind", c.kind);
  v.field("law", c.law);
  v.field("lambda", c.lambda);
  v.field("kp", c.kp);
  v.field("kd", c.kd);
  v.field("damping", c.damping);
  v.table("switching", [&](V& t) { visit(t, c.switching); });
  v.table("fuzzy", [&](V& t) { visit(t, c.fuzzy); });
  v.table("nominal", [&](V& t) {
    t.field("variant", c.nominal_variant);
    visit(t, c.nominal);
  });
}

template <class V, Is<sim::IntegratorConfig> S>
void visit(V& v, S& c) {
  v.field("mode", c.mode);
  v.field("method", c.method);
  v.field("rk4_substeps", c.rk4_substeps);
  v.field("sample_time", c.sample_time);
  v.field("rtol", c.rtol);
  v.field("atol", c.atol);
  v.field("max_step", c.max_step);
  v.field("max_steps", c.max_steps);
  v.field("divergence_bound", c.divergence_bound);
}

template <class V, Is<control::TrajectoryConfig> S>
void visit(V& v, S& c) {
  v.field("kind", c.kind);
  v.field("target", c.target);
  v.field("start", c.start);
  v.field("duration", c.duration);
  v.field("amplitude", c.amplitude);
  v.field("frequency", c.frequency);
  v.field("perturbation_amplitude", c.perturbation_amplitude);
  v.field("perturbation_bandwidth", c.perturbation_bandwidth);
  v.field("components", c.components);
  v.field("seed", c.seed);
}

template <class V, Is<control::DisturbanceConfig> S>
void visit(V& v, S& c) {
  v.field("kind", c.kind);
  v.field("amplitude", c.amplitude);
  v.field("frequency", c.frequency);
  v.field("bandwidth", c.bandwidth);
  v.field("components", c.components);
  v.field("step_time", c.step_time);
  v.field("seed", c.seed);
}

template <class V, Is<sim::Scenario> S>
void visit(V& v, S& c) {
  v.required("name", c.name);  // scenarios are referred to by name: no default name
  v.field("description", c.description);
  v.field("duration", c.duration);
  v.field("q0", c.q0);
  v.field("qd0", c.qd0);
  v.table("trajectory", [&](V& t) { visit(t, c.trajectory); });
  v.table("disturbance", [&](V& t) { visit(t, c.disturbance); });
}

template <class V, Is<sim::MonteCarloConfig> S>
void visit(V& v, S& c) {
  v.field("scenario", c.scenario);
  v.field("runs", c.runs);
  v.field("seed", c.seed);
  v.field("q0_spread", c.q0_spread);
  v.field("parameter_deviation", c.parameter_deviation);
  v.field("random_disturbance", c.random_disturbance);
  v.field("threads", c.threads);
}

template <class V, Is<proofs::Region> S>
void visit(V& v, S& c) {
  v.field("q_lo", c.q_lo);
  v.field("q_hi", c.q_hi);
  v.field("qd_max", c.qd_max);
  v.field("e_max", c.e_max);
  v.field("ed_max", c.ed_max);
  v.field("qdd_des_max", c.qdd_des_max);
  v.field("fext_max", c.fext_max);
  v.field("parameter_deviation", c.parameter_deviation);
  v.field("outside_boundary_layer", c.outside_boundary_layer);
}

template <class V, Is<proofs::ProofConfig> S>
void visit(V& v, S& c) {
  v.field("starts", c.starts);
  v.field("seed", c.seed);
  v.field("samples", c.samples);
  v.field("max_iterations", c.max_iterations);
  v.field("tolerance", c.tolerance);
  v.field("orthant_margin", c.orthant_margin);
  v.field("identity_tolerance", c.identity_tolerance);
  v.field("lambda_rate_with_control", c.lambda_rate_with_control);
  v.field("extended_quasi_newton_system", c.extended_quasi_newton_system);
}

template <class V, Is<certify::CertifyConfig> S>
void visit(V& v, S& c) {
  v.field("max_boxes", c.max_boxes);
  v.field("max_seconds", c.max_seconds);
  v.field("threads", c.threads);
  v.field("constant_tolerance", c.constant_tolerance);
  v.field("beta2_tolerance", c.beta2_tolerance);
  v.field("constant_slack", c.constant_slack);
  v.field("pieces", c.pieces);
}

template <class V, Is<PropertyConfig> S>
void visit(V& v, S& c) {
  v.field("cases", c.cases);
  v.field("seed", c.seed);
}

template <class V, Is<Requirement> S>
void visit(V& v, S& c) {
  v.field("final_error", c.final_error);
  v.field("settling_time", c.settling_time);
  v.field("overshoot", c.overshoot);
  v.field("peak_torque", c.peak_torque);
}

// [[requirements.scenario]] entries start from the study's own requirement: the keys they omit inherit it
// (the study's keys are read first, in this order).
template <class V, Is<RequirementsConfig> S>
void visit(V& v, S& c) {
  visit(v, c.all);
  v.array_of_tables("scenario", c.scenarios, [&c](V& t, auto& entry) {
    if constexpr (!std::is_const_v<S>) entry.limits = c.all;
    t.required("name", entry.scenario);
    visit(t, entry.limits);
  });
}

template <class V, Is<GateConfig> S>
void visit(V& v, S& c) {
  v.field("require_certified", c.require_certified);
}

template <class V, Is<tuning::TuningConfig> S>
void visit(V& v, S& c) {
  v.field("seed", c.seed);
  v.field("evaluations", c.evaluations);
  v.field("latin_hypercube", c.latin_hypercube);
  v.field("sweep_points", c.sweep_points);
  v.field("torque_limit", c.torque_limit);
  v.field("vary", c.vary);
  v.field("K_min", c.K_min);
  v.field("K_max", c.K_max);
  v.field("phi_min", c.phi_min);
  v.field("phi_max", c.phi_max);
  v.field("lambda_scale_min", c.lambda_scale_min);
  v.field("lambda_scale_max", c.lambda_scale_max);
  v.field("e_universe_min", c.e_universe_min);
  v.field("e_universe_max", c.e_universe_max);
  v.field("ed_universe_min", c.ed_universe_min);
  v.field("ed_universe_max", c.ed_universe_max);
  v.field("gaussian_width_min", c.gaussian_width_min);
  v.field("gaussian_width_max", c.gaussian_width_max);
  v.field("sample_time_min", c.sample_time_min);
  v.field("sample_time_max", c.sample_time_max);
  v.field("omega_min", c.omega_min);
  v.field("omega_max", c.omega_max);
  v.field("zeta_min", c.zeta_min);
  v.field("zeta_max", c.zeta_max);
}

template <class V, Is<Study> S>
void visit(V& v, S& s) {
  v.field("name", s.name);
  v.field("description", s.description);
  v.table("plant", [&](V& t) { visit(t, s.plant); });
  v.table("controller", [&](V& t) { visit(t, s.controller); });
  v.table("integrator", [&](V& t) { visit(t, s.integrator); });
  v.array_of_tables("scenarios", s.scenarios, [](V& t, auto& scenario) { visit(t, scenario); });
  v.table("monte_carlo", [&](V& t) { visit(t, s.monte_carlo); });
  v.table("region", [&](V& t) { visit(t, s.region); });
  v.table("proof", [&](V& t) { visit(t, s.proof); });
  v.table("certify", [&](V& t) { visit(t, s.certify); });
  v.table("properties", [&](V& t) { visit(t, s.properties); });
  v.table("requirements", [&](V& t) { visit(t, s.requirements); });
  v.table("gate", [&](V& t) { visit(t, s.gate); });
  v.table("tuning", [&](V& t) { visit(t, s.tuning); });
}

}  // namespace afsmc::study::schema
