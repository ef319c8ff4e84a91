// mvip-sensing: SensorFrame -> StateEstimate (see docs/components/sensing.md).
#include "mvip/sensing/registration.hpp"

int main(int argc, char** argv) { return mvip::runtime::component_main(argc, argv, mvip::sensing::registration()); }
