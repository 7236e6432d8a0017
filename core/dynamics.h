// The full right-hand side: 6-DOF motion, actuators, shaft, ballast and energy, written once
// over the scalar type so double, ceres::Jet and nested Jets run the same physics.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/battery.h"
#include "core/free_surface.h"
#include "core/hull_forces.h"
#include "core/hydroplanes.h"
#include "core/motor.h"
#include "core/propeller.h"
#include "core/rigid_body.h"
#include "core/state.h"
#include "core/vehicle.h"

namespace simauv {

/// Quantities computed on the way to the state derivative, for output and trim.
template <typename T>
struct DynamicsOutputs {
  T thrust_N{0.0};  ///< open-water thrust of the screw
  T propeller_torque_Nm{0.0};
  T advance_ratio{0.0};
  T KT{0.0}, KQ{0.0};
  T shaft_power_W{0.0};        ///< 2 pi n Q delivered to the propeller
  T motor_power_W{0.0};        ///< mechanical power at the motor
  T electrical_power_W{0.0};   ///< drawn from the battery, hotel load included
  T drag_N{0.0};               ///< -X of hull and planes (resistance), for reporting
  T hull_immersion{1.0};       ///< submerged fraction of the hull profile's volume (1: under water)
  T propeller_immersion{1.0};  ///< submerged fraction of the propeller disc
  Vec6T<T> tau_hull = Vec6T<T>::Zero(), tau_planes = Vec6T<T>::Zero(), tau_prop = Vec6T<T>::Zero(),
           tau_hydrostatic = Vec6T<T>::Zero();
};

/// Rotation matrix R_NB from a (not necessarily unit) quaternion w-first.
template <typename T>
Eigen::Matrix<T, 3, 3> RotationFromQuaternion(const T& w, const T& x, const T& y, const T& z) {
  using std::sqrt;
  const T s = T(1.0) / sqrt(w * w + x * x + y * y + z * z);
  const T a = w * s, b = x * s, c = y * s, d = z * s;
  Eigen::Matrix<T, 3, 3> R;
  R << 1.0 - 2.0 * (c * c + d * d), 2.0 * (b * c - a * d), 2.0 * (b * d + a * c), 2.0 * (b * c + a * d),
      1.0 - 2.0 * (b * b + d * d), 2.0 * (c * d - a * b), 2.0 * (b * d - a * c), 2.0 * (c * d + a * b),
      1.0 - 2.0 * (b * b + c * c);
  return R;
}

/// Propeller force and moment in B, and its load.  Advance speed from the through-water
/// axial velocity at the screw and the wake fraction; thrust deduction on the net force.
template <typename T>
Vec6T<T> PropellerWrench(
    const PropulsionT<T>& p, const T& n_rps, const Vec6T<T>& nu, double rho, PropellerLoad<T>* load) {
  using std::sqrt;
  // Component by component, the same operations as v = nu_v + omega x r and r x f (vector
  // temporaries stall a store-to-load forward in the integrator; core/hydroplanes.h).
  const double r0 = p.position_m(0), r1 = p.position_m(1), r2 = p.position_m(2);
  const T &wp = nu(3), &wq = nu(4), &wr = nu(5);
  const T v0 = nu(0) + (wq * r2 - wr * r1);
  const T v1 = nu(1) + (wr * r0 - wp * r2);
  const T v2 = nu(2) + (wp * r1 - wq * r0);
  const T va = (1.0 - p.wake_fraction) * v0;
  const BSeriesScrew<T> screw{p.pitch_ratio, p.area_ratio, p.blades};
  *load = PropellerThrustTorque<T>(screw, p.diameter_m, n_rps, va, rho);
  load->thrust_N = load->thrust_N * p.thrust_factor;
  load->torque_Nm = load->torque_Nm * p.torque_factor;
  const T cross2 = v1 * v1 + v2 * v2;
  const T speed2 = cross2 + v0 * v0 + 1e-6;
  const T sin2beta = cross2 / speed2;
  const T thrust = load->thrust_N * (1.0 + p.crossflow_thrust_coeff * sin2beta);
  load->thrust_N = thrust;
  Vec6T<T> tau = ForceAt<T>(r0, r1, r2, thrust * (1.0 - p.thrust_deduction), T(0.0), T(0.0));
  tau(3) -= double(p.rotation) * load->torque_Nm;
  return tau;
}

/// What the right-hand side needs that changes only with the tank fills, the payload and
/// the water density: the combined mass, the added mass M_A and the factored generalised
/// mass matrix M = M_RB + M_A; with them the planes' constants (their unit normals and
/// command limits, libm calls on fixed numbers).  An integrator keeps one while the tanks
/// stand still, and while they move rebuilds only the mass part (MassModelAt with a model
/// of the same vehicle and water).
template <typename T>
struct MassModel {
  MassProperties<T> mp;
  Mat6T<T> MA;
  Eigen::PartialPivLU<Mat6T<T>> lu;                      ///< of M_RB + M_A
  std::array<Vec3, kMaxPlanes> plane_normal{};           ///< PlaneNormal of each plane
  std::array<double, kMaxPlanes> plane_command_limit{};  ///< PlaneCommandLimit of each plane
  /// DeepBelow of the vehicle: at or below this depth of the body origin the hull, the
  /// screw and every plane are under water at any attitude (infinite: always test).
  double deep_below_m = std::numeric_limits<double>::infinity();
};

/// A depth of the body origin below which every part the free surface acts on (the hull's
/// station discs, the screw's disc, each plane's span) is under water whatever the
/// attitude: the largest distance of any of their points from the origin, |x_k| + d_k / 2,
/// |r_screw| + D / 2, |r_plane| + span / 2, plus 1 cm for rounding.  There the free
/// surface's factors are exactly 1 (core/free_surface.h), so StateDerivative skips them.
template <typename T>
double DeepBelow(const VehicleT<T>& v) {
  double r = 0;
  bool finite = true;
  auto reach = [&](double d) {
    finite = finite && std::isfinite(d);
    r = std::max(r, d);
  };
  const HullT<T>& h = v.hull;
  for (std::size_t k = 0; k < h.station_x_m.size() && k < h.station_diameter_m.size(); ++k)
    reach(std::abs(h.station_x_m[k]) + 0.5 * std::abs(h.station_diameter_m[k]));
  reach(v.propulsion.position_m.norm() + 0.5 * std::abs(PlaneScalar(v.propulsion.diameter_m)));
  for (const PlaneT<T>& pl : v.planes) reach(pl.position_m.norm() + PlaneHalfSpan(pl));
  return finite ? r + 0.01 : std::numeric_limits<double>::infinity();
}

/// The payload mass the right-hand side uses for a command (< 0: the vehicle file's).
template <typename T>
double PayloadOf(const VehicleT<T>& v, const ActuatorCommand& cmd) {
  return cmd.payload_kg >= 0 ? cmd.payload_kg : v.mass.payload_kg;
}

/// Rebuilds the mass part of *mm (combined mass, factored mass matrix) at these tank fills
/// and payload, keeping its added mass and planes' constants: *mm must be a model of the
/// same vehicle in the same water (they are the same numbers computed the same way).
template <typename T>
void UpdateMassModel(
    MassModel<T>* mm, const VehicleT<T>& v, const T& fore_kg, const T& aft_kg, double payload_kg) {
  mm->mp = CombinedMass<T>(v, fore_kg, aft_kg, payload_kg);
  mm->lu.compute(RigidBodyMassMatrix<T>(mm->mp) + mm->MA);
}

template <typename T>
MassModel<T> MassModelAt(
    const VehicleT<T>& v, double rho, const T& fore_kg, const T& aft_kg, double payload_kg) {
  MassModel<T> mm;
  mm.MA = AddedMassMatrix<T>(v.hull, rho);
  const int np = std::min(static_cast<int>(v.planes.size()), kMaxPlanes);
  for (int i = 0; i < np; ++i) {
    mm.plane_normal[i] = PlaneNormal(v.planes[i].dihedral_rad);
    mm.plane_command_limit[i] = PlaneCommandLimit(v.planes[i]);
  }
  mm.deep_below_m = DeepBelow(v);
  UpdateMassModel<T>(&mm, v, fore_kg, aft_kg, payload_kg);
  return mm;
}

/// State derivative xdot = f(x, command) with the mass model of x's tank fills and the
/// command's payload (MassModelAt; the caller guarantees they match).  `out` may be null.
template <typename T>
StateVector<T> StateDerivative(const VehicleT<T>& v, const EnvironmentT<T>& env, const StateVector<T>& x,
    const ActuatorCommand& cmd, const MassModel<T>& mass, DynamicsOutputs<T>* out = nullptr) {
  using I = StateIndex;
  using std::abs;
  StateVector<T> xd = StateVector<T>::Zero();
  const double rho = env.rho_kgpm3;
  const Vec6T<T> nu = x.template segment<6>(I::kU);

  const Eigen::Matrix<T, 3, 3> R = RotationFromQuaternion<T>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
  const Vec3T<T> down_B = R.transpose().col(2);

  const MassProperties<T>& mp = mass.mp;
  const Mat6T<T>& MA = mass.MA;

  DynamicsOutputs<T> o;
  o.tau_hull = HullDerivativeWrench<T>(v.hull, rho, nu) + CrossflowDragWrench<T>(v.hull, rho, nu) +
               FrictionDragWrench<T>(v.hull, rho, env.kinematic_viscosity_m2ps, nu);
  const int np = static_cast<int>(v.planes.size());
  // The sea surface (core/free_surface.h): the planes' and the screw's forces fade as they
  // leave the water; buoyancy and its centre follow the submerged part of the hull.  Deep,
  // every factor is exactly 1 and nothing is multiplied.
  const T depth = x(I::kDown);
  const bool deep = PlaneScalar(depth) >= mass.deep_below_m;  // every factor below is 1
  for (int i = 0; i < np; ++i) {
    const Vec6T<T> f = PlaneWrench<T>(v.planes[i], mass.plane_normal[i], x(I::kDelta + i), nu, rho);
    const T immersion = deep ? T(1.0) : PlaneImmersion<T>(v.planes[i], depth, down_B);
    if (immersion < 1.0) {
      o.tau_planes += immersion * f;
    } else {
      o.tau_planes += f;
    }
  }
  PropellerLoad<T> load;
  o.tau_prop = PropellerWrench<T>(v.propulsion, x(I::kPropN), nu, rho, &load);
  const T prop_immersion = deep ? T(1.0) : PropellerImmersion<T>(v.propulsion, depth, down_B);
  if (prop_immersion < 1.0) {
    o.tau_prop = prop_immersion * o.tau_prop;
    load.thrust_N = prop_immersion * load.thrust_N;
    load.torque_Nm = prop_immersion * load.torque_Nm;
  }
  const HullSubmergence<T> surface =
      deep ? HullSubmergence<T>{} : SubmergedHull<T>(v.hull, depth, down_B);
  o.tau_hydrostatic = HydrostaticWrench<T>(v, mp, down_B, env, depth, &surface);
  o.hull_immersion = surface.volume_fraction;
  o.propeller_immersion = prop_immersion;

  const Vec6T<T> tau = o.tau_hull + o.tau_planes + o.tau_prop + o.tau_hydrostatic -
                       RigidBodyCoriolis<T>(mp, nu) - AddedMassCoriolis<T>(MA, nu);
  xd.template segment<6>(I::kU) = mass.lu.solve(tau);

  // Kinematics: ground velocity = through-water velocity + current.
  const Vec3T<T> vel_N = R * nu.template head<3>() + env.current_N_mps;
  xd.template segment<3>(I::kNorth) = vel_N;
  const T qw = x(I::kQw), qx = x(I::kQx), qy = x(I::kQy), qz = x(I::kQz);
  const T p = nu(3), q = nu(4), r = nu(5);
  const T norm_err = qw * qw + qx * qx + qy * qy + qz * qz - 1.0;
  constexpr double kNormGain = 1.0;  // 1/s
  xd(I::kQw) = 0.5 * (-qx * p - qy * q - qz * r) - kNormGain * norm_err * qw;
  xd(I::kQx) = 0.5 * (qw * p + qy * r - qz * q) - kNormGain * norm_err * qx;
  xd(I::kQy) = 0.5 * (qw * q + qz * p - qx * r) - kNormGain * norm_err * qy;
  xd(I::kQz) = 0.5 * (qw * r + qx * q - qy * p) - kNormGain * norm_err * qz;

  // Actuators.
  for (int i = 0; i < np; ++i) {
    xd(I::kDelta + i) = x(I::kDeltaDot + i);
    xd(I::kDeltaDot + i) = PlaneAcceleration<T>(v.planes[i], mass.plane_command_limit[i],
        cmd.plane_rad[i], x(I::kDelta + i), x(I::kDeltaDot + i));
  }
  const PropulsionT<T>& pr = v.propulsion;
  xd(I::kPropN) = x(I::kPropNDot);
  xd(I::kPropNDot) = ShaftAcceleration<T>(pr, cmd.rpm, x(I::kPropN), x(I::kPropNDot), load.torque_Nm);

  // Ballast tanks: first order towards the set point, at most the fill rate.
  auto tank_rate = [](const TankT& tank, double set_kg, const T& m) -> T {
    if (set_kg < 0) return T(0.0);
    constexpr double kTankTime = 10.0;  // s
    const double target = std::clamp(set_kg, 0.0, tank.capacity_kg);
    T rate = (target - m) / kTankTime;
    if (rate > tank.fill_rate_kgps) rate = T(tank.fill_rate_kgps);
    if (rate < -tank.fill_rate_kgps) rate = T(-tank.fill_rate_kgps);
    return rate;
  };
  xd(I::kFore) = tank_rate(v.mass.fore, cmd.fore_fill_kg, x(I::kFore));
  xd(I::kAft) = tank_rate(v.mass.aft, cmd.aft_fill_kg, x(I::kAft));

  // Power and energy.
  o.thrust_N = load.thrust_N;
  o.propeller_torque_Nm = load.torque_Nm;
  o.advance_ratio = load.advance_ratio;
  o.KT = load.KT;
  o.KQ = load.KQ;
  o.shaft_power_W = 2.0 * M_PI * x(I::kPropN) * load.torque_Nm;
  o.motor_power_W = MotorMechanicalPower<T>(pr, x(I::kPropN), x(I::kPropNDot), load.torque_Nm);
  o.electrical_power_W = BatteryPower<T>(v.power, pr.motor_efficiency, o.motor_power_W);
  o.drag_N = -(o.tau_hull(0) + o.tau_planes(0));
  xd(I::kEnergy) = o.electrical_power_W;
  if (out) *out = o;
  return xd;
}

/// State derivative xdot = f(x, command) (docs/equations.md).  `out` may be null.
template <typename T>
StateVector<T> StateDerivative(const VehicleT<T>& v, const EnvironmentT<T>& env, const StateVector<T>& x,
    const ActuatorCommand& cmd, DynamicsOutputs<T>* out = nullptr) {
  using I = StateIndex;
  return StateDerivative<T>(
      v, env, x, cmd, MassModelAt<T>(v, env.rho_kgpm3, x(I::kFore), x(I::kAft), PayloadOf(v, cmd)), out);
}

/// Kinetic energy 0.5 nu' (M_RB + M_A) nu of the vehicle and its added mass (J).
template <typename T>
T KineticEnergy(const VehicleT<T>& v, const EnvironmentT<T>& env, const StateVector<T>& x) {
  using I = StateIndex;
  const MassProperties<T> mp = CombinedMass<T>(v, x(I::kFore), x(I::kAft), v.mass.payload_kg);
  const Mat6T<T> M = RigidBodyMassMatrix<T>(mp) + AddedMassMatrix<T>(v.hull, env.rho_kgpm3);
  const Vec6T<T> nu = x.template segment<6>(I::kU);
  return 0.5 * nu.dot(M * nu);
}

}  // namespace simauv
