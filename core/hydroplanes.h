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

/// Force and moment of one plane at deflection delta (rad) for through-water body velocity nu.
/// docs/equations.md, "Hydroplanes".
template <typename T>
Vec6T<T> PlaneWrench(const PlaneT<T>& plane, const T& delta, const Vec6T<T>& nu, double rho) {
  using std::atan2;
  using std::tanh;
  const Vec3T<T> r = plane.position_m.template cast<T>();
  const Vec3T<T> n = PlaneNormal(plane.dihedral_rad).template cast<T>();
  const Vec3T<T> v_plane = nu.template head<3>() + nu.template tail<3>().cross(r);
  const T va = v_plane(0);       // axial speed of the plane through the water
  const T vn = -v_plane.dot(n);  // water's velocity along +n relative to the plane
  const T q = 0.5 * rho * (va * va + vn * vn) * plane.area_m2;
  const T alpha = plane.effectiveness * (delta + plane.offset_rad) + atan2(vn, va);
  const T cl = plane.lift_slope_per_rad * plane.stall_rad * tanh(alpha / plane.stall_rad);
  // Induced drag with the hull as a reflection plane (effective aspect ratio 2 AR, the same
  // assumption as the lift slope) and an Oswald factor of 0.9.
  const T cd = plane.cd0 + cl * cl / (M_PI * 0.9 * 2.0 * plane.aspect_ratio);
  Vec3T<T> f = q * cl * n;
  f(0) -= q * cd;
  Vec6T<T> out;
  out.template head<3>() = f;
  out.template tail<3>() = r.cross(f);
  return out;
}

/// Overshoot of a second-order step response with damping ratio zeta (0 when zeta >= 1).
inline double SecondOrderOvershoot(double zeta) {
  return zeta >= 1.0 ? 0.0 : std::exp(-zeta * M_PI / std::sqrt(1.0 - zeta * zeta));
}

/// Second derivative of a plane's deflection.  For small signals this is exactly
/// delta'' = wn^2 (cmd - delta) - 2 zeta wn delta'; the rate the response asks for,
/// (wn / 2 zeta)(cmd - delta), passes a smooth saturation rate_max tanh(./rate_max), so the
/// deflection rate never exceeds its limit; the command is clamped to max_deflection / (1 +
/// overshoot) so the response never passes the stop.  Smooth, so implicit integrators and
/// Jets see no switching.
template <typename T>
T PlaneAcceleration(const PlaneT<T>& plane, double command_rad, const T& delta, const T& delta_dot) {
  using std::tanh;
  const double lim = plane.max_deflection_rad / (1.0 + SecondOrderOvershoot(plane.damping_ratio));
  const double cmd = std::clamp(command_rad, -lim, lim);
  const double wn = plane.natural_frequency_radps, zeta = plane.damping_ratio;
  const double rate = plane.max_rate_radps;
  const T rate_wanted = (wn / (2.0 * zeta)) * (cmd - delta);
  const T rate_target = rate * tanh(rate_wanted / rate);
  return 2.0 * zeta * wn * (rate_target - delta_dot);
}

}  // namespace simauv
