#include "control/controller_config.hpp"

namespace afsmc::control {

const char* to_string(ControllerKind k) { return name_in(kControllerKindNames, k); }
const char* to_string(Law l) { return name_in(kLawNames, l); }
const char* to_string(Switching s) { return name_in(kSwitchingNames, s); }
const char* to_string(Membership m) { return name_in(kMembershipNames, m); }

}  // namespace afsmc::control
