// mvip-allocation: WrenchCommand (+ ModeState) -> CoilCurrents (see docs/components/allocation.md).
#include "mvip/allocation/registration.hpp"

int main(int argc, char** argv) { return mvip::runtime::component_main(argc, argv, mvip::allocation::registration()); }
