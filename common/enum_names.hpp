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

// True when names[i] names the enumerator numbered i: beside a table of an enumeration numbered 0, 1, ...,
// a static_assert on it fails when the table skips or reorders one (a value left out reads as `otherwise`).
template <class E, std::size_t N>
constexpr bool names_in_order(const EnumNames<E, N>& names) {
  for (std::size_t i = 0; i < N; ++i)
    if (static_cast<std::size_t>(names[i].first) != i) return false;
  return true;
}

}  // namespace afsmc
