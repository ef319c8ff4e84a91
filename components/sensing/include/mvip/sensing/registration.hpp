// The sensing component's options and node factory, shared by
// mvip-sensing and mvip-host (runtime/component_registration.hpp).
#pragma once

#include "mvip/runtime/component_registration.hpp"

namespace mvip::sensing {

runtime::ComponentRegistration registration();

}  // namespace mvip::sensing
