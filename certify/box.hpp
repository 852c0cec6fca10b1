#pragma once
// A box of the search variables: one closed interval [lo_j, hi_j] per variable (a zero width fixes it).
#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "common/scalar.hpp"

namespace afsmc::certify {

struct Box {
  std::vector<double> lo, hi;

  std::size_t size() const { return lo.size(); }
  double width(std::size_t j) const { return hi[j] - lo[j]; }
  // The midpoint of each side, inside the box whatever the rounding ((lo + hi)/2 may round, never outside).
  std::vector<double> centre() const {
    std::vector<double> c(size());
    for (std::size_t j = 0; j < size(); ++j) c[j] = lo[j] == hi[j] ? lo[j] : lo[j] + 0.5 * (hi[j] - lo[j]);
    for (std::size_t j = 0; j < size(); ++j) c[j] = std::min(hi[j], std::max(lo[j], c[j]));
    return c;
  }
  Interval side(std::size_t j) const { return Interval(lo[j], hi[j]); }
  bool contains(const std::vector<double>& x) const {
    for (std::size_t j = 0; j < size(); ++j)
      if (!(x[j] >= lo[j] && x[j] <= hi[j])) return false;
    return true;
  }
};

// The two parts of a box cut along variable j at `at` (they share the cut, so their union is the box).
inline std::pair<Box, Box> cut(const Box& b, std::size_t j, double at) {
  Box l = b, r = b;
  l.hi[j] = at;
  r.lo[j] = at;
  return {l, r};
}
// The two halves.
inline std::pair<Box, Box> bisect(const Box& b, std::size_t j) { return cut(b, j, b.centre()[j]); }

}  // namespace afsmc::certify
