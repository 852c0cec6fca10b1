#include "certify/point_conditions.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "certify/region_enclosure.hpp"
#include "proofs/region_point.hpp"

namespace afsmc::certify {

bool ConditionAtPoint::holds() const {
  if (!evaluated || !asked || std::isnan(value)) return false;
  if (relation == "< 0") return value < 0;
  if (relation == "<= 0") return value <= 0;
  if (relation == "> 0") return value > 0;
  return false;
}

bool ConditionAtPoint::violated() const { return evaluated && asked && !holds(); }

const std::vector<std::string>& point_variable_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const char* b : {"q", "qd", "e", "ed", "qdd_des", "f_ext"})
      for (int i = 1; i <= 3; ++i) n.push_back(b + std::to_string(i));
    for (const char* d : {"dev_m1", "dev_m2", "dev_m3", "dev_Iz"}) n.push_back(d);
    return n;
  }();
  return names;
}

namespace {

std::string num(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

}  // namespace

PointEvaluation evaluate_at(const proofs::ProofSystem& sys, const std::vector<double>& x,
                            const std::optional<proofs::Constants>& constants) {
  PointEvaluation out;
  const Box region = region_box(sys.region);
  for (std::size_t j = 0; j < x.size() && j < region.lo.size(); ++j)
    if (!(x[j] >= region.lo[j] && x[j] <= region.hi[j]))
      out.outside.push_back(point_variable_names()[j] + " = " + num(x[j]) + " not in [" + num(region.lo[j]) + ", " +
                            num(region.hi[j]) + "]");
  const proofs::ClosedLoopPoint<double> c = proofs::closed_loop(sys, proofs::unpack_point(x));
  out.loop = c;
  out.ok = c.ok;
  const SlidingDomain d = sliding_domain(sys);
  const bool in_d = in_domain(d, c.u.s);
  const std::string d_text =
      "D: some |s_i| >= t_i, t = [" + num(d.t[0]) + ", " + num(d.t[1]) + ", " + num(d.t[2]) + "]";
  auto add = [&](std::string id, std::string eq, std::string quantity, std::string relation, double value, bool asked,
                 std::string where) {
    out.conditions.push_back({.id = std::move(id),
                              .equation = std::move(eq),
                              .quantity = std::move(quantity),
                              .relation = std::move(relation),
                              .value = value,
                              .asked = asked,
                              .where = std::move(where)});
  };
  // eq. (5): V = ½ sᵀMs is a Lyapunov candidate where M is positive definite.
  const Mat3<double> sym = 0.5 * (c.M + c.M.transpose());
  const double lmin = Eigen::SelfAdjointEigenSolver<Mat3<double>>(sym, Eigen::EigenvaluesOnly).eigenvalues()(0);
  add("O5.positive_definite", "eq. (5)", "lambda_min((M + M^T)/2)", "> 0", lmin, true, "everywhere");
  if (!c.ok) return out;
  add("O10.decrease", "eq. (10)", "dV/dt", "< 0", c.Vdot, in_d, d_text);
  if (constants) {
    add("O9.bound", "eq. (9)", "dV/dt - RHS(9)", "<= 0", proofs::vdot_minus_rhs_eq9(sys, *constants, c), in_d, d_text);
    add("O10.adequacy", "eq. (10)", "RHS(10) - LHS(10)", "< 0",
        proofs::rhs_eq10(*constants, c) - proofs::switching_power(sys, c), in_d, d_text);
  } else {
    for (const char* id : {"O9.bound", "O10.adequacy"}) {
      add(id, id[1] == '9' ? "eq. (9)" : "eq. (10)", id[1] == '9' ? "dV/dt - RHS(9)" : "RHS(10) - LHS(10)",
          id[1] == '9' ? "<= 0" : "< 0", std::nan(""), in_d, d_text);
      out.conditions.back().evaluated = false;
    }
  }
  // eq. (7) along the motion: the sliding condition of R.reaching where |s_i| >= phi_i.
  const auto& phi = sys.controller.switching.phi;
  for (int i = 0; i < 3; ++i) {
    const double sign = c.u.s[i] > 0 ? 1.0 : c.u.s[i] < 0 ? -1.0 : 0.0;
    add("R.reaching.joint" + std::to_string(i + 1), "eq. (7)", "sign(s_" + std::to_string(i + 1) + ") ds/dt", "< 0",
        sign * c.sdot_true[i], std::abs(c.u.s[i]) >= phi[i],
        "|s_" + std::to_string(i + 1) + "| >= phi = " + num(phi[i]));
  }
  return out;
}

}  // namespace afsmc::certify
