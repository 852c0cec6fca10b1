#pragma once
// Data only: every knob of the controllers under test, with the documented defaults. Parsing lives in
// study/; behaviour in the other control/ headers. The paper gives none of these numbers except the
// structure (five sets per input, five output singletons, the rule table of Figure 2).
#include <array>
#include <string>

#include "common/enum_names.hpp"
#include "common/scalar.hpp"
#include "model/model.hpp"

namespace afsmc::control {

// The paper's AFSMC; constant-λ SMC; computed-torque PD; then the registered laws (control/law_registry.hpp),
// numbered from 3 in registry order.
enum class ControllerKind : int { Afsmc, Smc, Ctc };
// The sliding mode laws of eq. (3), the subject of the paper's argument (eqs. 5-10).
constexpr bool is_eq3_law(ControllerKind k) { return k == ControllerKind::Afsmc || k == ControllerKind::Smc; }
enum class Law { Printed, Derived };       // eq. (3) verbatim; the law derived from V = ½ sᵀMs
enum class Switching { Sign, Sat, Tanh };  // sign(s), sat(s/φ), tanh(s/φ)
enum class Membership { Triangular, Gaussian };

// The names the study files and every output use (common/enum_names.hpp); the controller kinds' are in
// law_registry.hpp.
inline constexpr EnumNames<Law, 2> kLawNames{{{Law::Printed, "printed"}, {Law::Derived, "derived"}}};
inline constexpr EnumNames<Switching, 3> kSwitchingNames{
    {{Switching::Sign, "sign"}, {Switching::Sat, "sat"}, {Switching::Tanh, "tanh"}}};
inline constexpr EnumNames<Membership, 2> kMembershipNames{
    {{Membership::Triangular, "triangular"}, {Membership::Gaussian, "gaussian"}}};

// Linguistic sets, in the order of Figure 2's rows and columns, and of the output singletons.
enum Input5 { NL = 0, NS = 1, ZE = 2, PS = 3, PL = 4 };
enum Output5 { S = 0, MS = 1, M = 2, ML = 3, L = 4 };
using RuleTable = std::array<std::array<int, 5>, 5>;  // rules[row = e set][column = ė set] = output set

// Figure 2, read with rows = e and columns = ė (see fuzzy_tuner.hpp for why).
inline constexpr RuleTable kFigure2Rules{{
    {{L, L, ML, M, MS}},   // e = NL
    {{L, ML, M, MS, S}},   // e = NS
    {{ML, M, M, M, ML}},   // e = ZE
    {{MS, MS, M, ML, L}},  // e = PS
    {{S, MS, ML, L, L}},   // e = PL
}};

struct FuzzyConfig {
  Membership membership = Membership::Triangular;
  Vec3<double> e_universe{1.0, 1.0, 1.0};                   // |e_i| normalised by this [rad or m]; saturated beyond
  Vec3<double> ed_universe{2.0, 2.0, 2.0};                  // |ė_i| normalised by this [rad/s or m/s]
  std::array<double, 5> output{4.0, 6.0, 8.0, 10.0, 12.0};  // λ singletons S MS M ML L [1/s], same for each joint
  RuleTable rules = kFigure2Rules;
  double gaussian_width = 0.25;  // σ of the Gaussian sets on the normalised axis (centres −1, −½, 0, ½, 1)
};

struct SwitchingConfig {
  Switching kind = Switching::Sat;
  Vec3<double> K{30.0, 60.0, 40.0};    // switching gains K_i of eq. (3) [N·m or N]
  Vec3<double> phi{0.05, 0.05, 0.05};  // boundary-layer widths φ_i (sat, tanh) [rad/s or m/s]
};

struct ControllerConfig {
  ControllerKind kind = ControllerKind::Afsmc;
  Law law = Law::Derived;
  SwitchingConfig switching;
  FuzzyConfig fuzzy;                     // AFSMC only
  Vec3<double> lambda{8.0, 8.0, 8.0};    // constant λ of the conventional SMC [1/s]
  Vec3<double> kp{100.0, 100.0, 100.0};  // computed-torque PD gains
  Vec3<double> kd{20.0, 20.0, 20.0};
  Vec3<double> damping{500.0, 100.0, 20.0};  // K_D of the Slotine–Li law's K_D∘s [N·m·s/rad, N·s/m]
  // The model the controller believes in: independent of the plant's.
  model::Variant nominal_variant = model::Variant::Lagrangian;
  model::Parameters<double> nominal;
};

const char* to_string(ControllerKind k);
const char* to_string(Law l);
const char* to_string(Switching s);
const char* to_string(Membership m);

}  // namespace afsmc::control
