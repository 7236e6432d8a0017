// Rigid-body mass properties with ballast and payload, M_RB, C_RB and hydrostatics.
#pragma once

#include <Eigen/Core>

#include "core/free_surface.h"
#include "core/state.h"
#include "core/vehicle.h"

namespace simauv {

template <typename T>
Eigen::Matrix<T, 3, 3> Skew(const Vec3T<T>& a) {
  Eigen::Matrix<T, 3, 3> s;
  s << T(0.0), -a(2), a(1), a(2), T(0.0), -a(0), -a(1), a(0), T(0.0);
  return s;
}

/// Mass, centre of gravity and inertia about the body origin of hull + tanks + payload.
template <typename T>
struct MassProperties {
  T mass_kg;
  Vec3T<T> cg_m;
  Eigen::Matrix<T, 3, 3> inertia_origin_kgm2;
};

/// Combines the hull's mass with the tank water (fore_kg, aft_kg) and the payload, all as
/// point masses except the hull (parallel-axis theorem about the body origin).
template <typename T>
MassProperties<T> CombinedMass(
    const VehicleT<T>& v, const T& fore_kg, const T& aft_kg, double payload_kg) {
  const MassT<T>& m = v.mass;
  MassProperties<T> out;
  const Vec3T<T> rf = m.fore.position_m.template cast<T>();
  const Vec3T<T> ra = m.aft.position_m.template cast<T>();
  const Vec3T<T> rp = m.payload_position_m.template cast<T>();
  out.mass_kg = m.mass_kg + fore_kg + aft_kg + T(payload_kg);
  out.cg_m = (m.mass_kg * m.cg_m + fore_kg * rf + aft_kg * ra + T(payload_kg) * rp) / out.mass_kg;
  // Parallel axis: I_O = I_G - m S(r)^2 for each body.
  const Eigen::Matrix<T, 3, 3> sh = Skew<T>(m.cg_m), sf = Skew<T>(rf), sa = Skew<T>(ra),
                               sp = Skew<T>(rp);
  out.inertia_origin_kgm2 = m.inertia_cg_kgm2.template cast<T>() - m.mass_kg * sh * sh -
                            fore_kg * sf * sf - aft_kg * sa * sa - T(payload_kg) * sp * sp;
  return out;
}

/// Rigid-body mass matrix about the body origin (Fossen 2011 eq. 3.44).
template <typename T>
Mat6T<T> RigidBodyMassMatrix(const MassProperties<T>& mp) {
  Mat6T<T> M = Mat6T<T>::Zero();
  const Eigen::Matrix<T, 3, 3> s = Skew<T>(mp.cg_m);
  M.template topLeftCorner<3, 3>() = mp.mass_kg * Eigen::Matrix<T, 3, 3>::Identity();
  M.template topRightCorner<3, 3>() = -mp.mass_kg * s;
  M.template bottomLeftCorner<3, 3>() = mp.mass_kg * s;
  M.template bottomRightCorner<3, 3>() = mp.inertia_origin_kgm2;
  return M;
}

/// C_RB(nu) nu in the linear-velocity-independent form (Fossen 2011 eq. 3.57), valid with
/// nu the through-water velocity in a constant irrotational current.
template <typename T>
Vec6T<T> RigidBodyCoriolis(const MassProperties<T>& mp, const Vec6T<T>& nu) {
  const Vec3T<T> v = nu.template head<3>(), w = nu.template tail<3>();
  const Eigen::Matrix<T, 3, 3> S = Skew<T>(w), G = Skew<T>(mp.cg_m);
  Vec6T<T> out;
  out.template head<3>() = mp.mass_kg * S * v - mp.mass_kg * S * G * w;
  out.template tail<3>() = mp.mass_kg * G * S * v - Skew<T>(Vec3T<T>(mp.inertia_origin_kgm2 * w)) * w;
  return out;
}

/// Weight and buoyancy wrench in B.  `down_B` is the NED down axis expressed in B; the
/// displaced volume shrinks by volume_loss_m3_per_m per metre of `depth_m` (hull compression).
/// `surface` (core/free_surface.h SubmergedHull; null: deep) scales the displaced volume by
/// the submerged fraction of the hull profile and moves the centre of buoyancy by the shift
/// of the submerged part's centroid.  A whole submergence changes nothing (bit-identical).
template <typename T>
Vec6T<T> HydrostaticWrench(const VehicleT<T>& v, const MassProperties<T>& mp, const Vec3T<T>& down_B,
    const EnvironmentT<T>& env, const T& depth_m = T(0.0), const HullSubmergence<T>* surface = nullptr) {
  const T W = mp.mass_kg * env.gravity_mps2;
  T B = env.rho_kgpm3 * env.gravity_mps2 * (v.mass.volume_m3 - v.mass.volume_loss_m3_per_m * depth_m);
  Vec3T<T> cb = v.mass.cb_m;
  if (surface && !surface->whole) {
    // Above the surface the hull is not compressed: the volume is the one at depth 0.
    if (depth_m < 0.0) B = env.rho_kgpm3 * env.gravity_mps2 * v.mass.volume_m3;
    B = B * surface->volume_fraction;
    cb += surface->centroid_shift_m;
  }
  const Vec3T<T> fw = W * down_B, fb = -B * down_B;
  Vec6T<T> out;
  out.template head<3>() = fw + fb;
  out.template tail<3>() = mp.cg_m.cross(fw) + cb.cross(fb);
  return out;
}

}  // namespace simauv
