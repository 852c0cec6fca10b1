#include "proofs/region_point.hpp"

#include <sstream>

namespace afsmc::proofs {

void region_bounds(const Region& r, std::vector<double>& lo, std::vector<double>& hi) {
  lo.assign(kRegionVariables, 0.0);
  hi.assign(kRegionVariables, 0.0);
  for (int i = 0; i < 3; ++i) {
    lo[i] = r.q_lo[i];
    hi[i] = r.q_hi[i];
    lo[3 + i] = -r.qd_max[i];
    hi[3 + i] = r.qd_max[i];
    lo[6 + i] = -r.e_max[i];
    hi[6 + i] = r.e_max[i];
    lo[9 + i] = -r.ed_max[i];
    hi[9 + i] = r.ed_max[i];
    lo[12 + i] = -r.qdd_des_max[i];
    hi[12 + i] = r.qdd_des_max[i];
    lo[15 + i] = -r.fext_max[i];
    hi[15 + i] = r.fext_max[i];
  }
  for (int k = 0; k < kDeviations; ++k) {
    lo[18 + k] = -r.parameter_deviation;
    hi[18 + k] = r.parameter_deviation;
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
