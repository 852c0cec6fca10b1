#include "certify/entry_time.hpp"

#include <limits>

namespace afsmc::certify {

double entry_time(const std::vector<sim::Sample>& series, const TrajectorySet& set) {
  return entry_time(series, [&](const sim::Sample& x) { return set.contains(x.e, x.s); });
}

double entry_time(const std::vector<sim::Sample>& series, const std::function<bool(const sim::Sample&)>& inside) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (series.empty()) return nan;
  // Walk back from the end while inside: the earliest sample of that final run inside.
  std::size_t k = series.size();
  while (k > 0 && inside(series[k - 1])) --k;
  if (k == series.size()) return nan;
  return k == 0 ? 0.0 : series[k].t;
}

}  // namespace afsmc::certify
