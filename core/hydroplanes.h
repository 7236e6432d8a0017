// Hydroplanes: each plane's lift and drag from its own deflection and local inflow, and the
// second-order, rate- and angle-limited actuator response.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/state.h"
#include "core/vehicle.h"

namespace simauv {

/// Unit normal of a plane with dihedral G: n = x_B cross [0, cos G, sin G].
inline Vec3 PlaneNormal(double dihedral_rad) {
  return {0.0, -std::sin(dihedral_rad), std::cos(dihedral_rad)};
}

/// Normal-force coefficient of a flat plate broadside to the flow, the plane's post-stall
/// model: a square plate, Hoerner, Fluid-Dynamic Drag (1965), ch. 3, C_D = 1.17 (the
/// planes' exposed aspect ratios, 0.34 to 1.2, are near that of a square plate).
inline constexpr double kPlateNormalForceCoeff = 1.17;

/// The scalar part of a double or a ceres::Jet (a Jet's value is its member a).
inline double PlaneScalar(double x) { return x; }
template <typename J>
double PlaneScalar(const J& x) {
  return PlaneScalar(x.a);
}

/// Angle of attack at which the flat plate has fully taken over from the attached-flow
/// model (the blend starts at the plane's stall angle).
inline double PlateTakeoverAngle(double stall_rad) {
  return std::min(2.0 * stall_rad, 0.5 * (stall_rad + 0.5 * M_PI));
}

/// Lift and drag coefficients of a plane at angle of attack alpha (rad, any value):
/// docs/equations.md, "Hydroplanes".  alpha is first reduced to the angle between the
/// flow and the chord line, a in (-pi/2, pi/2] (a symmetric section in flow from its
/// trailing edge is taken as the same section turned round).  Up to the stall angle the
/// attached-flow model, C_L = C_Lalpha a_s tanh(a / a_s) with induced drag; from there to
/// PlateTakeoverAngle a quintic blend (C2) to the flat plate, C_L = C_N sin a cos a,
/// C_D = C_D0 + C_N sin^2 a, which holds alone beyond it.  Both pieces of the flat plate
/// have period pi, so the reduction's jump at |a| = pi/2 is invisible.  Below stall the
/// coefficients are exactly the attached-flow ones.
template <typename T>
void PlaneCoefficients(const PlaneT<T>& plane, const T& alpha, T* cl, T* cd) {
  using std::abs;
  using std::cos;
  using std::sin;
  using std::tanh;
  // round(q) is 0 exactly when |q| < 0.5: the libm call only for a reversed flow.
  const double q_turns = PlaneScalar(alpha) / M_PI;
  const double turns = std::abs(q_turns) < 0.5 ? 0.0 : std::round(q_turns);
  const T a = turns == 0.0 ? alpha : T(alpha - turns * M_PI);
  const double a1 = plane.stall_rad, a2 = PlateTakeoverAngle(plane.stall_rad);
  const double a_abs = std::abs(PlaneScalar(a));
  T cl_attached = T(0.0), cd_attached = T(0.0);
  if (a_abs < a2) {
    cl_attached = plane.lift_slope_per_rad * plane.stall_rad * tanh(a / plane.stall_rad);
    // Induced drag with the hull as a reflection plane (effective aspect ratio 2 AR, the
    // same assumption as the lift slope) and an Oswald factor of 0.9.
    cd_attached = plane.cd0 + cl_attached * cl_attached / (M_PI * 0.9 * 2.0 * plane.aspect_ratio);
    if (a_abs <= a1) {
      *cl = cl_attached;
      *cd = cd_attached;
      return;
    }
  }
  const T s = sin(a), c = cos(a);
  const T cl_plate = kPlateNormalForceCoeff * s * c;
  const T cd_plate = plane.cd0 + kPlateNormalForceCoeff * s * s;
  if (a_abs >= a2) {
    *cl = cl_plate;
    *cd = cd_plate;
    return;
  }
  const T t = (abs(a) - a1) / (a2 - a1);
  const T w = t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
  *cl = cl_attached + w * (cl_plate - cl_attached);
  *cd = cd_attached + w * (cd_plate - cd_attached);
}

/// Force and moment of one plane at deflection delta (rad) for through-water body velocity nu.
/// docs/equations.md, "Hydroplanes".  The flow is the water's velocity relative to the
/// plane in the plane's chord-normal plane (x_B, n); its spanwise part is neglected.  Lift
/// acts at right angles to that flow, drag along it, in any direction of the flow: ahead,
/// astern or broadside.
/// `normal` is PlaneNormal(plane.dihedral_rad), which an integrator computes once per plane.
template <typename T>
Vec6T<T> PlaneWrench(
    const PlaneT<T>& plane, const Vec3& normal, const T& delta, const Vec6T<T>& nu, double rho) {
  using std::atan2;
  using std::sqrt;
  // Written out component by component (the same operations in the same order as the
  // vector form v = nu_v + omega x r, va = v_x, vn = -v . n, f = h (A x + B n), r x f): the
  // vector temporaries cost a stalled store-to-load forward per plane in the integrator.
  const double r0 = plane.position_m(0), r1 = plane.position_m(1), r2 = plane.position_m(2);
  const double n0 = normal(0), n1 = normal(1), n2 = normal(2);
  const T &p = nu(3), &q = nu(4), &w = nu(5);
  const T v0 = nu(0) + (q * r2 - w * r1);
  const T v1 = nu(1) + (w * r0 - p * r2);
  const T v2 = nu(2) + (p * r1 - q * r0);
  const T va = v0;                                // axial speed of the plane through the water
  const T vn = -((v0 * n0 + v1 * n1) + v2 * n2);  // water's velocity along +n relative to the plane
  const T speed_sq = va * va + vn * vn;
  // The force is homogeneous of degree 2 in (va, vn): it and its derivative vanish at rest.
  if (PlaneScalar(speed_sq) < 1e-24) return Vec6T<T>::Zero();
  const T alpha = plane.effectiveness * (delta + plane.offset_rad) + atan2(vn, va);
  T cl, cd;
  PlaneCoefficients<T>(plane, alpha, &cl, &cd);
  // q (cl e_L + cd e_D), e_L = (vn x + va n) / |V|, e_D = (-va x + vn n) / |V| (the flow).
  const T half_rho_s_speed = 0.5 * rho * plane.area_m2 * sqrt(speed_sq);
  const T A = cl * vn - cd * va, B = cl * va + cd * vn;
  return ForceAt<T>(r0, r1, r2, half_rho_s_speed * (A * 1.0 + B * n0),
      half_rho_s_speed * (A * 0.0 + B * n1), half_rho_s_speed * (A * 0.0 + B * n2));
}

template <typename T>
Vec6T<T> PlaneWrench(const PlaneT<T>& plane, const T& delta, const Vec6T<T>& nu, double rho) {
  return PlaneWrench<T>(plane, PlaneNormal(plane.dihedral_rad), delta, nu, rho);
}

/// Overshoot of a second-order step response with damping ratio zeta (0 when zeta >= 1).
inline double SecondOrderOvershoot(double zeta) {
  return zeta >= 1.0 ? 0.0 : std::exp(-zeta * M_PI / std::sqrt(1.0 - zeta * zeta));
}

/// The clamp of the plane's command: max_deflection / (1 + overshoot) (rad).
template <typename T>
double PlaneCommandLimit(const PlaneT<T>& plane) {
  return plane.max_deflection_rad / (1.0 + SecondOrderOvershoot(plane.damping_ratio));
}

/// Second derivative of a plane's deflection.  For small signals this is exactly
/// delta'' = wn^2 (cmd - delta) - 2 zeta wn delta'; the rate the response asks for,
/// (wn / 2 zeta)(cmd - delta), passes a smooth saturation rate_max tanh(./rate_max), so the
/// deflection rate never exceeds its limit; the command is clamped to max_deflection / (1 +
/// overshoot) so the response never passes the stop.  Smooth, so implicit integrators and
/// Jets see no switching.
/// `lim` is PlaneCommandLimit(plane), which an integrator computes once per plane.
template <typename T>
T PlaneAcceleration(
    const PlaneT<T>& plane, double lim, double command_rad, const T& delta, const T& delta_dot) {
  using std::tanh;
  const double cmd = std::clamp(command_rad, -lim, lim);
  const double wn = plane.natural_frequency_radps, zeta = plane.damping_ratio;
  const double rate = plane.max_rate_radps;
  const T rate_wanted = (wn / (2.0 * zeta)) * (cmd - delta);
  const T rate_target = rate * tanh(rate_wanted / rate);
  return 2.0 * zeta * wn * (rate_target - delta_dot);
}

template <typename T>
T PlaneAcceleration(const PlaneT<T>& plane, double command_rad, const T& delta, const T& delta_dot) {
  return PlaneAcceleration<T>(plane, PlaneCommandLimit(plane), command_rad, delta, delta_dot);
}

}  // namespace simauv
