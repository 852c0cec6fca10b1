#pragma once
// The configuration names of every enumerated setting, in one place: the TOML reader accepts exactly
// these, the writer prints them, and error messages list them. Where a component already prints a name
// (control::to_string, model::to_string) the table is that component's own.
#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "control/controller_config.hpp"
#include "control/law_registry.hpp"
#include "control/signal_config.hpp"
#include "model/model.hpp"
#include "simulation/simulation_config.hpp"

namespace afsmc::study {

using afsmc::EnumNames;

// Overloads selected by a value of the enum (enum_names(E{})). The components' own enums take the tables
// their to_string reads.
constexpr const EnumNames<model::Variant, 2>& enum_names(model::Variant) { return model::kVariantNames; }
constexpr const EnumNames<control::ControllerKind, control::kControllerKinds>& enum_names(control::ControllerKind) {
  return control::kControllerKindNames;
}
constexpr const EnumNames<control::Law, 2>& enum_names(control::Law) { return control::kLawNames; }
constexpr const EnumNames<control::Switching, 3>& enum_names(control::Switching) { return control::kSwitchingNames; }
constexpr const EnumNames<control::Membership, 2>& enum_names(control::Membership) { return control::kMembershipNames; }
constexpr EnumNames<control::TrajectoryKind, 4> enum_names(control::TrajectoryKind) {
  using T = control::TrajectoryKind;
  return {
      {{T::Constant, "constant"}, {T::Quintic, "quintic"}, {T::Sinusoidal, "sinusoidal"}, {T::Uncertain, "uncertain"}}};
}
constexpr EnumNames<control::DisturbanceKind, 5> enum_names(control::DisturbanceKind) {
  using D = control::DisturbanceKind;
  return {{{D::None, "none"},
           {D::Constant, "constant"},
           {D::Sinusoidal, "sinusoidal"},
           {D::Noise, "noise"},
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

template <class E>
const char* name_of(E value) {
  return name_in(enum_names(E{}), value);
}

// "a, b or c": for error messages.
template <class E>
std::string allowed_names() {
  std::string out;
  const auto names = enum_names(E{});
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += (i + 1 == names.size()) ? " or " : ", ";
    out += names[i].second;
  }
  return out;
}

}  // namespace afsmc::study
