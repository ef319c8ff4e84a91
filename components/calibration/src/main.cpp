// mvip-calibration: CALIBRATE runs -> CalibrationResult (see docs/components/calibration.md).
#include "mvip/calibration/registration.hpp"

int main(int argc, char** argv) { return mvip::runtime::component_main(argc, argv, mvip::calibration::registration()); }
