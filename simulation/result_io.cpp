#include "simulation/result_io.hpp"

#include <charconv>
#include <cmath>

namespace afsmc::sim {

std::string format_double(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

nlohmann::json joint_metrics_json(const Metrics& m) {
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t j = 0; j < 3; ++j) {
    nlohmann::json o;
    o["joint"] = j + 1;
    for (const JointMetricField& f : joint_metric_fields()) o[f.name] = m.joint[j].*f.value;  // NaN -> null
    o["settled"] = m.joint[j].settled;
    o["reached"] = m.joint[j].reached;
    joints.push_back(o);
  }
  return joints;
}

nlohmann::json to_json(const SimulationResult& r, const Metrics& m) {
  nlohmann::json o;
  o["status"] = to_string(r.status);
  o["message"] = r.message;
  o["end_time"] = r.end_time;
  o["flag_name"] = r.flag_name;
  o["complete"] = m.complete;
  o["samples"] = r.series.size();
  o["metrics"] = joint_metrics_json(m);
  o["lyapunov"] = {{"increases", m.lyapunov_increases},
                   {"intervals_outside", m.lyapunov_intervals_outside},
                   {"monotone", m.lyapunov_monotone()}};
  o["integrator"] = {{"steps", r.stats.steps},
                     {"rhs_evals", r.stats.rhs_evals},
                     {"root_evals", r.stats.root_evals},
                     {"resets", r.stats.resets}};
  return o;
}

nlohmann::json to_json(const MonteCarloResult& r) {
  const MonteCarloSummary& s = r.summary;
  nlohmann::json o;
  o["status"] = s.failures == 0 ? "ok" : "incomplete";
  o["runs"] = s.runs;
  o["complete"] = s.complete;
  o["failures"] = s.failures;
  o["by_status"] = s.by_status;
  o["lyapunov_monotone"] = s.lyapunov_monotone;
  nlohmann::json stats = nlohmann::json::object();
  for (const MetricStatistics& m : s.metrics) {
    stats[m.name] = {{"mean", m.mean}, {"min", m.min}, {"max", m.max}, {"undefined", m.undefined}};
  }
  o["statistics"] = stats;
  nlohmann::json runs = nlohmann::json::array();
  for (const MonteCarloRun& run : r.runs) {
    runs.push_back(
        {{"run", run.index}, {"seed", run.draw.seed}, {"status", to_string(run.status)}, {"message", run.message}});
  }
  o["run_status"] = runs;
  return o;
}

namespace {
void put3(std::ostream& os, const Vec3<double>& v) {
  for (int i = 0; i < 3; ++i) os << ',' << format_double(v[i]);
}
void header3(std::ostream& os, const char* name) {
  for (int i = 1; i <= 3; ++i) os << ',' << name << i;
}
}  // namespace

void write_series_csv(std::ostream& os, const std::vector<Sample>& series) {
  os << "time";
  for (const char* n : {"q", "qd", "qdes", "e", "s", "lambda", "tau"}) header3(os, n);
  os << ",V\n";
  for (const Sample& s : series) {
    os << format_double(s.t);
    put3(os, s.q);
    put3(os, s.qd);
    put3(os, s.q_des);
    put3(os, s.e);
    put3(os, s.s);
    put3(os, s.lambda);
    put3(os, s.tau);
    os << ',' << format_double(s.V) << '\n';
  }
}

void write_runs_csv(std::ostream& os, const std::vector<MonteCarloRun>& runs) {
  os << "run,seed,status";
  for (const JointMetricField& f : joint_metric_fields()) header3(os, f.name);
  os << ",lyapunov_increases\n";
  for (const MonteCarloRun& r : runs) {
    os << r.index << ',' << r.draw.seed << ',' << to_string(r.status);
    for (const JointMetricField& f : joint_metric_fields()) {
      for (std::size_t j = 0; j < 3; ++j) os << ',' << format_double(r.metrics.joint[j].*f.value);
    }
    os << ',' << r.metrics.lyapunov_increases << '\n';
  }
}

}  // namespace afsmc::sim
