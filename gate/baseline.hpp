#pragma once
// The metrics a later gate compares against: `afsmc baseline --out B` writes them (JSON) with their
// tolerances; `afsmc gate --baseline B` fails when a metric is worse beyond its tolerance. Every metric is
// "lower is better" (errors, settling times, overshoot, torques, chattering, failed runs). A metric that
// cannot be compared (missing now, or measured under other settings) is INCONCLUSIVE, never a pass.
#include <string>
#include <vector>

#include "campaign/results.hpp"
#include "common/evidence.hpp"

namespace afsmc::gate {

struct BaselineMetric {
  std::string name;      // "scenario.constant.joint1.iae", "monte_carlo.joint2.max_steady_state_error", ...
  double value = 0.0;    // NaN: undefined in the baseline run (e.g. never settled); null in the JSON
  double rel_tol = 0.1;  // worse when current > value·(1 + rel_tol) + abs_tol
  double abs_tol = 0.0;
  std::string context;  // the settings it was measured under; must match to compare ("" = any)
};

struct Baseline {
  std::string study;
  std::string config_hash;  // of the configuration the baseline was made from (information only)
  std::vector<BaselineMetric> metrics;
};

// The current metrics of a result, with the default tolerances (per kind, see baseline.cpp).
std::vector<BaselineMetric> current_metrics(const campaign::Results& r);
Baseline make_baseline(const campaign::Results& r);

std::string baseline_to_json(const Baseline& b);
// Strict: InputError(field, reason) naming `source` and the JSON path of what is wrong (missing key,
// wrong type, negative tolerance, duplicate name, unknown format).
Baseline parse_baseline(const std::string& text, const std::string& source);
// InputError("--baseline", ...) when the file cannot be read, too (a gate given a bad file is bad input).
Baseline load_baseline(const std::string& path);

struct MetricComparison {
  std::string name;
  double baseline = 0.0, current = 0.0, limit = 0.0;  // limit = value·(1 + rel_tol) + abs_tol
  Verdict verdict = Verdict::Inconclusive;
  std::string note;  // why, in words
};

// One comparison per baseline metric, in the baseline's order.
std::vector<MetricComparison> compare_to_baseline(const Baseline& b, const campaign::Results& r);

}  // namespace afsmc::gate
