#include "reports/errata.hpp"

#include <cmath>

#include "campaign/groups.hpp"
#include "common/evidence_text.hpp"
#include "common/text_format.hpp"
#include "control/controller_config.hpp"
#include "model/model.hpp"

namespace afsmc::reports {
namespace {

const char* const kPrintedRef = campaign::groups::kPrintedReference;
const char* const kLagrangianRef = campaign::groups::kLagrangianReference;

std::vector<Erratum> make_errata() {
  std::vector<Erratum> e;
  e.push_back({"eq. (1), friction term",
               {PaperItem::Eq1},
               "F(q)q, and the text calls F(q) \"the vector of the frictions\"; eq. (3) then uses F(q) without q",
               "friction depends on the joint velocities: F(q_dot) (viscous + Coulomb), as implemented",
               {},
               {},
               {}});
  e.push_back({"eq. (1), text",
               {PaperItem::Eq1},
               "\"C(q) in R^{n x n} is the vector of coriolis and centripetal forces\"",
               "C(q, q_dot) is a matrix; C(q, q_dot) q_dot is the vector",
               {},
               {},
               {}});
  e.push_back({"eq. (2), A13 and A31",
               {PaperItem::Eq2},
               "A13 = (m1 + m2) sin(theta1) cos(theta1) q3 but A31 = m1 sin(theta1) cos(theta1)",
               "an inertia matrix is symmetric (eq. (1) says so): M = diag(Iz + m3 (q3 + c3)^2, m2 + m3, m3)",
               {{kPrintedRef, "model.symmetry"}},
               {{kLagrangianRef, "model.symmetry"}},
               {}});
  e.push_back({"eq. (2), A11 and A33",
               {PaperItem::Eq2},
               "A11 = (4 m1 sin(theta1) - 4 m2 cos(theta1)) q3 + I3, A33 = 2 (m1 sin(theta1) + m2 cos(theta1))",
               "an inertia matrix is positive definite over the whole workspace; the printed one is indefinite over "
               "much of it (A11 < 0 for small theta1) and stops the paper's own Section 4 run on its way to the target",
               {{kPrintedRef, "model.positive_definite"}, {campaign::groups::kErrata, "errata.eq2.printed_simulation"}},
               {{kLagrangianRef, "model.positive_definite"}},
               {}});
  Erratum a22{"eq. (2), A22 against D2",
              {PaperItem::Eq2},
              "A22 = m3 (the carriage's inertia) but D2 = g (m2 + m3) (its weight)",
              "the carriage q2 moves the masses m2 + m3, so both its inertia and its weight are those of m2 + m3: "
              "M22 = m2 + m3 (the consistent model)",
              {},
              {},
              {}};
  a22.fact = [](const campaign::Results& r, ErratumStatus& status) {
    const model::Model<double> printed(model::Variant::Printed, r.study.plant.params);
    const Vec3<double> q(0.0, 1.0, 1.0);
    const double a = printed.M(q)(1, 1), g = r.study.plant.params.g;
    const double b = g > 0 ? printed.G(q)[1] / g : std::nan("");
    status = !std::isfinite(b)                                     ? ErratumStatus::Undecided
             : std::abs(a - b) > 1e-9 * std::max(1.0, std::abs(b)) ? ErratumStatus::Confirmed
                                                                   : ErratumStatus::NotConfirmed;
    return "the printed model's M22 = " + fmt_num(a, 9) + " kg, its G2 / g = " + fmt_num(b, 9) +
           " kg: the carriage's inertia and its weight use different masses (fact: arithmetic on eq. (2))";
  };
  e.push_back(std::move(a22));
  e.push_back({"eq. (2), B and C (velocity terms)",
               {PaperItem::Eq2},
               "coefficients depending on theta1, although the column's axis is parallel to gravity",
               "the velocity terms follow from M through the Christoffel symbols, and the model conserves energy: "
               "C q_dot = [2 m3 (q3 + c3) q3_dot theta1_dot, 0, -m3 (q3 + c3) theta1_dot^2]",
               {{kPrintedRef, "model.christoffel"}, {kPrintedRef, "model.energy_balance"}},
               {{kLagrangianRef, "model.christoffel"}, {kLagrangianRef, "model.energy_balance"}},
               {}});
  e.push_back({"eq. (2), B13",
               {PaperItem::Eq2},
               "\"B13 = -m1 cos(theta1) + m2 sin(theta)\": sin(theta) without an index",
               "read as sin(theta1) (model/printed_model.hpp); no computation can decide a missing index",
               {},
               {},
               {}});
  e.push_back({"eq. (2), list of zeros",
               {PaperItem::Eq2},
               "\"C11 = C13 = B21 = C22 = ...\": B21 is listed among the zeros of C",
               "read as C21 = 0 (B21 = 0 is already listed with B's zeros)",
               {},
               {},
               {}});
  e.push_back({"text under eq. (2)",
               {PaperItem::Eq2},
               "\"I3 = 1 (kg/m^2) is the moment of inertia of joint 3\"",
               "a moment of inertia is in kg m^2, and it is the inertia about the column (joint 1), lumped as Iz",
               {},
               {},
               {}});
  Erratum table1{"Table 1",
                 {},
                 "m1 = 36.367405 kg listed as the mass of joint 1",
                 "m1 = m2 + m3 exactly: the mass the column carries, not a separate link; the consistent model does "
                 "not use m1",
                 {},
                 {},
                 {}};
  table1.fact = [](const campaign::Results& r, ErratumStatus& status) {
    const auto& p = r.study.plant.params;
    const double d = p.m1 - (p.m2 + p.m3);
    status = std::abs(d) <= 1e-9 * std::abs(p.m1) ? ErratumStatus::Confirmed : ErratumStatus::NotConfirmed;
    return "m1 - (m2 + m3) = " + fmt_num(d, 6) + " kg with the configured masses (m1 = " + fmt_num(p.m1, 9) +
           ", m2 = " + fmt_num(p.m2, 9) + ", m3 = " + fmt_num(p.m3, 9) + ")";
  };
  e.push_back(std::move(table1));
  e.push_back({"eq. (3), the term in lambda",
               {PaperItem::Eq3},
               "tau = M(q)[q_dd_des - lambda e_dot] + C q_dot + F + G + K sign(s)",
               "from s_dot = e_dd + lambda_dot e + lambda e_dot the equivalent control needs +lambda e_dot: the "
               "derived law (control/, law = derived) is tau = M[q_dd_des + lambda e_dot] + C q_dot + F + G + "
               "K sw(s), with no lambda_dot term (s^T M lambda_dot e stays in eq. (8) for K to dominate); "
               "tau_derived - tau_printed = 2 M lambda e_dot",
               {{campaign::groups::kErrata, "errata.eq3.printed_law.O8"},
                {campaign::groups::kErrata, "errata.eq3.printed_law.simulation"}},
               {{campaign::groups::kErrata, "errata.eq3.derived_law.O8"},
                {campaign::groups::kErrata, "errata.eq3.derived_law.simulation"}},
               {}});
  Erratum fig2{"Figure 2, header",
               {PaperItem::Figure2},
               "the rule table's header reads \"e_dot(t) \\ e_dot(t)\"",
               "one of the two is e: rows are read as e, columns as e_dot (the rules say \"IF e is [A] AND e_dot is "
               "[B]\")",
               {},
               {},
               {}};
  fig2.fact = [](const campaign::Results&, ErratumStatus& status) {
    int differ = 0;
    for (int a = 0; a < 5; ++a)
      for (int b = 0; b < 5; ++b) differ += control::kFigure2Rules[a][b] != control::kFigure2Rules[b][a];
    status = ErratumStatus::Editorial;
    return std::to_string(differ) + " of the 25 entries change when the table is transposed, so the reading matters";
  };
  e.push_back(std::move(fig2));
  Erratum symmetry{"Figure 2, point symmetry",
                   {PaperItem::Figure2},
                   "the 5 x 5 rule table (rows e, columns e_dot, as the rules read)",
                   "lambda(e, e_dot) = lambda(-e, -e_dot) in every cell, as in the table's other pairs; the study "
                   "runs the table as printed",
                   {},
                   {},
                   {}};
  symmetry.fact = [](const campaign::Results&, ErratumStatus& status) {
    const auto breaks = point_symmetry_breaks(control::kFigure2Rules);
    status = breaks.empty() ? ErratumStatus::NotConfirmed : ErratumStatus::Confirmed;
    return point_symmetry_text(control::kFigure2Rules, breaks) + " (fact: read off the printed table)";
  };
  symmetry.kind = FaultKind::Misprint;  // most likely: the other 9 mirror pairs agree
  e.push_back(std::move(symmetry));
  e.push_back({"eq. (5) with the printed M",
               {PaperItem::Eq5},
               "V = 1/2 s^T M s, \"the Lyapunov function\", with the M of eq. (2)",
               "a Lyapunov function needs M symmetric positive definite: the printed M is indefinite over much of "
               "the workspace, so V takes both signs there; with the consistent M (positive definite) it is one",
               {{kPrintedRef, "model.positive_definite"}},
               {{kLagrangianRef, "model.positive_definite"}},
               {}});
  e.back().kind = FaultKind::Consequence;  // of eq. (2)'s M
  e.push_back({"eq. (6)",
               {PaperItem::Eq6},
               "dV/dt = s^T M_dot s + 1/2 s^T M_dot s",
               "dV/dt = s^T M s_dot + 1/2 s^T M_dot s (product rule on V = 1/2 s^T M s with M symmetric)",
               {{campaign::groups::kObligations, "O6", RefTest::FigurePositive, "points_printed_form_wrong"}},
               {{campaign::groups::kObligations, "O6"}},
               {}});
  e.back().kind = FaultKind::Misprint;  // the next step uses the evident reading
  e.push_back({"eq. (7)",
               {PaperItem::Eq7},
               "M_dot s = M(e_dd + lambda_dot e + lambda e_dot)",
               "M s_dot = M(e_dd + lambda_dot e + lambda e_dot): the derivative is on s, not on M",
               {{campaign::groups::kObligations, "O7", RefTest::FigurePositive, "points_printed_form_wrong"}},
               {{campaign::groups::kObligations, "O7"}},
               {}});
  e.back().kind = FaultKind::Misprint;  // the next step uses the evident reading
  e.push_back({"eq. (8), the norm",
               {PaperItem::Eq8},
               "\"Given that s^T sign(s) = ||s||\"",
               "s^T sign(s) = sum |s_i| = ||s||_1, the 1-norm, not the Euclidean norm of eq. (9); with K diagonal, "
               "s^T K sign(s) = sum K_i |s_i|, which is what eq. (8) writes",
               {},
               {},
               {}});
  e.push_back({"eq. (8), the lambda_dot term",
               {PaperItem::Eq8},
               "s^T lambda_dot M e",
               "s^T M lambda_dot e (M multiplies s_dot). The two orders agree when M and lambda_dot commute, as "
               "in the consistent model (both diagonal), so no check on it can tell them apart; O8 checks the "
               "correct order",
               {},
               {},
               {}});
  e.push_back({"eq. (9)",
               {PaperItem::Eq9},
               "\"dV/dt = -sum K_i |s_i| + beta2 |s| |M| |e| + 1/2 beta1 |s|^2\" written with \"=\"",
               "an upper bound: dV/dt <= the right-hand side (norm inequalities); the equality fails wherever "
               "max(dV/dt - RHS(9)) < 0",
               {{campaign::groups::kObligations, "O9.bound", RefTest::WorstNegative, ""}},
               {{campaign::groups::kObligations, "O9.bound"}},
               {}});
  e.push_back({"eqs. (9) and (10), the disturbance",
               {PaperItem::Eq9, PaperItem::Eq10},
               "eq. (9) bounds dV/dt without any f_ext term, and (10) asks nothing of K against f_ext, although eq. "
               "(1) has f_ext and Section 4 runs with disturbances",
               "dV/dt <= -sum K_i s_i sw(s_i) + sum f_max,i |s_i| + beta2 mu |s| |e| + 1/2 beta1 |s|^2: the bound "
               "needs the disturbance term and (10) needs K_i > f_max,i",
               {{campaign::groups::kErrata, "errata.eq9.disturbance"}},
               {},
               {}});
  e.push_back({"eq. (10), the conclusion",
               {PaperItem::Eq10},
               "\"To ensure asymptotic stability\" ... \"confirming system stability via Lyapunov theory\"",
               "V decreasing shows s -> 0 (with sign switching) or |s_i| -> a neighbourhood of phi_i (with sat or "
               "tanh: ultimate boundedness, not asymptotic stability); e -> 0 (or |e_i| <= phi_i / lambda_min) "
               "needs one more step, s = e_dot + lambda e being a stable filter of e for lambda >= lambda_min > 0, "
               "which the paper does not make (the suite checks it: P.loop.ultimate_error, R.settling)",
               {},
               {},
               {}});
  e.push_back({"eq. (10) and the sentence after it",
               {PaperItem::Eq10},
               "\"This ensures dV/dt < 0 for all s != 0\"",
               "with a fixed K the right-hand side of (10) grows with |s|^2 and with K itself (beta2 through "
               "lambda_dot) while sum K_i |s_i| grows with |s|: (10) can hold only on a bounded set, and with sat/tanh "
               "only outside the boundary layer. Decided on the paper's scope (the model workspace, all s), not on "
               "the study's region; what the study's region supports is O10 (see the K analysis)",
               {{campaign::groups::kErrata, "errata.eq10.global"}},
               {},
               {}});
  e.push_back({"Section 4, text",
               {},
               "\"the ASMC controller ensures fast and accurate tracking\"",
               "the controller is the AFSMC of Section 3",
               {},
               {},
               {}});
  e.push_back({"Section 4, text",
               {},
               "\"Figures 2 and 3 depict the joint responses and tracking errors\"",
               "Figures 3 and 4 (Figure 2 is the rule table)",
               {},
               {},
               {}});
  return e;
}

std::string cell_name(int e, int ed) {
  static const char* const in[5] = {"NL", "NS", "ZE", "PS", "PL"};
  return std::string("(") + in[e] + ", " + in[ed] + ")";
}

bool matches(const std::string& pattern, const std::string& id) {
  if (!pattern.empty() && pattern.back() == '*') return id.rfind(pattern.substr(0, pattern.size() - 1), 0) == 0;
  return id == pattern;
}

std::string describe(const Evidence& e) {
  return md_code(e.id) + " " + to_string(e.verdict) + " (" + md_escape(key_figure(e)) + ")";
}

}  // namespace

const char* to_string(ErratumStatus s) {
  switch (s) {
    case ErratumStatus::Confirmed: return "confirmed";
    case ErratumStatus::NotConfirmed: return "not confirmed";
    case ErratumStatus::Undecided: return "undecided";
    case ErratumStatus::Editorial: return "editorial";
  }
  return "undecided";
}

std::vector<std::pair<RuleCell, RuleCell>> point_symmetry_breaks(const control::RuleTable& t) {
  std::vector<std::pair<RuleCell, RuleCell>> out;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) {
      const int ma = 4 - a, mb = 4 - b;
      if (a * 5 + b >= ma * 5 + mb) continue;  // each mirror pair once; the centre is its own mirror
      const auto at = [&](int i, int j) { return t[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]; };
      if (at(a, b) != at(ma, mb)) out.push_back({{a, b}, {ma, mb}});
    }
  return out;
}

std::string point_symmetry_text(const control::RuleTable& t, const std::vector<std::pair<RuleCell, RuleCell>>& breaks) {
  static const char* const outs[5] = {"S", "MS", "M", "ML", "L"};
  const auto at = [&](const RuleCell& c) {
    return outs[t[static_cast<std::size_t>(c[0])][static_cast<std::size_t>(c[1])]];
  };
  std::string s = std::to_string(breaks.size()) + " of the 12 mirror pairs differ";
  for (std::size_t i = 0; i < breaks.size(); ++i) {
    const auto& [c, m] = breaks[i];
    s += (i ? "; " : ": ") + cell_name(c[0], c[1]) + " = " + at(c) + " vs " + cell_name(m[0], m[1]) + " = " + at(m);
  }
  return s;
}

FaultKind most_serious(FaultKind a, FaultKind b) { return static_cast<int>(a) <= static_cast<int>(b) ? a : b; }

const std::vector<Erratum>& errata_list() {
  static const std::vector<Erratum> list = make_errata();
  return list;
}

const Erratum* erratum_checked_by(const std::string& group_key, const Evidence& e) {
  for (const auto& er : errata_list())
    for (const auto& ref : er.printed_checks)
      if (ref.group == group_key && matches(ref.id, e.id)) return &er;
  return nullptr;
}

std::vector<const Evidence*> find_evidence(const campaign::Results& r, const EvidenceRef& ref) {
  std::vector<const Evidence*> out;
  if (const campaign::EvidenceGroup* g = r.group(ref.group))
    for (const auto& e : g->items)
      if (matches(ref.id, e.id)) out.push_back(&e);
  return out;
}

ErratumFinding judge_erratum(const Erratum& er, const campaign::Results& r) {
  ErratumFinding f;
  f.erratum = er;
  if (er.fact) {
    f.finding = er.fact(r, f.status);
    return f;
  }
  if (er.printed_checks.empty() && er.derived_checks.empty()) {
    f.status = ErratumStatus::Editorial;
    f.finding = "text only: no computation decides it";
    return f;
  }
  bool missing = false, printed_holds = false, printed_undecided = false, derived_ok = true;
  std::vector<std::string> parts;
  auto visit = [&](const std::vector<EvidenceRef>& refs, bool printed_side) {
    for (const auto& ref : refs) {
      const auto ev = find_evidence(r, ref);
      if (ev.empty()) {
        missing = true;
        parts.push_back(md_code(ref.id) + " not run");
        continue;
      }
      for (const Evidence* e : ev) {
        const std::string who = ref.group == kPrintedRef      ? "printed model: "
                                : ref.group == kLagrangianRef ? "consistent model: "
                                                              : "";
        // What this evidence says of the printed form: FAIL (wrong), PASS (holds) or INCONCLUSIVE.
        Verdict printed = e->verdict;
        if (ref.test == RefTest::FigurePositive) {
          const auto it = e->figures.find(ref.figure);
          const double x = it == e->figures.end() ? std::nan("") : it->second;
          printed = std::isnan(x) || e->samples == 0 ? Verdict::Inconclusive : x > 0 ? Verdict::Fail : Verdict::Pass;
          parts.push_back(md_code(e->id) + ": " + md_escape(ref.figure) + " = " + fmt_num(x));
        } else if (ref.test == RefTest::WorstNegative) {
          printed = !std::isfinite(e->worst)             ? Verdict::Inconclusive
                    : e->worst < -std::abs(e->tolerance) ? Verdict::Fail
                                                         : Verdict::Pass;
          parts.push_back(md_code(e->id) + ": " + md_escape(e->worst_label) + " = " + fmt_num(e->worst) +
                          md_escape(" (< 0: the sides differ)"));
        } else {
          parts.push_back(who + describe(*e));
        }
        if (printed_side) {
          if (printed == Verdict::Pass) printed_holds = true;
          if (printed == Verdict::Inconclusive) printed_undecided = true;
        } else if (e->verdict != Verdict::Pass) {
          derived_ok = false;
        }
      }
    }
  };
  visit(er.printed_checks, true);
  visit(er.derived_checks, false);
  if (missing || printed_undecided) f.status = ErratumStatus::Undecided;
  else if (printed_holds) f.status = ErratumStatus::NotConfirmed;
  else f.status = derived_ok ? ErratumStatus::Confirmed : ErratumStatus::Undecided;
  for (std::size_t i = 0; i < parts.size(); ++i) f.finding += (i ? "; " : "") + parts[i];
  return f;
}

std::vector<ErratumFinding> judge_errata(const campaign::Results& r) {
  std::vector<ErratumFinding> out;
  for (const auto& e : errata_list()) out.push_back(judge_erratum(e, r));
  return out;
}

}  // namespace afsmc::reports
