// Fixed-size linear-algebra types and index conventions shared by the whole
// flight core. Everything here is SI: metres, radians, newtons, amperes, seconds.
#pragma once

#include <Eigen/Core>
#include <bitset>
#include <cstddef>
#include <cstdint>

namespace mvip::core {

inline constexpr int kCoils = 8;       // Lorentz actuators, numbered 1..8 as in eq. 1b
inline constexpr int kDof = 6;         // rigid-body degrees of freedom
inline constexpr int kPsdChannels = 6; // p1y p2y p3y p1z p2z p3z (eq. 8 order)

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec8 = Eigen::Matrix<double, 8, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat68 = Eigen::Matrix<double, 6, 8>;  // wrench from per-coil forces (C_K)
using Mat86 = Eigen::Matrix<double, 8, 6>;

// Generalised-coordinate and wrench order used everywhere except at the PSD
// interface: [x y z rx ry rz] and [Fx Fy Fz tau_x tau_y tau_z].
// The paper's Euler angles (eq. 12) map as psi = rx, theta = ry, phi = rz,
// with R = Rx(psi) * Ry(theta) * Rz(phi).
enum Axis : int { kX = 0, kY = 1, kZ = 2, kRx = 3, kRy = 4, kRz = 5 };

// Bit i set <=> coil i+1 is healthy and may be used by the allocator.
using CoilMask = std::bitset<kCoils>;
inline CoilMask all_coils_healthy() { return CoilMask{}.set(); }

// Floater pose relative to the stator frame S_B.
struct Pose {
  Vec3 position = Vec3::Zero();  // m, ^B P_FORG
  Vec3 angles = Vec3::Zero();    // rad, [psi theta phi] = rotation about x, y, z

  Vec6 as_vector() const {
    Vec6 v;
    v << position, angles;
    return v;
  }
  static Pose from_vector(const Vec6& v) { return Pose{v.head<3>(), v.tail<3>()}; }
};

// One raw sample of the sensor suite, as the hardware (or the plant) delivers it.
struct SensorSample {
  std::uint64_t seq = 0;
  double time_s = 0.0;
  Vec6 psd = Vec6::Zero();           // m, [p1y p2y p3y p1z p2z p3z] (eq. 8 order)
  Vec3 floater_accel = Vec3::Zero(); // m/s^2, proper acceleration at the floater CoM, S_B axes
  Vec3 stator_accel = Vec3::Zero();  // m/s^2, proper acceleration of the stator, S_B axes
  std::bitset<12> valid = std::bitset<12>{}.set();  // bits 0-5 PSD, 6-8 floater, 9-11 stator
};

}  // namespace mvip::core
