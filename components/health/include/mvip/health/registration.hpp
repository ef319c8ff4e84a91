// The health component's options and node factory, shared by
// mvip-health and mvip-host (runtime/component_registration.hpp).
#pragma once

#include "mvip/runtime/component_registration.hpp"

namespace mvip::health {

runtime::ComponentRegistration registration();

}  // namespace mvip::health
