#include "control/controller_config.hpp"
#include "control/law_registry.hpp"

namespace afsmc::control {

const char* to_string(ControllerKind k) { return name_in(kControllerKindNames, k); }
const char* to_string(Law l) { return name_in(kLawNames, l); }
const char* to_string(Switching s) { return name_in(kSwitchingNames, s); }
const char* to_string(Membership m) { return name_in(kMembershipNames, m); }

std::vector<ControllerKind> registered_baselines() {
  std::vector<ControllerKind> out;
  for (int i = kBuiltinKinds; i < kControllerKinds; ++i)
    if (law_traits(static_cast<ControllerKind>(i))->baseline) out.push_back(static_cast<ControllerKind>(i));
  return out;
}

}  // namespace afsmc::control
