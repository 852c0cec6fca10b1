#pragma once
// Every condition of the stability argument evaluated at one point of the region, in double, with the same
// templated closed loop as the searches (proofs/closed_loop.hpp) and the same sliding domain D as the
// certificates (certify/region_enclosure.hpp): what `afsmc eval` prints to replay a counterexample.
#include <optional>
#include <string>
#include <vector>

#include "proofs/closed_loop.hpp"
#include "proofs/paper_terms.hpp"

namespace afsmc::certify {

struct ConditionAtPoint {
  std::string id;        // the obligation or certificate it replays: "O10.decrease", "R.reaching.joint2", ...
  std::string equation;  // "eq. (10)"
  std::string quantity;  // "dV/dt"
  std::string relation;  // "< 0", "> 0", "<= 0"
  double value = 0.0;
  bool asked = true;      // the point lies where the condition is asked (D, |s_i| >= phi_i); else not judged
  bool evaluated = true;  // false: needs constants that were not given
  std::string where;      // where it is asked, in words
  bool holds() const;     // evaluated, asked and the relation holds (NaN never holds)
  bool violated() const;  // evaluated, asked and the relation fails
};

struct PointEvaluation {
  bool ok = false;  // the closed loop could be evaluated (M regular and positive definite)
  proofs::ClosedLoopPoint<double> loop;
  std::vector<std::string> outside;  // each variable outside the region: "q3 = 3.8 not in [2.64, 3.64]"
  std::vector<ConditionAtPoint> conditions;
};

// The names of the 22 region variables as `afsmc eval --point` takes them (q1..q3, qd1.., e1.., ed1..,
// qdd_des1.., f_ext1.., dev_m1, dev_m2, dev_m3, dev_Iz), in proofs/region_point.hpp's order.
const std::vector<std::string>& point_variable_names();

PointEvaluation evaluate_at(const proofs::ProofSystem& sys, const std::vector<double>& x,
                            const std::optional<proofs::Constants>& constants);

}  // namespace afsmc::certify
