#pragma once
// A table of the names of an enumeration, kept next to the enumeration it names: to_string, the study
// reader and writer, and error messages all read the same table.
#include <array>
#include <cstddef>
#include <utility>

namespace afsmc {

template <class E, std::size_t N>
using EnumNames = std::array<std::pair<E, const char*>, N>;

// The name of `value` in `names`, or `otherwise` for a value outside the table.
template <class E, std::size_t N>
constexpr const char* name_in(const EnumNames<E, N>& names, E value, const char* otherwise = "?") {
  for (const auto& [v, n] : names)
    if (v == value) return n;
  return otherwise;
}

}  // namespace afsmc
