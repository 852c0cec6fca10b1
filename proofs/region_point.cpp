#include "proofs/region_point.hpp"

#include <sstream>

namespace afsmc::proofs {

void region_bounds(const Region& r, std::vector<double>& lo, std::vector<double>& hi) {
  lo.assign(kRegionVariables, 0.0);
  hi.assign(kRegionVariables, 0.0);
  for (int i = 0; i < 3; ++i) {
    lo[block::q[i]] = r.q_lo[i];
    hi[block::q[i]] = r.q_hi[i];
    lo[block::qd[i]] = -r.qd_max[i];
    hi[block::qd[i]] = r.qd_max[i];
    lo[block::e[i]] = -r.e_max[i];
    hi[block::e[i]] = r.e_max[i];
    lo[block::ed[i]] = -r.ed_max[i];
    hi[block::ed[i]] = r.ed_max[i];
    lo[block::qdd_des[i]] = -r.qdd_des_max[i];
    hi[block::qdd_des[i]] = r.qdd_des_max[i];
    lo[block::fext[i]] = -r.fext_max[i];
    hi[block::fext[i]] = r.fext_max[i];
  }
  for (int k = 0; k < kDeviations; ++k) {
    lo[block::dev[k]] = -r.parameter_deviation;
    hi[block::dev[k]] = r.parameter_deviation;
  }
}

std::map<std::string, std::vector<double>> describe_point(const std::vector<double>& x) {
  const RegionPoint<double> p = unpack_point(x);
  auto v = [](const Vec3<double>& a) { return std::vector<double>{a[0], a[1], a[2]}; };
  return {
      {"q", v(p.q)},
      {"qd", v(p.qd)},
      {"e", v(p.e)},
      {"ed", v(p.ed)},
      {"q_des", v(p.q + p.e)},
      {"qd_des", v(p.qd + p.ed)},
      {"qdd_des", v(p.qdd_des)},
      {"f_ext", v(p.fext)},
      {"plant_deviation_m1_m2_m3_Iz", std::vector<double>(p.dev.begin(), p.dev.end())},
  };
}

std::optional<std::vector<double>> point_of_description(const std::map<std::string, std::vector<double>>& d) {
  static const std::pair<const char*, VariableBlock> parts[] = {{"q", block::q},
                                                                {"qd", block::qd},
                                                                {"e", block::e},
                                                                {"ed", block::ed},
                                                                {"qdd_des", block::qdd_des},
                                                                {"f_ext", block::fext},
                                                                {"plant_deviation_m1_m2_m3_Iz", block::dev}};
  std::vector<double> x(kRegionVariables, 0.0);
  for (const auto& [name, b] : parts) {
    const auto it = d.find(name);
    if (it == d.end() || static_cast<int>(it->second.size()) != b.size) return std::nullopt;
    for (int i = 0; i < b.size; ++i) x[static_cast<std::size_t>(b[i])] = it->second[static_cast<std::size_t>(i)];
  }
  return x;
}

std::string describe_region(const Region& r) {
  std::ostringstream o;
  o.precision(6);
  auto v = [&o](const Vec3<double>& a) { o << "[" << a[0] << ", " << a[1] << ", " << a[2] << "]"; };
  o << "q in ";
  v(r.q_lo);
  o << "..";
  v(r.q_hi);
  o << ", |qd| <= ";
  v(r.qd_max);
  o << ", |e| <= ";
  v(r.e_max);
  o << ", |ed| <= ";
  v(r.ed_max);
  o << ", |qdd_des| <= ";
  v(r.qdd_des_max);
  o << ", |f_ext| <= ";
  v(r.fext_max);
  o << ", plant parameters (m1, m2, m3, Iz) x (1 +- " << r.parameter_deviation << ")";
  return o.str();
}

}  // namespace afsmc::proofs
