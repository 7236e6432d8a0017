// Integral line-of-sight waypoint guidance.
#include "core/guidance.h"

#include <cmath>
#include <stdexcept>

namespace simauv {

WaypointGuidance::WaypointGuidance(
    double start_north_m, double start_east_m, std::vector<Waypoint> waypoints, GuidanceOptions options)
    : start_n_(start_north_m), start_e_(start_east_m), wp_(std::move(waypoints)), opt_(options) {
  if (wp_.empty()) throw std::invalid_argument("waypoint guidance needs at least one waypoint");
  if (!(opt_.acceptance_radius_m > 0) || !(opt_.lookahead_m > 0) || !(opt_.integral_gain >= 0))
    throw std::invalid_argument(
        "guidance: acceptance radius and lookahead must be positive, integral gain >= 0");
}

GuidanceOutput WaypointGuidance::Update(double n, double e, double dt) {
  GuidanceOutput out;
  for (;;) {
    const double n0 = leg_ == 0 ? start_n_ : wp_[leg_ - 1].north_m;
    const double e0 = leg_ == 0 ? start_e_ : wp_[leg_ - 1].east_m;
    const Waypoint& w = wp_[leg_];
    const double dn = w.north_m - n0, de = w.east_m - e0;
    const double len = std::hypot(dn, de);
    const double path = std::atan2(de, dn);
    // Along- and cross-track position in the leg's frame (x along the leg, y to starboard).
    const double rn = n - n0, re = e - e0;
    const double along = std::cos(path) * rn + std::sin(path) * re;
    const double cross = -std::sin(path) * rn + std::cos(path) * re;
    const bool arrived =
        std::hypot(w.north_m - n, w.east_m - e) < opt_.acceptance_radius_m || along >= len;
    if (arrived && !finished_) {
      if (leg_ + 1 < static_cast<int>(wp_.size())) {
        ++leg_;
        y_int_ = 0;
        continue;
      }
      finished_ = true;
    }
    // ILOS: psi_d = path - atan((y + sigma y_int) / Delta), y_int' = Delta y / (Delta^2 + (y + sigma y_int)^2).
    const double delta = opt_.lookahead_m;
    const double y_eff = cross + opt_.integral_gain * y_int_;
    y_int_ += dt * delta * cross / (delta * delta + y_eff * y_eff);
    out.leg = leg_;
    out.finished = finished_;
    out.heading_rad = path - std::atan(y_eff / delta);
    out.cross_track_m = cross;
    out.along_track_m = along;
    out.leg_length_m = len;
    out.depth_m = w.depth_m;
    out.sog_mps = w.sog_mps;
    return out;
  }
}

}  // namespace simauv
