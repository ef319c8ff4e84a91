// The calibration component's options and node factory, shared by
// mvip-calibration and mvip-host (runtime/component_registration.hpp).
#pragma once

#include "mvip/runtime/component_registration.hpp"

namespace mvip::calibration {

runtime::ComponentRegistration registration();

}  // namespace mvip::calibration
