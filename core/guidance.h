// Waypoint guidance: straight legs between waypoints, followed on cross-track error by
// integral line-of-sight (Borhaug, Pavlov & Pettersen 2008), with an acceptance radius.
#pragma once

#include <vector>

namespace simauv {

/// A waypoint in the local NED plane (m) with the depth and speed over ground of the leg
/// that ends at it.
struct Waypoint {
  double north_m = 0, east_m = 0;
  double depth_m = 0;
  double sog_mps = 0;
};

struct GuidanceOptions {
  double acceptance_radius_m = 50;
  double lookahead_m = 40;      ///< LOS lookahead distance Delta (a few vehicle lengths)
  double integral_gain = 0.02;  ///< ILOS sigma; 0 gives plain LOS
};

/// Where the vehicle is on its route, and the heading it should steer.
struct GuidanceOutput {
  int leg = 0;               ///< index of the waypoint being approached
  bool finished = false;     ///< the last waypoint has been reached
  double heading_rad = 0;    ///< desired heading
  double cross_track_m = 0;  ///< signed distance from the leg's line, + to starboard
  double along_track_m = 0;  ///< distance along the leg from its start
  double leg_length_m = 0;
  double depth_m = 0, sog_mps = 0;
};

/// The route: legs from the start point (leg 0) and then between consecutive waypoints.
class WaypointGuidance {
 public:
  WaypointGuidance(double start_north_m, double start_east_m, std::vector<Waypoint> waypoints,
      GuidanceOptions options);
  /// Advances to the next leg when the vehicle is inside the acceptance radius or past the
  /// leg's end; integrates the ILOS state over dt_s; returns the steering demand.
  GuidanceOutput Update(double north_m, double east_m, double dt_s);
  const std::vector<Waypoint>& waypoints() const { return wp_; }

 private:
  double start_n_, start_e_;
  std::vector<Waypoint> wp_;
  GuidanceOptions opt_;
  int leg_ = 0;
  double y_int_ = 0;
  bool finished_ = false;
};

}  // namespace simauv
