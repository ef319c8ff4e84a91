// mvip-health: the mode manager and FDIR on the bus (see docs/components/health.md).
#include "mvip/health/registration.hpp"

int main(int argc, char** argv) { return mvip::runtime::component_main(argc, argv, mvip::health::registration()); }
