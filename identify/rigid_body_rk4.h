// Fixed-step RK4 of the rigid-body part of StateDerivative with logged actuator inputs, and
// the measurement model; templated so Jets run through it (identify's prediction model).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "core/dynamics.h"
#include "core/state.h"
#include "core/vehicle.h"
#include "identify/parameter_registry.h"
#include "identify/trials_data.h"

namespace simauv::identify {

/// Rigid-body states integrated: [u v w p q r | north east down | qw qx qy qz].
inline constexpr int kRigidStates = 13;
template <typename T>
using RigidState = Eigen::Matrix<T, kRigidStates, 1>;

/// Segment start parameters: [u v w p q r north east down roll pitch yaw].
inline constexpr int kStartStates = 12;

/// Actuator and ballast inputs at one instant (from the log, interpolated).
struct InputSample {
  double t_s = 0;  ///< the log's time of the sample (a tide's current is evaluated at it)
  double n_rps = 0;
  std::array<double, kMaxPlanes> plane_rad{};
  double fore_kg = 0, aft_kg = 0, payload_kg = -1;
};

/// Unit quaternion (w, x, y, z) of ZYX Euler angles, templated.
template <typename T>
Eigen::Matrix<T, 4, 1> QuaternionFromEulerT(const T& roll, const T& pitch, const T& yaw) {
  using std::cos;
  using std::sin;
  const T cr = cos(0.5 * roll), sr = sin(0.5 * roll), cp = cos(0.5 * pitch), sp = sin(0.5 * pitch),
          cy = cos(0.5 * yaw), sy = sin(0.5 * yaw);
  Eigen::Matrix<T, 4, 1> q;
  q << cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
      cr * cp * sy - sr * sp * cy;
  return q;
}

/// The 13 rigid-body states from a segment start vector.
template <typename T>
RigidState<T> RigidFromStart(const T* x0) {
  RigidState<T> x;
  for (int i = 0; i < 9; ++i) x(i) = x0[i];
  x.template segment<4>(9) = QuaternionFromEulerT<T>(x0[9], x0[10], x0[11]);
  return x;
}

/// The mass model (core/dynamics.h MassModelAt) of the last tank fills and payload asked for:
/// they change only while a tank pumps, so one segment's RK4 stages share one factorisation.
/// Valid for one vehicle and one water density (one cost evaluation).
template <typename T>
class MassModelCache {
 public:
  const MassModel<T>& At(const VehicleT<T>& v, double rho, const InputSample& in) {
    const double payload = in.payload_kg >= 0 ? in.payload_kg : v.mass.payload_kg;
    if (!valid_ || in.fore_kg != fore_kg_ || in.aft_kg != aft_kg_ || payload != payload_kg_) {
      mm_ = MassModelAt<T>(v, rho, T(in.fore_kg), T(in.aft_kg), payload);
      fore_kg_ = in.fore_kg;
      aft_kg_ = in.aft_kg;
      payload_kg_ = payload;
      valid_ = true;
    }
    return mm_;
  }

 private:
  bool valid_ = false;
  double fore_kg_ = 0, aft_kg_ = 0, payload_kg_ = 0;
  MassModel<T> mm_;
};

/// d/dt of the rigid-body states: StateDerivative with the actuator states set from the input,
/// the current taken at the input's time (a tide, EnvironmentT::AtTime) and the shaft speed
/// the logged one times `n_factor` (1 / the tachometer's scale factor).  `mass` (may be null)
/// keeps the mass model between calls with the same tank fills.
template <typename T>
RigidState<T> RigidDerivative(const VehicleT<T>& v, const EnvironmentT<T>& env_ref,
    const RigidState<T>& x, const InputSample& in, const T& n_factor = T(1.0),
    MassModelCache<T>* mass = nullptr) {
  using I = StateIndex;
  // Always re-referred (not only when the rate is non-zero): a Jet rate at 0 carries a derivative.
  const EnvironmentT<T> env = env_ref.AtTime(in.t_s);
  StateVector<T> full = StateVector<T>::Zero();
  full.template head<kRigidStates>() = x;
  ActuatorCommand cmd;
  for (std::size_t i = 0; i < v.planes.size(); ++i) {
    full(I::kDelta + static_cast<int>(i)) = T(in.plane_rad[i]);
    cmd.plane_rad[i] = in.plane_rad[i];
  }
  full(I::kPropN) = T(in.n_rps) * n_factor;
  full(I::kFore) = T(in.fore_kg);
  full(I::kAft) = T(in.aft_kg);
  cmd.rpm = in.n_rps * 60.0;
  cmd.payload_kg = in.payload_kg;
  const StateVector<T> xd = mass ? StateDerivative<T>(v, env, full, cmd, mass->At(v, env.rho_kgpm3, in))
                                 : StateDerivative<T>(v, env, full, cmd);
  return xd.template head<kRigidStates>();
}

/// One RK4 step of length h from x (whose derivative f0 is given) with inputs at the start,
/// middle and end of the step.
template <typename T>
RigidState<T> Rk4Step(const VehicleT<T>& v, const EnvironmentT<T>& env, const RigidState<T>& x,
    const RigidState<T>& f0, const InputSample& in0, const InputSample& in_mid, const InputSample& in1,
    double h, const T& n_factor = T(1.0), MassModelCache<T>* mass = nullptr) {
  const RigidState<T> k2 =
      RigidDerivative<T>(v, env, RigidState<T>(x + (0.5 * h) * f0), in_mid, n_factor, mass);
  const RigidState<T> k3 =
      RigidDerivative<T>(v, env, RigidState<T>(x + (0.5 * h) * k2), in_mid, n_factor, mass);
  const RigidState<T> k4 = RigidDerivative<T>(v, env, RigidState<T>(x + h * k3), in1, n_factor, mass);
  (void)in0;
  return x + (h / 6.0) * (f0 + 2.0 * k2 + 2.0 * k3 + k4);
}

/// Cubic Hermite interpolation between nodes (x0, f0) and (x1, f1) a step h apart, at tau in [0, 1].
template <typename T>
RigidState<T> Hermite(const RigidState<T>& x0, const RigidState<T>& f0, const RigidState<T>& x1,
    const RigidState<T>& f1, double h, double tau) {
  const double t2 = tau * tau, t3 = t2 * tau;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + tau, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  return h00 * x0 + (h10 * h) * f0 + h01 * x1 + (h11 * h) * f1;
}

/// Predicted measurement of channel c from the rigid-body state (SI; heading not wrapped): the
/// measurement equation y = scale * h(x) + offset (identify/README.md, "Measurement model");
/// `env` holds the current at the sample's time (for the speed over ground).
template <typename T>
T PredictChannel(
    int c, const RigidState<T>& x, const EnvironmentT<T>& env, const SensorOffsets<T>& off) {
  using std::sqrt;
  switch (c) {
    case kChNorth:
      return x(6);
    case kChEast:
      return x(7);
    case kChDepth:
      return off.depth_scale * x(8);
    case kChU:
      return off.speed_scale * x(0);
    case kChV:
      return off.speed_scale * x(1);
    case kChW:
      return off.speed_scale * x(2);
    case kChP:
      return x(3);
    case kChQ:
      return x(4);
    case kChR:
      return x(5);
    case kChStw:
      return off.speed_scale * sqrt(x(0) * x(0) + x(1) * x(1) + x(2) * x(2));
    default:
      break;
  }
  const Eigen::Matrix<T, 3, 1> e = EulerFromQuaternion<T>(x(9), x(10), x(11), x(12));
  if (c == kChRoll) return e(0) + off.roll;
  if (c == kChPitch) return e(1) + off.pitch;
  if (c == kChHeading) return e(2) + off.heading;
  // Speed over ground: horizontal part of R v + current.
  const Eigen::Matrix<T, 3, 3> R = RotationFromQuaternion<T>(x(9), x(10), x(11), x(12));
  const Eigen::Matrix<T, 3, 1> vg = R * x.template head<3>() + env.current_N_mps;
  return sqrt(vg(0) * vg(0) + vg(1) * vg(1) + 1e-12);
}

}  // namespace simauv::identify
