#pragma once
// A double's bits as 16 hexadecimal digits: keys that tell apart every value (−0, NaN payloads included).
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace afsmc {

inline std::string bits_hex(double v) {
  std::uint64_t u = 0;
  std::memcpy(&u, &v, sizeof u);
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(u));
  return b;
}

}  // namespace afsmc
