#pragma once
// FNV-1a 64 of a byte string as 16 hex digits: the configuration hash of reports and proof logs.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace afsmc {

inline std::string fnv1a64_hex(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace afsmc
