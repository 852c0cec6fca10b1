#pragma once
// A point of the proof region as the vector of search variables, and back. Layout (22 variables):
//   q[0..2], q̇[3..5], e[6..8], ė[9..11], q̈_d[12..14], f_ext[15..17], plant deviations δ[18..21]
// The desired state follows: q_d = q + e, q̇_d = q̇ + ė. The deviations scale the plant's m1, m2, m3, Iz
// by (1 + δ_k). Objectives may append variables after these (e.g. unit vectors for spectral norms).
#include <array>
#include <map>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "proofs/region.hpp"

namespace afsmc::proofs {

inline constexpr int kRegionVariables = 22;
inline constexpr int kDeviations = 4;  // m1, m2, m3, Iz

template <class T> struct RegionPoint {
  Vec3<T> q, qd, e, ed, qdd_des, fext;
  std::array<T, kDeviations> dev;
};

template <class T> RegionPoint<T> unpack_point(const std::vector<T>& x) {
  RegionPoint<T> p;
  for (int i = 0; i < 3; ++i) {
    p.q[i] = x[i];
    p.qd[i] = x[3 + i];
    p.e[i] = x[6 + i];
    p.ed[i] = x[9 + i];
    p.qdd_des[i] = x[12 + i];
    p.fext[i] = x[15 + i];
  }
  for (int k = 0; k < kDeviations; ++k) p.dev[k] = x[18 + k];
  return p;
}

// The plant at this point: its parameters scaled by (1 + δ_k).
template <class T> model::Model<T> deviated_plant(const model::Model<double>& plant, const std::array<T, kDeviations>& dev) {
  model::Parameters<T> p = plant.parameters().template cast<T>();
  p.m1 = T(p.m1 * (1.0 + dev[0]));
  p.m2 = T(p.m2 * (1.0 + dev[1]));
  p.m3 = T(p.m3 * (1.0 + dev[2]));
  p.Iz = T(p.Iz * (1.0 + dev[3]));
  return model::Model<T>(plant.variant(), p);
}

// Box bounds of the 22 region variables.
void region_bounds(const Region& r, std::vector<double>& lo, std::vector<double>& hi);

// The region variables of x (its first 22 entries) by name, with the derived q_d and q̇_d: a counterexample
// in full, replayable.
std::map<std::string, std::vector<double>> describe_point(const std::vector<double>& x);

// One line: the box the region covers.
std::string describe_region(const Region& r);

}  // namespace afsmc::proofs
