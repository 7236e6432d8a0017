// The mission's local plane through GeographicLib::LocalCartesian.
#include "missions/geo_frame.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace simauv {

namespace {
// Fixed-point iterations of ToGeographic: each cuts the error by about (s / R)^2, so three
// reach micrometres even 1000 km out.
constexpr int kInverseIterations = 4;
}  // namespace

struct LocalGeoFrame::Impl {
  GeographicLib::LocalCartesian lc;
};

LocalGeoFrame::LocalGeoFrame(GeoPoint origin) : origin_(origin) {
  if (!std::isfinite(origin.latitude_deg) || !std::isfinite(origin.longitude_deg) ||
      std::abs(origin.latitude_deg) > 90)
    throw std::invalid_argument(
        "geographic origin: latitude must be in [-90, 90] deg, longitude finite (got " +
        std::to_string(origin.latitude_deg) + ", " + std::to_string(origin.longitude_deg) + ")");
  impl_ = std::make_unique<Impl>(
      Impl{GeographicLib::LocalCartesian(origin.latitude_deg, origin.longitude_deg, 0.0)});
}

LocalGeoFrame::~LocalGeoFrame() = default;
LocalGeoFrame::LocalGeoFrame(const LocalGeoFrame& o)
    : origin_(o.origin_), impl_(std::make_unique<Impl>(*o.impl_)) {}
LocalGeoFrame& LocalGeoFrame::operator=(const LocalGeoFrame& o) {
  if (this != &o) {
    origin_ = o.origin_;
    impl_ = std::make_unique<Impl>(*o.impl_);
  }
  return *this;
}

void LocalGeoFrame::ToLocal(const GeoPoint& p, double* north_m, double* east_m) const {
  double x = 0, y = 0, z = 0;
  impl_->lc.Forward(p.latitude_deg, p.longitude_deg, 0.0, x, y, z);
  *north_m = y;
  *east_m = x;
}

GeoPoint LocalGeoFrame::ToGeographic(double north_m, double east_m) const {
  // The surface point below (x, y) lies at the tangent plane's z of that point: start at
  // z = 0 and take z from the forward map of each estimate.
  double z = 0, lat = origin_.latitude_deg, lon = origin_.longitude_deg, h = 0;
  for (int i = 0; i < kInverseIterations; ++i) {
    impl_->lc.Reverse(east_m, north_m, z, lat, lon, h);
    double x = 0, y = 0;
    impl_->lc.Forward(lat, lon, 0.0, x, y, z);
  }
  return {lat, lon};
}

}  // namespace simauv
