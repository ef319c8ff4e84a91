// mvip-host: several flight components co-located on one participant, e.g.
//   mvip-host --dds fast --domain 5 sensing control allocation
#include "mvip/allocation/registration.hpp"
#include "mvip/calibration/registration.hpp"
#include "mvip/control/registration.hpp"
#include "mvip/health/registration.hpp"
#include "mvip/plant/registration.hpp"
#include "mvip/sensing/registration.hpp"

int main(int argc, char** argv) {
  using namespace mvip;
  return runtime::host_main(argc, argv,
                            {plant::registration(), sensing::registration(), control::registration(),
                             allocation::registration(), health::registration(), calibration::registration()});
}
