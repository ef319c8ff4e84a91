// Eq. 11: Q_i(y, z), the force per ampere of coil i at its position (y, z)
// in its yoke frame (see coil_geometry.hpp). Hot path: no allocation.
#pragma once

#include <array>

#include "mvip/core/coil_geometry.hpp"
#include "mvip/core/platform_config.hpp"

namespace mvip::core {

// Eq. 11 for one coil, N/A. Horner-free on purpose: the ten monomials are the
// documented basis, and this is 20 flops.
inline double force_constant(const ActuatorModel& model, double y, double z) {
  const auto& g = model.g;
  const double y2 = y * y, z2 = z * z, yz = y * z;
  return g[0] + g[1] * y + g[2] * z + g[3] * y2 + g[4] * yz + g[5] * z2 + g[6] * y2 * y +
         g[7] * y2 * z + g[8] * y * z2 + g[9] * z2 * z;
}

// Eq. 11 for all eight coils: the diagonal of Q in eq. 19.
Vec8 force_constants(const std::array<ActuatorModel, kCoils>& models, const CoilYz& yz);

// The calibrated controller model shipped in default.yaml: 0.92 of the FEM
// field Q_fem = K (1 - 2400 y^2 + 2400 z^2), K = force_constant_npa.
ActuatorModel calibrated_fem_model(double force_constant_npa);

}  // namespace mvip::core
