// The control component's options and node factory, shared by
// mvip-control and mvip-host (runtime/component_registration.hpp).
#pragma once

#include "mvip/runtime/component_registration.hpp"

namespace mvip::control {

runtime::ComponentRegistration registration();

}  // namespace mvip::control
