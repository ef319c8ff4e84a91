// mvip-control: StateEstimate -> WrenchCommand (see docs/components/control.md).
#include "mvip/control/registration.hpp"

int main(int argc, char** argv) { return mvip::runtime::component_main(argc, argv, mvip::control::registration()); }
