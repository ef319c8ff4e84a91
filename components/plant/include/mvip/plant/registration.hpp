// The plant component's options and node factory, shared by
// mvip-plant and mvip-host (runtime/component_registration.hpp).
#pragma once

#include "mvip/runtime/component_registration.hpp"

namespace mvip::plant {

runtime::ComponentRegistration registration();

}  // namespace mvip::plant
