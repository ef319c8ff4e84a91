// The commit and tree state mvip-verify was built from: defined in a file
// CMake generates at every build (build_stamp.cmake), linked into the
// executable only, so the runner library and its tests stay independent of it.
#pragma once

#include "provenance.hpp"

namespace mvip::verification {

BuildStamp build_stamp();

}  // namespace mvip::verification
