#pragma once
// A point of the proof region as the vector of search variables, and back. Layout (22 variables):
//   q[0..2], q̇[3..5], e[6..8], ė[9..11], q̈_d[12..14], f_ext[15..17], plant deviations δ[18..21]
// The desired state follows: q_d = q + e, q̇_d = q̇ + ė. The deviations scale the plant's m1, m2, m3, Iz
// by (1 + δ_k). Objectives may append variables after these (e.g. unit vectors for spectral norms).
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "proofs/region.hpp"

namespace afsmc::proofs {

inline constexpr int kDeviations = model::kDeviatedParameters;  // m1, m2, m3, Iz

// A named block of the search vector (as ifopt composes a problem from named variable sets): every index
// into the vector goes through one of these, never a raw offset.
struct VariableBlock {
  int offset;
  int size;
  constexpr int operator[](int i) const { return offset + i; }  // the index of the block's i-th entry
  constexpr int end() const { return offset + size; }
};
namespace block {
inline constexpr VariableBlock q{0, 3}, qd{3, 3}, e{6, 3}, ed{9, 3}, qdd_des{12, 3}, fext{15, 3}, dev{18, kDeviations};
}  // namespace block
inline constexpr int kRegionVariables = block::dev.end();  // 22

template <class T>
struct RegionPoint {
  Vec3<T> q, qd, e, ed, qdd_des, fext;
  std::array<T, kDeviations> dev;
};

template <class T>
RegionPoint<T> unpack_point(const std::vector<T>& x) {
  RegionPoint<T> p;
  for (int i = 0; i < 3; ++i) {
    p.q[i] = x[block::q[i]];
    p.qd[i] = x[block::qd[i]];
    p.e[i] = x[block::e[i]];
    p.ed[i] = x[block::ed[i]];
    p.qdd_des[i] = x[block::qdd_des[i]];
    p.fext[i] = x[block::fext[i]];
  }
  for (int k = 0; k < kDeviations; ++k) p.dev[k] = x[block::dev[k]];
  return p;
}

// The plant at this point: its parameters scaled by (1 + δ_k).
template <class T>
model::Model<T> deviated_plant(const model::Model<double>& plant, const std::array<T, kDeviations>& dev) {
  return model::Model<T>(plant.variant(), model::deviate(plant.parameters().template cast<T>(), dev));
}

// Box bounds of the 22 region variables.
void region_bounds(const Region& r, std::vector<double>& lo, std::vector<double>& hi);

// The region variables of x (its first 22 entries) by name, with the derived q_d and q̇_d: a counterexample
// in full, replayable.
std::map<std::string, std::vector<double>> describe_point(const std::vector<double>& x);
// The inverse of describe_point: the 22 variables from a description's parts q, qd, e, ed, qdd_des, f_ext and
// plant_deviation_m1_m2_m3_Iz (q_des, qd_des follow from them and are not read); nullopt when one is missing or
// of another size (a counterexample that is not a point of the proof region).
std::optional<std::vector<double>> point_of_description(const std::map<std::string, std::vector<double>>& d);

// One line: the box the region covers.
std::string describe_region(const Region& r);

}  // namespace afsmc::proofs
