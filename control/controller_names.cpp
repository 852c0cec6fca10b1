#include "control/controller_config.hpp"

namespace afsmc::control {

const char* to_string(ControllerKind k) {
  switch (k) {
    case ControllerKind::Afsmc: return "afsmc";
    case ControllerKind::Smc: return "smc";
    case ControllerKind::Ctc: return "ctc";
  }
  return "?";
}
const char* to_string(Law l) { return l == Law::Printed ? "printed" : "derived"; }
const char* to_string(Switching s) {
  switch (s) {
    case Switching::Sign: return "sign";
    case Switching::Sat: return "sat";
    case Switching::Tanh: return "tanh";
  }
  return "?";
}
const char* to_string(Membership m) { return m == Membership::Triangular ? "triangular" : "gaussian"; }

}  // namespace afsmc::control
