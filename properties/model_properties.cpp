#include "properties/model_properties.hpp"

#include <algorithm>

#include "properties/case_classes.hpp"
#include "properties/generators.hpp"

namespace afsmc::properties {

namespace {

model::Model<double> plant_at(const SuiteConfig& c, const Deviation& dev) {
  return model::Model<double>(c.plant.variant(), deviated(c.plant.parameters(), dev));
}

model::SampleSet one_point(const ModelCase& x) {
  return model::SampleSet{{model::BoxSample{x.x.q, x.x.qd, x.qdd, x.tau}}, "one generated state", std::nullopt};
}

// The one-point Evidence of a structural check as an observation, judged as the check judges it.
Observation observe(const Evidence& e, bool larger_is_worse) {
  if (e.verdict == Verdict::Inconclusive) {
    return not_evaluable(e.id + ": " + (e.notes.empty() ? std::string("not evaluated") : e.notes.front()));
  }
  Observation o =
      larger_is_worse ? at_most(e.worst, e.tolerance, e.worst_label) : above(e.worst, e.tolerance, e.worst_label);
  if (o.outcome == Outcome::NotEvaluable) return o;
  // The check's own verdict decides (at value == tolerance the two comparisons could differ).
  o.outcome = e.verdict == Verdict::Fail ? Outcome::Violated : Outcome::Holds;
  return o;
}

}  // namespace

rc::Gen<ModelCase> model_case(const SuiteConfig& c) {
  return rc::gen::build(first_field(&ModelCase::x, joint_state(c.region)),
                        rc::gen::set(&ModelCase::qdd, vec3_symmetric(c.box.qdd_max)),
                        rc::gen::set(&ModelCase::tau, vec3_symmetric(c.box.tau_max)),
                        rc::gen::set(&ModelCase::dev, parameter_deviation(c.region.parameter_deviation)));
}

Observation eval_model_symmetry(const SuiteConfig& c, const ModelCase& x) {
  return observe(model::check_symmetry(plant_at(c, x.dev), one_point(x)), true);
}

Observation eval_model_positive_definite(const SuiteConfig& c, const ModelCase& x) {
  return observe(model::check_positive_definite(plant_at(c, x.dev), one_point(x)), false);
}

Observation eval_model_skew_symmetry(const SuiteConfig& c, const ModelCase& x) {
  const model::Model<double> m = plant_at(c, x.dev);
  if (m.C(x.x.q, x.x.qd)) return observe(model::check_skew_symmetry(m, one_point(x)), true);
  // Without C: q̇ᵀ(Ṁ − 2C)q̇ = q̇ᵀṀq̇ − 2q̇ᵀh, since C q̇ = h.
  const Vec3<double>& qd = x.x.qd;
  const Mat3<double> Md = m.Mdot(x.x.q, qd);
  const double r = qd.dot(Md * qd) - 2.0 * qd.dot(m.h(x.x.q, qd));
  const double scale = std::max(1.0, m.M(x.x.q).cwiseAbs().maxCoeff() * qd.squaredNorm());
  return at_most(std::abs(r) / scale, 1e-10,
                 "|qd^T Mdot qd - 2 qd^T h| / max(1, max|M| |qd|^2) (velocity form: eq. (2) defines no C)");
}

Observation eval_model_christoffel(const SuiteConfig& c, const ModelCase& x) {
  return observe(model::check_christoffel(plant_at(c, x.dev), one_point(x)), true);
}

Observation eval_model_energy_balance(const SuiteConfig& c, const ModelCase& x) {
  return observe(model::check_energy_balance(plant_at(c, x.dev), one_point(x)), true);
}

Observation eval_model_round_trip(const SuiteConfig& c, const ModelCase& x) {
  return observe(model::check_round_trip(plant_at(c, x.dev), one_point(x)), true);
}

std::vector<Property> model_properties(const SuiteConfig& c) {
  const auto gen = model_case(c);
  auto bind = [c](Observation (*f)(const SuiteConfig&, const ModelCase&)) {
    return [c, f](const ModelCase& x) { return f(c, x); };
  };
  std::vector<Property> out;
  out.push_back(make_property(meta("P.model.symmetry", "eq. (1): M(q) symmetric", {PaperItem::Eq1},
                                   "M(q) = M(q)^T at random states", "max |M - M^T| / max(1, max |M|)"),
                              gen, bind(eval_model_symmetry), classify_model_case));
  out.push_back(make_property(
      meta("P.model.positive_definite", "eq. (1), eq. (5): M(q) positive definite", {PaperItem::Eq1, PaperItem::Eq5},
           "the least eigenvalue of (M + M^T)/2 is positive at random states", "min eigenvalue of (M + M^T)/2", false),
      gen, bind(eval_model_positive_definite), classify_model_case));
  out.push_back(
      make_property(meta("P.model.skew_symmetry", "eq. (1): Mdot - 2C skew-symmetric", {PaperItem::Eq1},
                         "Mdot - 2C is skew-symmetric (printed model: qd^T(Mdot - 2C)qd = 0) at random states",
                         "relative residual of the skew-symmetry"),
                    gen, bind(eval_model_skew_symmetry), classify_model_case));
  out.push_back(
      make_property(meta("P.model.christoffel", "eq. (1)-(2): velocity terms from M", {PaperItem::Eq1, PaperItem::Eq2},
                         "the velocity terms equal those of the Christoffel symbols of M at random states",
                         "max |h - h_christoffel| / max(1, max|M| |qd|^2)"),
                    gen, bind(eval_model_christoffel), classify_model_case));
  out.push_back(make_property(meta("P.model.energy_balance", "eq. (1): d/dt(T+U) = qd^T (tau - F)", {PaperItem::Eq1},
                                   "the power balance holds along the forward dynamics at random states and torques",
                                   "|dE/dt - qd^T(tau - F)| / max(1, |qd| |tau|)"),
                              gen, bind(eval_model_energy_balance), classify_model_case));
  out.push_back(make_property(meta("P.model.round_trip", "eq. (1): forward/inverse dynamics", {PaperItem::Eq1},
                                   "FD(q, qd, ID(q, qd, qdd)) = qdd at random states and accelerations",
                                   "max |qdd - FD(ID(qdd))| / max(1, |qdd|)"),
                              gen, bind(eval_model_round_trip), classify_model_case));
  return out;
}

}  // namespace afsmc::properties
