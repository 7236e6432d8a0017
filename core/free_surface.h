// The sea surface z_N = 0: how much of the hull, the screw and each plane is under water.
//
// The hull is the solid of revolution of the crossflow stations (hull.station_x_m,
// hull.station_diameter_m; Theseus: the profile of geometry.yaml).  Its section at body x is
// a disc of radius a(x) in the body y-z plane.  The surface cuts that disc along a chord; with
// down_B = (d0, d1, d2) the NED down axis in B, the depth of the disc's centre is
// z(x) = depth + d0 x and depth grows across the disc at the rate s = sqrt(d1^2 + d2^2) along
// e = (0, d1, d2) / s.  With h = z / (s a) (clamped to [-1, 1]) the submerged segment has
//   area   A = a^2 (acos(-h) + h sqrt(1 - h^2)),
//   moment int (p . e) dA = (2/3) a^3 (1 - h^2)^(3/2)   (about the disc's centre, along e).
// Cavalieri: the submerged volume is int A dx (exact for the solid of revolution, any
// attitude); its centroid is (int x A dx, e int moment dx) / V.  The integrals use the
// trapezoid weights of the crossflow integral (core/hull_forces.h).
//
// Deep (every station's h >= 1) the result is exactly "whole": fraction 1 and no shift, so
// the hydrostatics there are bit-identical to the model without a surface.
#pragma once

#include <cmath>
#include <cstddef>

#include "core/state.h"
#include "core/vehicle.h"

namespace simauv {

/// Submerged area and first moment of a disc of radius a whose centre is `depth` below the
/// surface, depth growing at rate s per metre across the disc (see the file comment).
/// `whole` is true when the disc is entirely under water (then area = pi a^2, moment = 0).
template <typename T>
struct DiscSubmergence {
  T area_m2{0.0};
  T moment_m3{0.0};
  bool whole = false;
};

template <typename T>
DiscSubmergence<T> SubmergedDisc(const T& depth_m, const T& radius_m, const T& s) {
  using std::acos;
  using std::sqrt;
  DiscSubmergence<T> out;
  if (radius_m <= 0.0) {
    out.whole = depth_m >= 0.0;
    return out;
  }
  const T h = depth_m / (s * radius_m);
  if (h >= 1.0) {
    out.area_m2 = M_PI * radius_m * radius_m;
    out.whole = true;
    return out;
  }
  if (h <= -1.0) return out;
  const T c = sqrt(1.0 - h * h);
  out.area_m2 = radius_m * radius_m * (acos(-h) + h * c);
  out.moment_m3 = (2.0 / 3.0) * radius_m * radius_m * radius_m * c * c * c;
  return out;
}

/// Rate at which depth grows across a body y-z disc: |projection of down_B on y-z|.  A floor
/// of 1e-9 keeps it finite (and its derivative) when the body axis is exactly vertical.
template <typename T>
T CrossSectionDepthRate(const Vec3T<T>& down_B) {
  using std::sqrt;
  return sqrt(down_B(1) * down_B(1) + down_B(2) * down_B(2) + 1e-18);
}

/// The submerged part of the hull relative to the whole profile.
template <typename T>
struct HullSubmergence {
  bool whole = true;       ///< every station under water: fraction 1, shift 0 exactly
  T volume_fraction{1.0};  ///< V_submerged / V_profile
  Vec3T<T> centroid_shift_m = Vec3T<T>::Zero();  ///< centroid of the submerged part - of the whole, B
};

/// Submergence of the hull at `depth_m` (of the body origin) and attitude `down_B`.
/// A hull without stations is always whole.
template <typename T>
HullSubmergence<T> SubmergedHull(const HullT<T>& hull, const T& depth_m, const Vec3T<T>& down_B) {
  HullSubmergence<T> out;
  const std::size_t n = hull.station_x_m.size();
  if (n < 2 || hull.station_diameter_m.size() != n) return out;
  // Fast test: every station's disc entirely under water.
  const T s = CrossSectionDepthRate<T>(down_B);
  bool whole = true;
  for (std::size_t k = 0; k < n && whole; ++k) {
    const T z = depth_m + down_B(0) * hull.station_x_m[k];
    whole = z >= s * (0.5 * hull.station_diameter_m[k]);
  }
  if (whole) return out;
  out.whole = false;
  T v_full(0.0), mx_full(0.0), v_sub(0.0), mx_sub(0.0), m_lat(0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = hull.station_x_m[k];
    double w;  // trapezoid weight, as CrossflowDragWrench
    if (k == 0) {
      w = 0.5 * std::abs(hull.station_x_m[1] - x);
    } else if (k + 1 == n) {
      w = 0.5 * std::abs(x - hull.station_x_m[k - 1]);
    } else {
      w = 0.5 * std::abs(hull.station_x_m[k + 1] - hull.station_x_m[k - 1]);
    }
    const double a = 0.5 * hull.station_diameter_m[k];
    const double full = M_PI * a * a * w;
    v_full += full;
    mx_full += full * x;
    const DiscSubmergence<T> d = SubmergedDisc<T>(depth_m + down_B(0) * x, T(a), s);
    v_sub += w * d.area_m2;
    mx_sub += (w * x) * d.area_m2;
    m_lat += w * d.moment_m3;
  }
  if (!(v_full > 0.0)) return HullSubmergence<T>{};
  out.volume_fraction = v_sub / v_full;
  // Out of the water altogether (or nearly): no buoyancy, and no centre to speak of.
  if (v_sub <= 1e-12 * v_full) {
    out.volume_fraction = T(0.0);
    return out;
  }
  const Vec3T<T> e(T(0.0), down_B(1) / s, down_B(2) / s);
  out.centroid_shift_m = (m_lat / v_sub) * e;
  out.centroid_shift_m(0) += mx_sub / v_sub - mx_full / v_full;
  return out;
}

/// Fraction of the propeller disc (diameter D at `position_m`, in the body y-z plane) under
/// water: the disc's segment area / its area.  Exactly 1 when the disc is under water.
template <typename T>
T PropellerImmersion(const PropulsionT<T>& p, const T& depth_m, const Vec3T<T>& down_B) {
  const Vec3T<T> r = p.position_m.template cast<T>();
  const T z = depth_m + down_B.dot(r);
  const T a = 0.5 * p.diameter_m;
  const DiscSubmergence<T> d = SubmergedDisc<T>(z, a, CrossSectionDepthRate<T>(down_B));
  if (d.whole) return T(1.0);
  return d.area_m2 / (M_PI * a * a);
}

/// Fraction of a plane's force that acts (assumption: a cubic smooth step 3t^2 - 2t^3 in
/// the depth of its centre of pressure over +-half its span, so the force fades as it leaves
/// the water without a kick to the integrator).  Exactly 1 deeper than half a span.
template <typename T>
double PlaneHalfSpan(const PlaneT<T>& plane) {
  return 0.5 * std::sqrt(plane.area_m2 * plane.aspect_ratio);
}

template <typename T>
T PlaneImmersion(const PlaneT<T>& plane, const T& depth_m, const Vec3T<T>& down_B) {
  const double half_span = PlaneHalfSpan(plane);
  const T z = depth_m + down_B.dot(plane.position_m.template cast<T>());
  if (z >= half_span) return T(1.0);
  if (z <= -half_span) return T(0.0);
  const T t = (z + half_span) / (2.0 * half_span);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace simauv
