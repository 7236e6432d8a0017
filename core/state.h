// The integrator's state vector: named index constants and typed views.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "core/vehicle.h"

namespace simauv {

/// Index constants of the state vector (docs/equations.md):
/// [u v w p q r | north east down | qw qx qy qz | delta_1..8 | deltadot_1..8 |
///  n_prop ndot_prop | m_fore m_aft | energy].
/// Velocities are through the water in B; the quaternion is q_NB, w-first.
struct StateIndex {
  static constexpr int kU = 0, kV = 1, kW = 2, kP = 3, kQ = 4, kR = 5;
  static constexpr int kNorth = 6, kEast = 7, kDown = 8;
  static constexpr int kQw = 9, kQx = 10, kQy = 11, kQz = 12;
  static constexpr int kDelta = 13;                      // kMaxPlanes deflections, rad
  static constexpr int kDeltaDot = kDelta + kMaxPlanes;  // kMaxPlanes rates, rad/s
  static constexpr int kPropN = kDeltaDot + kMaxPlanes;  // rev/s
  static constexpr int kPropNDot = kPropN + 1;           // rev/s^2
  static constexpr int kFore = kPropNDot + 1;            // kg of water
  static constexpr int kAft = kFore + 1;
  static constexpr int kEnergy = kAft + 1;  // J drawn from the battery
  static constexpr int kSize = kEnergy + 1;
};

template <typename T>
using StateVector = Eigen::Matrix<T, StateIndex::kSize, 1>;
template <typename T>
using Vec6T = Eigen::Matrix<T, 6, 1>;
template <typename T>
using Mat6T = Eigen::Matrix<T, 6, 6>;

/// The wrench [f; r x f] of a force f applied at r (body frame), component by component:
/// the same operations as Eigen's cross product, without 3-vector temporaries (in the
/// integrator's hot path those stall a store-to-load forward; core/hydroplanes.h).
template <typename T>
Vec6T<T> ForceAt(double r0, double r1, double r2, const T& f0, const T& f1, const T& f2) {
  Vec6T<T> out;
  out(0) = f0;
  out(1) = f1;
  out(2) = f2;
  out(3) = r1 * f2 - r2 * f1;
  out(4) = r2 * f0 - r0 * f2;
  out(5) = r0 * f1 - r1 * f0;
  return out;
}

/// What the vehicle's actuators are told to do (after the controller, before the actuators).
struct ActuatorCommand {
  double rpm = 0;                              ///< propeller shaft rpm
  std::array<double, kMaxPlanes> plane_rad{};  ///< each plane's deflection set point
  double fore_fill_kg = -1;                    ///< tank set points; < 0 means hold
  double aft_fill_kg = -1;
  double payload_kg = -1;  ///< < 0 means the vehicle file's payload
};

/// Euler angles (roll, pitch, yaw; ZYX) of a unit quaternion q_NB, radians.
template <typename T>
Eigen::Matrix<T, 3, 1> EulerFromQuaternion(const T& qw, const T& qx, const T& qy, const T& qz) {
  using std::asin;
  using std::atan2;
  const T sinp = T(2.0) * (qw * qy - qz * qx);
  const T pitch = sinp >= 1.0 ? T(M_PI / 2) : (sinp <= -1.0 ? T(-M_PI / 2) : asin(sinp));
  const T roll = atan2(T(2.0) * (qw * qx + qy * qz), T(1.0) - T(2.0) * (qx * qx + qy * qy));
  const T yaw = atan2(T(2.0) * (qw * qz + qx * qy), T(1.0) - T(2.0) * (qy * qy + qz * qz));
  return {roll, pitch, yaw};
}

/// Unit quaternion q_NB (w, x, y, z) from roll, pitch, yaw (ZYX), radians.
inline Eigen::Vector4d QuaternionFromEuler(double roll, double pitch, double yaw) {
  Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  return {q.w(), q.x(), q.y(), q.z()};
}

/// A state at rest at the vehicle's initial tank fills, level, at the given depth and
/// through-water surge speed, propeller at `rpm`.
StateVector<double> InitialState(
    const Vehicle& vehicle, double depth_m, double stw_mps, double rpm, double heading_rad = 0.0);

}  // namespace simauv
