#include "properties/fuzzy_properties.hpp"

#include <algorithm>
#include <cmath>

#include "control/fuzzy_tuner.hpp"
#include "properties/case_classes.hpp"
#include "properties/generators.hpp"

namespace afsmc::properties {

namespace {

double output_scale(const control::FuzzyConfig& f) {
  double m = 1.0;
  for (double o : f.output) m = std::max(m, std::abs(o));
  return m;
}

// A value anywhere in ±10 universes (index 0), or exactly at one of the five set centres (1..5),
// where the triangular sets have their kinks.
rc::Gen<double> at_or_off_centre(double universe) {
  return rc::gen::apply(
      [universe](int centre, double anywhere) {
        return centre == 0 ? anywhere : control::kFuzzyCentres[static_cast<std::size_t>(centre - 1)] * universe;
      },
      int_in_range(0, 5, 0), symmetric(10.0 * universe));
}

// Magnitudes on every scale from max·10^lowest_exponent to max (uniform would almost never give the small
// steps where a slope bound is tight): mantissa in [-1, 1] (shrinking to 0) times 10^k, k in [lowest, 0]
// (shrinking to 0).
rc::Gen<double> multiscale(double max, int lowest_exponent) {
  return rc::gen::apply([](double mantissa, int exponent) { return mantissa * std::pow(10.0, exponent); },
                        symmetric(max), int_in_range(lowest_exponent, 0, 0));
}

}  // namespace

rc::Gen<FuzzyCase> fuzzy_case(const control::FuzzyConfig& f) {
  return rc::gen::exec([f] {
    FuzzyCase x;
    x.joint = *int_in_range(0, 2, 0);
    const double ue = f.e_universe[x.joint], ud = f.ed_universe[x.joint];
    x.e = *multiscale(10.0 * ue, -2);  // from deep inside to 10 universes out
    x.ed = *multiscale(10.0 * ud, -2);
    x.de = *multiscale(20.0 * ue, -6);
    x.ded = *multiscale(20.0 * ud, -6);
    x.edd = *multiscale(100.0 * ud, -3);
    return x;
  });
}

rc::Gen<FuzzyCase> fuzzy_step_case(const control::FuzzyConfig& f) {
  return rc::gen::exec([f] {
    FuzzyCase x;
    x.joint = *int_in_range(0, 2, 0);
    const double ue = f.e_universe[x.joint], ud = f.ed_universe[x.joint];
    x.e = *at_or_off_centre(ue);
    x.ed = *at_or_off_centre(ud);
    x.de = *symmetric(1e-6 * ue);
    x.ded = *symmetric(1e-6 * ud);
    return x;
  });
}

Observation eval_fuzzy_weight_sum(const control::FuzzyConfig& f, const FuzzyCase& x) {
  return above(control::fuzzy_weight_sum(f, x.joint, x.e, x.ed), 0.0, "sum of rule weights of eq. (4)");
}

Observation eval_fuzzy_lambda_range(const control::FuzzyConfig& f, const FuzzyCase& x) {
  const double lambda = control::fuzzy_lambda(f, x.joint, x.e, x.ed);
  const double S = f.output[control::S], L = f.output[control::L];
  // Distance outside [S, L] (≤ 0 inside).
  const double outside = std::max(S - lambda, lambda - L);
  return at_most(outside, 1e-12 * output_scale(f),
                 "distance of lambda = " + std::to_string(lambda) + " outside [S, L] = [" + std::to_string(S) + ", " +
                     std::to_string(L) + "]");
}

Observation continuity_of(const std::function<double(double, double)>& lambda, double spread, double scale,
                          const FuzzyCase& x) {
  const double a = lambda(x.e, x.ed), b = lambda(x.e + x.de, x.ed + x.ded);
  return at_most(std::abs(b - a), 1e-3 * spread + 1e-12 * scale,
                 "|lambda(e + de, ed + ded) - lambda(e, ed)| for steps of 1e-6 universes");
}

Observation eval_fuzzy_continuity(const control::FuzzyConfig& f, const FuzzyCase& x) {
  double spread = 0.0;
  for (double o : f.output) spread = std::max(spread, std::abs(o - f.output[0]));
  return continuity_of([&](double e, double ed) { return control::fuzzy_lambda(f, x.joint, e, ed); }, spread,
                       output_scale(f), x);
}

Observation eval_fuzzy_lipschitz(const control::FuzzyConfig& f, const FuzzyCase& x, double le, double led) {
  const double a = control::fuzzy_lambda(f, x.joint, x.e, x.ed);
  const double b = control::fuzzy_lambda(f, x.joint, x.e + x.de, x.ed + x.ded);
  const double bound = le * std::abs(x.de) + led * std::abs(x.ded);
  return at_most(std::abs(b - a), bound * (1.0 + 1e-9) + 1e-12 * output_scale(f),
                 "|delta lambda| against slope_e |de| + slope_ed |ded|");
}

Observation eval_fuzzy_lipschitz(const control::FuzzyConfig& f, const FuzzyCase& x) {
  return eval_fuzzy_lipschitz(f, x, control::fuzzy_slope_bound_e(f, x.joint),
                              control::fuzzy_slope_bound_ed(f, x.joint));
}

Observation eval_fuzzy_rate_bound(const control::FuzzyConfig& f, const FuzzyCase& x, double le, double led) {
  Vec3<double> e = Vec3<double>::Zero(), ed = e, edd = e;
  e[x.joint] = x.e;
  ed[x.joint] = x.ed;
  edd[x.joint] = x.edd;
  const double rate = control::fuzzy_lambda_rate(f, e, ed, edd)[x.joint];
  const double bound = le * std::abs(x.ed) + led * std::abs(x.edd);
  return at_most(std::abs(rate), bound * (1.0 + 1e-9) + 1e-12 * output_scale(f),
                 "|lambda_dot| against slope_e |ed| + slope_ed |edd| (the beta2 bound of O9)");
}

Observation eval_fuzzy_rate_bound(const control::FuzzyConfig& f, const FuzzyCase& x) {
  return eval_fuzzy_rate_bound(f, x, control::fuzzy_slope_bound_e(f, x.joint),
                               control::fuzzy_slope_bound_ed(f, x.joint));
}

std::vector<Property> fuzzy_properties(const SuiteConfig& c) {
  const control::FuzzyConfig f = c.controller.fuzzy;
  auto bind = [f](Observation (*g)(const control::FuzzyConfig&, const FuzzyCase&)) {
    return [f, g](const FuzzyCase& x) { return g(f, x); };
  };
  using Eval = Observation (*)(const control::FuzzyConfig&, const FuzzyCase&);
  const auto classes = [f](const FuzzyCase& x) { classify_fuzzy_case(f, x); };
  const auto step_classes = [f](const FuzzyCase& x) { classify_fuzzy_step_case(f, x); };
  std::vector<Property> out;
  out.push_back(
      make_property(meta("P.fuzzy.weight_sum", "eq. (4): denominator", {PaperItem::Eq4},
                         "the rule weights of eq. (4) sum to a positive number, also far outside the universes",
                         "sum of rule weights", false),
                    fuzzy_case(f), bind(static_cast<Eval>(eval_fuzzy_weight_sum)), classes));
  out.push_back(make_property(
      meta("P.fuzzy.lambda_range", "eq. (4), Figure 2: output range", {PaperItem::Eq4, PaperItem::Figure2},
           "lambda stays within [S, L] of the configured singletons", "distance of lambda outside [S, L]"),
      fuzzy_case(f), bind(static_cast<Eval>(eval_fuzzy_lambda_range)), classes));
  out.push_back(make_property(meta("P.fuzzy.continuity", "eq. (4): continuity", {PaperItem::Eq4},
                                   "lambda changes by at most 1e-3 of its range under steps of 1e-6 universes, "
                                   "also at the set centres",
                                   "|delta lambda| for a tiny step"),
                              fuzzy_step_case(f), bind(static_cast<Eval>(eval_fuzzy_continuity)), step_classes));
  out.push_back(make_property(
      meta("P.fuzzy.lipschitz", "eq. (4), eq. (9): Lipschitz bound of lambda", {PaperItem::Eq4, PaperItem::Eq9},
           "|lambda(x2) - lambda(x1)| <= slope_e |de| + slope_ed |ded| (fuzzy_slope_bound_*)", "|delta lambda|"),
      fuzzy_case(f), bind(static_cast<Eval>(eval_fuzzy_lipschitz)), classes));
  out.push_back(
      make_property(meta("P.fuzzy.rate_bound", "eq. (9): beta2 >= |lambda_dot|", {PaperItem::Eq9},
                         "|lambda_dot| <= slope_e |ed| + slope_ed |edd|, the bound O9 uses for beta2", "|lambda_dot|"),
                    fuzzy_case(f), bind(static_cast<Eval>(eval_fuzzy_rate_bound)), classes));
  return out;
}

}  // namespace afsmc::properties
