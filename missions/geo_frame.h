// The local north/east plane of a mission about a geographic origin (WGS84, GeographicLib).
#pragma once

#include <memory>

namespace simauv {

/// A geographic position on the WGS84 ellipsoid, degrees.
struct GeoPoint {
  double latitude_deg = 0;
  double longitude_deg = 0;
};

/// The tangent plane at an origin on the WGS84 ellipsoid (GeographicLib::LocalCartesian,
/// height 0): the mission's flat NED plane, north = ENU y, east = ENU x.  Points are taken
/// on the ellipsoid surface (depth does not enter); the plane departs from the geodesic
/// distance by about s^3 / (6 R^2): 4 mm at 10 km, 22 m at 175 km.  Copyable; cheap.
class LocalGeoFrame {
 public:
  /// @throws std::invalid_argument if the latitude is outside [-90, 90] or either is not finite
  explicit LocalGeoFrame(GeoPoint origin);
  ~LocalGeoFrame();
  LocalGeoFrame(const LocalGeoFrame&);
  LocalGeoFrame& operator=(const LocalGeoFrame&);

  /// North and east (m) in the plane of the point `p`.
  void ToLocal(const GeoPoint& p, double* north_m, double* east_m) const;
  /// The point of the ellipsoid whose tangent-plane north and east are the given ones (the
  /// inverse of ToLocal, to 1e-6 m).
  GeoPoint ToGeographic(double north_m, double east_m) const;
  const GeoPoint& origin() const { return origin_; }

 private:
  struct Impl;
  GeoPoint origin_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace simauv
