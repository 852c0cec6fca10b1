#pragma once
// How the trajectory certificates (certify/reaching.cpp, certify/sampled_data.cpp) name per-joint figures
// and print vectors in their notes: one place, so that the report reads them alike.
#include <sstream>
#include <string>

#include "common/scalar.hpp"

namespace afsmc::certify {

// "name.jointN", N = i + 1.
inline std::string joint_key(const std::string& name, int i) { return name + ".joint" + std::to_string(i + 1); }

// "[a, b, c]" with 6 significant digits.
inline std::string vec_text(const Vec3<double>& v) {
  std::ostringstream o;
  o.precision(6);
  o << "[" << v[0] << ", " << v[1] << ", " << v[2] << "]";
  return o.str();
}

}  // namespace afsmc::certify
