#pragma once
// The registered laws (control/law.hpp), after the paper's three families: their ControllerKind values, names
// and dispatch. The list itself is written by the build from the afsmc_register_law lines
// (afsmc_generated/registered_laws.hpp, see the top-level CMakeLists.txt).
#include <array>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "afsmc_generated/registered_laws.hpp"
#include "common/enum_names.hpp"
#include "control/controller_config.hpp"
#include "control/law.hpp"

namespace afsmc::control {

inline constexpr int kBuiltinKinds = 3;  // afsmc, smc, ctc
inline constexpr int kControllerKinds = kBuiltinKinds + RegisteredLaws::size;

namespace detail {
template <class L, class... Ls>
constexpr int index_in(LawList<Ls...>) {
  int i = 0, found = -1;
  ((std::is_same_v<L, Ls> ? (found = i, ++i) : ++i), ...);
  return found;
}
template <class... Ls>
constexpr EnumNames<ControllerKind, kControllerKinds> names_with(LawList<Ls...>) {
  EnumNames<ControllerKind, kControllerKinds> n{};
  n[0] = {ControllerKind::Afsmc, "afsmc"};
  n[1] = {ControllerKind::Smc, "smc"};
  n[2] = {ControllerKind::Ctc, "ctc"};
  int i = kBuiltinKinds;
  ((n[static_cast<std::size_t>(i)] = {static_cast<ControllerKind>(i), Ls::traits.name}, ++i), ...);
  return n;
}
template <class... Ls>
constexpr std::array<LawTraits, sizeof...(Ls)> traits_of(LawList<Ls...>) {
  return {Ls::traits...};
}
}  // namespace detail

// The names the study files and every output use (common/enum_names.hpp).
inline constexpr EnumNames<ControllerKind, kControllerKinds> kControllerKindNames =
    detail::names_with(RegisteredLaws{});

template <ControlLaw L>
constexpr ControllerKind kind_of() {
  constexpr int i = detail::index_in<L>(RegisteredLaws{});
  static_assert(i >= 0, "the law is not registered (afsmc_register_law)");
  return static_cast<ControllerKind>(kBuiltinKinds + i);
}

// A law of the registry (not one of the paper's three families).
constexpr bool is_registered(ControllerKind k) {
  const int i = static_cast<int>(k) - kBuiltinKinds;
  return i >= 0 && i < RegisteredLaws::size;
}

// The traits of a registered law; nullptr for afsmc, smc, ctc.
inline const LawTraits* law_traits(ControllerKind k) {
  static constexpr auto all = detail::traits_of(RegisteredLaws{});
  return is_registered(k) ? &all[static_cast<std::size_t>(static_cast<int>(k) - kBuiltinKinds)] : nullptr;
}

// f.template operator()<L>() for the registered law L of kind k (throws std::logic_error for another kind).
template <class F, class... Ls>
decltype(auto) visit_law_in(LawList<Ls...>, ControllerKind k, F&& f) {
  using R = decltype(f.template operator()<typename std::tuple_element<0, std::tuple<Ls...>>::type>());
  const int index = static_cast<int>(k) - kBuiltinKinds;
  if constexpr (std::is_void_v<R>) {
    bool done = false;
    int i = 0;
    ((i++ == index ? (f.template operator()<Ls>(), done = true) : false), ...);
    if (!done) throw std::logic_error("visit_law: not a registered controller kind");
  } else {
    std::optional<R> r;
    int i = 0;
    ((i++ == index ? (r.emplace(f.template operator()<Ls>()), true) : false), ...);
    if (!r) throw std::logic_error("visit_law: not a registered controller kind");
    return R(std::move(*r));
  }
}
template <class F>
decltype(auto) visit_law(ControllerKind k, F&& f) {
  return visit_law_in(RegisteredLaws{}, k, std::forward<F>(f));
}

// The kinds of the laws that join the comparison of Section 5 (LawTraits::baseline), in registry order.
std::vector<ControllerKind> registered_baselines();

}  // namespace afsmc::control
