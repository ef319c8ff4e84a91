// The allocation component's options and node factory, shared by
// mvip-allocation and mvip-host (runtime/component_registration.hpp).
#pragma once

#include "mvip/runtime/component_registration.hpp"

namespace mvip::allocation {

runtime::ComponentRegistration registration();

}  // namespace mvip::allocation
