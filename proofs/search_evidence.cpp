#include <cmath>
#include <sstream>

#include "proofs/obligations.hpp"

namespace afsmc::proofs {

void record_search(Evidence& e, const SearchOutcome& o, const std::string& worst_label, const std::string& prefix) {
  e.solver_runs += o.solver_runs;
  e.samples += o.sampling_evaluations;
  const auto lines = o.status_lines();
  for (const auto& l : lines) e.solver_status.push_back(worst_label + " | " + l);
  e.figures[prefix + "ipopt_best"] = o.ipopt_best;
  e.figures[prefix + "sampling_best"] = o.sampling_best;
  e.figures[prefix + "ipopt_evaluations"] = static_cast<double>(o.ipopt_evaluations);
  e.figures[prefix + "sampling_evaluations"] = static_cast<double>(o.sampling_evaluations);
  e.figures[prefix + "sampling_points_in_domain"] = static_cast<double>(o.sampling_in_domain);
  e.figures[prefix + "sampling_points_not_evaluable"] = static_cast<double>(o.sampling_not_evaluable);
  e.figures[prefix + "solver_runs"] = static_cast<double>(o.solver_runs);
  e.figures[prefix + "solver_runs_converged"] = static_cast<double>(o.converged_runs);
  e.figures[prefix + "cells"] = static_cast<double>(o.cells);
  e.figures[prefix + "solver_retries"] = static_cast<double>(o.retries);

  std::ostringstream note;
  note.precision(8);
  if (o.ipopt_found() && o.sampling_found()) {
    const bool ipopt_worse = o.maximize ? o.ipopt_best >= o.sampling_best : o.ipopt_best <= o.sampling_best;
    note << (ipopt_worse ? "Ipopt found the worse case: " : "Ipopt did NOT find the worse case, sampling did: ")
         << "Ipopt " << o.ipopt_best << " (" << o.ipopt_evaluations << " evaluations, cell " << o.ipopt_cell
         << ") vs sampling " << o.sampling_best << " (" << o.sampling_evaluations << " evaluations)";
  } else if (o.ipopt_found()) {
    note << "Ipopt " << o.ipopt_best << "; sampling found no point of the domain in " << o.sampling_evaluations
         << " draws";
  } else if (o.sampling_found()) {
    note << "Ipopt returned no usable optimum; sampling " << o.sampling_best;
  } else {
    note << "no point of the domain was evaluated";
  }
  e.notes.push_back(worst_label + ": " + note.str());
  if (!o.all_converged()) {
    e.notes.push_back(worst_label + ": " + std::to_string(o.solver_runs - o.converged_runs) + " of " +
                      std::to_string(o.solver_runs) + " Ipopt starts did not converge to a usable optimum");
  }
  if (o.sampling_not_evaluable > 0)
    e.notes.push_back(worst_label + ": " + std::to_string(o.sampling_not_evaluable) +
                      " sampled points could not be evaluated (the plant refused M(q))");
}

bool search_reliable(const SearchOutcome& o) { return o.found() && o.all_converged() && o.sampling_not_evaluable == 0; }

void fill_from_search(Evidence& e, const SearchOutcome& o, double tolerance, const std::string& worst_label) {
  e.worst_label = worst_label;
  e.tolerance = tolerance;
  e.strength = Strength::Searched;
  record_search(e, o, worst_label, "");

  if (!o.found()) {
    e.worst = std::numeric_limits<double>::quiet_NaN();
    e.verdict = Verdict::Inconclusive;
    return;
  }
  e.worst = o.best();
  e.counterexample = describe_point(o.best_point());
  const bool violated = o.maximize ? e.worst > tolerance : e.worst < tolerance;
  if (violated) {
    e.verdict = Verdict::Fail;
  } else if (!search_reliable(o)) {
    e.verdict = Verdict::Inconclusive;
  } else {
    e.verdict = Verdict::Pass;
  }
}

}  // namespace afsmc::proofs
