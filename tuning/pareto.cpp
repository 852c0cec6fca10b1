#include "tuning/pareto.hpp"

#include <algorithm>
#include <cmath>

namespace afsmc::tuning {

std::array<std::vector<ParetoPoint>, 3> pareto_fronts(const std::vector<Evaluation>& evaluations,
                                                      const Vec3<double>& limit) {
  std::array<std::vector<ParetoPoint>, 3> fronts;
  for (int j = 0; j < 3; ++j) {
    std::vector<ParetoPoint> pts;
    for (std::size_t k = 0; k < evaluations.size(); ++k) {
      const Evaluation& e = evaluations[k];
      if (e.outcome == Outcome::Unknown || !std::isfinite(e.settling[j]) || !std::isfinite(e.peak_torque[j])) continue;
      pts.push_back({static_cast<int>(k), e.peak_torque[j] / limit[j], e.settling[j]});
    }
    // By torque, then settling, then index: deterministic; a point survives when it settles faster than every
    // point with no more torque.
    std::sort(pts.begin(), pts.end(), [](const ParetoPoint& a, const ParetoPoint& b) {
      if (a.torque_ratio != b.torque_ratio) return a.torque_ratio < b.torque_ratio;
      if (a.settling != b.settling) return a.settling < b.settling;
      return a.evaluation < b.evaluation;
    });
    for (const auto& p : pts)
      if (fronts[static_cast<std::size_t>(j)].empty() ||
          p.settling < fronts[static_cast<std::size_t>(j)].back().settling)
        fronts[static_cast<std::size_t>(j)].push_back(p);
  }
  return fronts;
}

}  // namespace afsmc::tuning
