#include "tuning/sweep.hpp"

#include "tuning/search.hpp"

namespace afsmc::tuning {

Sensitivity one_at_a_time(const study::Study& s, const Requirements& req, int threads) {
  Sensitivity out;
  out.space = parameter_space(s, s.controller.kind);
  const std::size_t d = out.space.dims.size();
  const int n = s.tuning.sweep_points;
  std::vector<double> start(d);
  for (std::size_t j = 0; j < d; ++j) start[j] = to_unit(out.space.dims[j], out.space.dims[j].start);
  std::vector<std::vector<double>> points{start};
  for (std::size_t j = 0; j < d; ++j)
    for (int k = 0; k < n; ++k) {
      std::vector<double> y = start;
      y[j] = static_cast<double>(k) / (n - 1);
      points.push_back(std::move(y));
    }
  std::vector<Evaluation> all = evaluate_batch(s, out.space, points, "sweep", req, true, threads);
  out.evaluations = static_cast<int>(all.size());
  out.at_start = std::move(all.front());
  for (std::size_t j = 0; j < d; ++j) {
    Sweep sw{out.space.dims[j], {}};
    for (int k = 0; k < n; ++k)
      sw.points.push_back(std::move(all[1 + j * static_cast<std::size_t>(n) + static_cast<std::size_t>(k)]));
    out.sweeps.push_back(std::move(sw));
  }
  return out;
}

}  // namespace afsmc::tuning
