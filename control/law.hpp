#pragma once
// The extension point for control laws beyond the paper's families (afsmc, smc, ctc: compute_control.hpp).
// A law is one header with a struct L that provides, on any scalar T:
//   static constexpr LawTraits traits;                                   its name and what its argument uses
//   template <class T> static ControlOutput<T> compute(config, nominal, q, q̇, reference)    the torque
//   template <class T> static Vec3<T> lambda(config, e, ė)               the slope of its surface s = ė + λ∘e
//   template <class T> static T argued_vdot(config, s, K∘sw(s) / K)      V̇ of V = ½ sᵀMs as its argument states
//                                                                         it (exact model, no disturbance)
//   static void validate(config, field)                                  throws InputError for data it cannot use
// and one registration line, afsmc_register_law(header type) in a CMakeLists.txt (control/CMakeLists.txt for
// the product's laws; the test tree registers its own). The build writes the list (law_registry.hpp) and the
// law is then a controller.kind of the study files, simulated, run through the properties, the searches and
// the certificates of its own argument (proofs/own_argument.hpp), reported and gated. docs/controllers.md.
#include "common/scalar.hpp"
#include "control/controller.hpp"
#include "control/controller_config.hpp"

namespace afsmc::control {

struct LawTraits {
  const char* name;         // controller.kind in the study files, and in every output
  const char* description;  // one line for the report
  const char* equation;     // the law, as the report prints it
  const char* argument;     // what its Lyapunov argument states V̇ is (argued_vdot), as the evidence prints it
  bool baseline;            // joins the comparison of Section 5 (the report's baselines)
};

template <class L>
concept ControlLaw = requires {
  { L::traits } -> std::convertible_to<LawTraits>;
  L::template compute<double>;
  L::template lambda<double>;
  L::template argued_vdot<double>;
  L::validate;
};

template <ControlLaw... Ls>
struct LawList {
  static constexpr int size = sizeof...(Ls);
};

}  // namespace afsmc::control
