// mvip-plant: the simulated platform (see docs/components/plant.md).
#include "mvip/plant/registration.hpp"

int main(int argc, char** argv) { return mvip::runtime::component_main(argc, argv, mvip::plant::registration()); }
