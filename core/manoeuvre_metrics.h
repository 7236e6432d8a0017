// Table 2 quantities of the dive-and-climb manoeuvre, from a time history.
#pragma once

#include <string>
#include <vector>

namespace simauv {

/// A time history of the vertical plane: time, depth, pitch, horizontal track position.
struct VerticalTrack {
  std::vector<double> t_s, depth_m, pitch_rad, north_m, east_m;
};

/// The paper's dive-and-climb quantities (Watt et al. 2000, s4.0 and Table 2): level at the
/// upper depth, dive to the lower, hold, climb back.  Rates and trajectory angles are taken
/// between the 6 and 12 m crossings ("the time it takes to go from 6 to 12 m"); rates are
/// signed like the paper's (dive negative, climb positive), angles from the horizontal.
struct DiveClimbMetrics {
  bool valid = false;
  std::string message;                  ///< why not, when invalid
  double dive_rate_mps = 0;             ///< -(12 - 6 m) / (t12 - t6): Table 2 "max dive rate"
  double climb_rate_mps = 0;            ///< (12 - 6 m) / (t6' - t12')
  double dive_trajectory_rad = 0;       ///< -atan(6 m / horizontal distance, 6 -> 12 m)
  double climb_trajectory_rad = 0;
  double max_dive_pitch_rad = 0;        ///< most nose-down pitch from the dive order to the climb order
  double max_climb_pitch_rad = 0;       ///< most nose-up pitch from the climb order on
  double peak_descent_rate_mps = 0;     ///< instantaneous extremes, for reference
  double peak_ascent_rate_mps = 0;
};

/// Analyses the track; dive_order_s and climb_order_s are the times the depth set point
/// changed.  The crossing depths default to the paper's 6 and 12 m.
DiveClimbMetrics AnalyseDiveClimb(const VerticalTrack& track, double dive_order_s, double climb_order_s,
                                  double upper_m = 6.0, double lower_m = 12.0);

}  // namespace simauv
