#include "mvip/core/actuator_model.hpp"

namespace mvip::core {

Vec8 force_constants(const std::array<ActuatorModel, kCoils>& models, const CoilYz& yz) {
  Vec8 q;
  for (std::size_t m = 0; m < models.size(); ++m) {
    q(static_cast<int>(m)) = force_constant(models[m], yz[m](0), yz[m](1));
  }
  return q;
}

ActuatorModel calibrated_fem_model(double k) {
  // 0.92: measured / FEM force ratio of section 3.1; 2400 /m^2 gives the 12 %
  // field variation over +/-5 mm (Fig. 6a).
  constexpr double kMeasuredOverFem = 0.92;
  constexpr double kCurvature = 2400.0;
  const double c = kMeasuredOverFem * k;
  return ActuatorModel{{c, 0.0, 0.0, -kCurvature * c, 0.0, kCurvature * c, 0.0, 0.0, 0.0, 0.0}};
}

}  // namespace mvip::core
