#pragma once
// How a branch-and-bound run enters its certificate's evidence, for every certificate alike: its boxes
// (summed into samples), the figures <prefix>boxes, open_boxes, unevaluable_boxes, budget_exhausted,
// time_capped, a solver status line and a note for each stop short of closing. `prefix` names the run
// ("" for a certificate's only run, "eta.joint1." for one of several).
#include <string>

#include "certify/branch_bound.hpp"
#include "common/evidence.hpp"

namespace afsmc::certify {

inline void record_run(Evidence& e, const Result& r, const std::string& prefix) {
  e.samples += r.boxes;
  e.figures[prefix + "boxes"] = static_cast<double>(r.boxes);
  e.figures[prefix + "open_boxes"] = static_cast<double>(r.open_boxes);
  e.figures[prefix + "unevaluable_boxes"] = static_cast<double>(r.unevaluable_boxes);
  e.figures[prefix + "budget_exhausted"] = r.budget_exhausted ? 1.0 : 0.0;
  e.figures[prefix + "time_capped"] = r.time_capped ? 1.0 : 0.0;
  e.solver_status.push_back(prefix + "branch-and-bound: " + to_string(r.outcome) + ", " + std::to_string(r.boxes) +
                            " boxes, " + std::to_string(r.open_boxes) + " open");
  if (r.time_capped) e.notes.push_back(prefix + "stopped at the wall-clock cap (certify.max_seconds): INCONCLUSIVE");
  if (r.budget_exhausted) e.notes.push_back(prefix + "stopped at the box budget (certify.max_boxes)");
  if (r.unevaluable_boxes > 0)
    e.notes.push_back(prefix + std::to_string(r.unevaluable_boxes) +
                      " boxes could not be enclosed (the model refused them)");
}

}  // namespace afsmc::certify
