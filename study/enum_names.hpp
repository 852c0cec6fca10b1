#pragma once
// The configuration names of every enumerated setting, in one place: the TOML reader accepts exactly
// these, the writer prints them, and error messages list them. Where a component already prints a name
// (control::to_string, model::to_string) the name here is the same (tests/test_study_names.cpp).
#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "control/controller_config.hpp"
#include "control/signal_config.hpp"
#include "model/model.hpp"
#include "simulation/simulation_config.hpp"

namespace afsmc::study {

template <class E, std::size_t N> using EnumNames = std::array<std::pair<E, const char*>, N>;

// Overloads selected by a value of the enum (enum_names(E{})).
constexpr EnumNames<model::Variant, 2> enum_names(model::Variant) {
  return {{{model::Variant::Printed, "printed"}, {model::Variant::Lagrangian, "lagrangian"}}};
}
constexpr EnumNames<control::ControllerKind, 3> enum_names(control::ControllerKind) {
  using K = control::ControllerKind;
  return {{{K::Afsmc, "afsmc"}, {K::Smc, "smc"}, {K::Ctc, "ctc"}}};
}
constexpr EnumNames<control::Law, 2> enum_names(control::Law) {
  return {{{control::Law::Printed, "printed"}, {control::Law::Derived, "derived"}}};
}
constexpr EnumNames<control::Switching, 3> enum_names(control::Switching) {
  using S = control::Switching;
  return {{{S::Sign, "sign"}, {S::Sat, "sat"}, {S::Tanh, "tanh"}}};
}
constexpr EnumNames<control::Membership, 2> enum_names(control::Membership) {
  return {{{control::Membership::Triangular, "triangular"}, {control::Membership::Gaussian, "gaussian"}}};
}
constexpr EnumNames<control::TrajectoryKind, 4> enum_names(control::TrajectoryKind) {
  using T = control::TrajectoryKind;
  return {{{T::Constant, "constant"}, {T::Quintic, "quintic"}, {T::Sinusoidal, "sinusoidal"}, {T::Uncertain, "uncertain"}}};
}
constexpr EnumNames<control::DisturbanceKind, 5> enum_names(control::DisturbanceKind) {
  using D = control::DisturbanceKind;
  return {{{D::None, "none"}, {D::Constant, "constant"}, {D::Sinusoidal, "sinusoidal"}, {D::Noise, "noise"},
           {D::Step, "step"}}};
}
constexpr EnumNames<sim::Mode, 2> enum_names(sim::Mode) {
  return {{{sim::Mode::SampledData, "sampled-data"}, {sim::Mode::Continuous, "continuous"}}};
}
constexpr EnumNames<sim::Method, 2> enum_names(sim::Method) {
  return {{{sim::Method::Cvode, "cvode"}, {sim::Method::Rk4, "rk4"}}};
}

// Output sets of the fuzzy rule table (Figure 2), indexed by control::Output5.
inline constexpr std::array<const char*, 5> kOutputSetNames{"S", "MS", "M", "ML", "L"};

template <class E> const char* name_of(E value) {
  for (const auto& [v, n] : enum_names(E{}))
    if (v == value) return n;
  return "?";  // unreachable for a valid enumerator
}

// "a, b or c": for error messages.
template <class E> std::string allowed_names() {
  std::string out;
  const auto names = enum_names(E{});
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += (i + 1 == names.size()) ? " or " : ", ";
    out += names[i].second;
  }
  return out;
}

}  // namespace afsmc::study
