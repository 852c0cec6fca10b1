#include "gate/baseline.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "common/errors.hpp"
#include "common/evidence_json.hpp"
#include "common/file_io.hpp"
#include "common/json_input.hpp"
#include "common/limits.hpp"
#include "common/special_values.hpp"
#include "common/text_format.hpp"

namespace afsmc::gate {
namespace {

constexpr const char* kFormat = "afsmc-baseline";
constexpr int kFormatVersion = 1;

// Default tolerances per metric kind: 10 % plus a floor of the order of the numerical resolution (the
// sample time for times, 0.1 percentage points for overshoot), so that a metric at 0 may stay at ~0.
struct Tolerance {
  double rel, abs;
};
Tolerance tolerance_of(const std::string& kind) {
  if (kind == "settling_time") return {0.1, 0.01};
  if (kind == "overshoot_pct") return {0.1, 0.1};
  if (kind == "chattering") return {0.25, 1e-3};
  if (kind == "runs_failed") return {0.0, 0.0};
  if (kind == "lyapunov_increases") return {0.0, 0.0};
  return {0.1, 1e-6};
}

BaselineMetric metric(const std::string& name, const std::string& kind, double value, const std::string& context) {
  const Tolerance t = tolerance_of(kind);
  return {name, value, t.rel, t.abs, context};
}

// The per-joint metrics a change of the controller must not make worse.
const char* const kJointMetrics[] = {"iae",         "settling_time", "overshoot_pct", "steady_state_error",
                                     "peak_torque", "chattering"};

double joint_value(const sim::JointMetrics& j, const std::string& name) {
  for (const auto& f : sim::joint_metric_fields())
    if (name == f.name) return j.*f.value;
  return kNaN;
}

[[noreturn]] void bad(const std::string& source, const std::string& path, const std::string& reason) {
  throw InputError(source + ":" + path, reason);
}

double number_at(const nlohmann::json& j, const std::string& key, const std::string& source, const std::string& path,
                 bool allow_null) {
  if (!j.contains(key)) bad(source, path + "." + key, "missing");
  const auto& v = j.at(key);
  if (v.is_null() && allow_null) return kNaN;
  if (!v.is_number()) bad(source, path + "." + key, allow_null ? "expected a number or null" : "expected a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) bad(source, path + "." + key, "not finite");
  return x;
}

std::string string_at(const nlohmann::json& j, const std::string& key, const std::string& source,
                      const std::string& path) {
  if (!j.contains(key)) bad(source, path + "." + key, "missing");
  if (!j.at(key).is_string()) bad(source, path + "." + key, "expected a string");
  return j.at(key).get<std::string>();
}

}  // namespace

std::vector<BaselineMetric> current_metrics(const campaign::Results& r) {
  std::vector<BaselineMetric> out;
  for (const auto& run : r.runs) {
    if (!run.under_test) continue;
    const std::string context = "controller=" + run.controller;
    const std::string base = "scenario." + run.scenario + ".";
    for (int i = 0; i < 3; ++i) {
      const auto& j = run.metrics.joint[static_cast<std::size_t>(i)];
      for (const char* m : kJointMetrics) {
        const double v = run.ok ? joint_value(j, m) : std::numeric_limits<double>::infinity();
        out.push_back(metric(base + "joint" + std::to_string(i + 1) + "." + m, m, v, context));
      }
    }
    out.push_back(metric(base + "lyapunov_increases", "lyapunov_increases",
                         run.ok ? run.metrics.lyapunov_increases : std::numeric_limits<double>::infinity(), context));
  }
  const campaign::MonteCarloReport& mc = r.monte_carlo;
  if (mc.ran) {
    const std::string context = "controller=" + r.controller + ";monte_carlo.runs=" + std::to_string(mc.config.runs) +
                                ";monte_carlo.seed=" + std::to_string(mc.config.seed) +
                                ";monte_carlo.scenario=" + mc.scenario;
    out.push_back(metric("monte_carlo.runs_failed", "runs_failed", mc.summary.failures, context));
    for (const auto& st : mc.summary.metrics) {
      if (st.name != "iae" && st.name != "steady_state_error" && st.name != "peak_torque") continue;
      for (int i = 0; i < 3; ++i)
        out.push_back(metric("monte_carlo.joint" + std::to_string(i + 1) + ".max_" + st.name, st.name,
                             st.max[static_cast<std::size_t>(i)], context));
    }
  }
  return out;
}

Baseline make_baseline(const campaign::Results& r) { return {r.study_name, r.repro.config_hash, current_metrics(r)}; }

std::string baseline_to_json(const Baseline& b) {
  nlohmann::json metrics = nlohmann::json::array();
  for (const auto& m : b.metrics)
    metrics.push_back({{"name", m.name},
                       {"value", std::isinf(m.value) ? nlohmann::json("inf") : number_or_null(m.value)},
                       {"rel_tol", m.rel_tol},
                       {"abs_tol", m.abs_tol},
                       {"context", m.context}});
  nlohmann::json j{{"format", kFormat},
                   {"format_version", kFormatVersion},
                   {"study", b.study},
                   {"config_hash_fnv1a64", b.config_hash},
                   {"comment",
                    "afsmc baseline: a metric is worse when current > value * (1 + rel_tol) + abs_tol; every metric "
                    "is lower-is-better; null = undefined in the baseline run (e.g. never settled); \"inf\" = the run "
                    "failed. Edit rel_tol/abs_tol to tighten or loosen."},
                   {"metrics", metrics}};
  return j.dump(2) + "\n";
}

Baseline parse_baseline(const std::string& text, const std::string& source) {
  // Not JSON, a number outside the double range, too deep: bad input naming the field (source:$.metrics[2].value).
  const nlohmann::json j = parse_json_text(text, source + ":$");
  if (!j.is_object()) bad(source, "$", "expected a JSON object");
  if (string_at(j, "format", source, "$") != kFormat)
    bad(source, "$.format", std::string("expected \"") + kFormat + "\"");
  const double version = number_at(j, "format_version", source, "$", false);
  if (version != kFormatVersion) bad(source, "$.format_version", "unsupported version " + fmt_num(version));
  Baseline b;
  b.study = string_at(j, "study", source, "$");
  b.config_hash = j.contains("config_hash_fnv1a64") && j["config_hash_fnv1a64"].is_string()
                      ? j["config_hash_fnv1a64"].get<std::string>()
                      : "";
  if (!j.contains("metrics") || !j["metrics"].is_array()) bad(source, "$.metrics", "expected an array");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < j["metrics"].size(); ++i) {
    const auto& m = j["metrics"][i];
    const std::string path = "$.metrics[" + std::to_string(i) + "]";
    if (!m.is_object()) bad(source, path, "expected an object");
    BaselineMetric bm;
    bm.name = string_at(m, "name", source, path);
    if (bm.name.empty()) bad(source, path + ".name", "empty");
    if (!seen.insert(bm.name).second) bad(source, path + ".name", "duplicate metric \"" + bm.name + "\"");
    if (m.contains("value") && m["value"].is_string()) {
      if (m["value"].get<std::string>() != "inf") bad(source, path + ".value", "expected a number, null or \"inf\"");
      bm.value = std::numeric_limits<double>::infinity();
    } else {
      bm.value = number_at(m, "value", source, path, true);
    }
    bm.rel_tol = number_at(m, "rel_tol", source, path, false);
    bm.abs_tol = number_at(m, "abs_tol", source, path, false);
    if (bm.rel_tol < 0) bad(source, path + ".rel_tol", "must be >= 0");
    if (bm.abs_tol < 0) bad(source, path + ".abs_tol", "must be >= 0");
    bm.context = m.contains("context") ? string_at(m, "context", source, path) : "";
    b.metrics.push_back(std::move(bm));
  }
  return b;
}

Baseline load_baseline(const std::string& path) {
  std::string text;
  try {
    text = read_text_file(path, "baseline file", limits::kMaxInputFileBytes);
  } catch (const IoError& e) {
    throw InputError("--baseline", e.what());
  }
  if (text.size() > limits::kMaxInputFileBytes)
    throw InputError("--baseline", "larger than " + std::to_string(limits::kMaxInputFileBytes) + " bytes");
  return parse_baseline(text, path);
}

std::vector<MetricComparison> compare_to_baseline(const Baseline& b, const campaign::Results& r) {
  const std::vector<BaselineMetric> now = current_metrics(r);
  std::vector<MetricComparison> out;
  for (const auto& m : b.metrics) {
    MetricComparison c;
    c.name = m.name;
    c.baseline = m.value;
    c.limit = m.value * (1.0 + m.rel_tol) + m.abs_tol;
    const BaselineMetric* cur = nullptr;
    for (const auto& n : now)
      if (n.name == m.name) cur = &n;
    if (!cur) {
      c.current = kNaN;
      c.verdict = Verdict::Inconclusive;
      c.note = "not measured by this run (scenario renamed or removed?)";
    } else if (!m.context.empty() && cur->context != m.context) {
      c.current = cur->value;
      c.verdict = Verdict::Inconclusive;
      c.note = "not comparable: baseline measured with " + m.context + ", this run with " + cur->context;
    } else {
      c.current = cur->value;
      const bool base_def = !std::isnan(m.value), cur_def = !std::isnan(cur->value);
      if (!base_def && !cur_def) {
        c.verdict = Verdict::Pass;
        c.note = "undefined in both runs";
      } else if (!base_def) {
        c.verdict = Verdict::Pass;
        c.note = "now defined (was undefined): an improvement";
      } else if (!cur_def) {
        c.verdict = Verdict::Fail;
        c.note = "now undefined (e.g. no longer settles)";
      } else if (std::isinf(cur->value) && !std::isinf(m.value)) {
        c.verdict = Verdict::Fail;
        c.note = "the run failed";
      } else if (cur->value > c.limit) {
        c.verdict = Verdict::Fail;
        c.note = "worse than the baseline beyond its tolerance";
      } else {
        c.verdict = Verdict::Pass;
        c.note = cur->value < m.value ? "better" : (cur->value == m.value ? "equal" : "within tolerance");
      }
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace afsmc::gate
