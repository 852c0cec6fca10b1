#pragma once
// The paper's configuration as printed: eq. (3) as printed on the printed nominal model, and the printed plant
// (eq. 2), whose M turns indefinite during the default run.
#include "control/controller_config.hpp"
#include "model/model.hpp"

namespace afsmc::test {

inline control::ControllerConfig printed_controller() {
  control::ControllerConfig cc;
  cc.law = control::Law::Printed;
  cc.nominal_variant = model::Variant::Printed;
  return cc;
}

inline model::Model<double> printed_plant() {
  return model::Model<double>(model::Variant::Printed, model::Parameters<double>{});
}

}  // namespace afsmc::test
