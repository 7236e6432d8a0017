// The manoeuvre metrics a mission asks for: Table 2 (dive and climb) and Table 1 (level
// flight means over a window), from a time history.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/mission.h"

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
  std::string message;             ///< why not, when invalid
  double dive_rate_mps = 0;        ///< -(12 - 6 m) / (t12 - t6): Table 2 "max dive rate"
  double climb_rate_mps = 0;       ///< (12 - 6 m) / (t6' - t12')
  double dive_trajectory_rad = 0;  ///< -atan(6 m / horizontal distance, 6 -> 12 m)
  double climb_trajectory_rad = 0;
  double max_dive_pitch_rad = 0;     ///< most nose-down pitch from the dive order to the climb order
  double max_climb_pitch_rad = 0;    ///< most nose-up pitch from the climb order on
  double peak_descent_rate_mps = 0;  ///< instantaneous extremes, for reference
  double peak_ascent_rate_mps = 0;
};

/// The dive-and-climb analysis of Table 2: the times the depth set point was ordered down
/// and back up, and the crossing depths.  In pilot and heading modes the reader defaults the
/// times to the schedule's first deeper and next shallower entries; in waypoint mode, absent
/// times are taken from the run (the leg changes are known only then).
struct DiveClimbRequest {
  std::optional<double> dive_order_s;
  std::optional<double> climb_order_s;
  double upper_m = 6.0;
  double lower_m = 12.0;
};

/// Averages over a window of steady flight (Table 1: speed, rpm and pitch achieved).
struct SteadyRequest {
  double from_s = 0;
  double to_s = std::numeric_limits<double>::infinity();
};

/// What a mission asks to be analysed beside the run itself.
struct ManoeuvreRequests {
  std::optional<DiveClimbRequest> dive_climb;
  std::optional<SteadyRequest> steady;
};

/// The dive-and-climb analysis of a run: the metrics and the orders they were taken from.
struct DiveClimbAnalysis {
  DiveClimbMetrics metrics;
  double dive_order_s = -1, climb_order_s = -1;  ///< -1: not found
  bool orders_from_run = false;  ///< taken from the run's depth set point, not the mission
  double upper_m = 6.0, lower_m = 12.0;
};

/// Table 1 means over a window of level flight, each output sample weighted alike.
struct SteadyMeans {
  double from_s = 0, to_s = 0;
  int samples = 0;                  ///< in the window; the means are 0 when there are none
  double sog_mps = 0, stw_mps = 0;  ///< horizontal speed over ground; speed through the water
  double rpm = 0;
  double pitch_rad = 0;
  double electrical_power_W = 0;
};

/// Analyses the track; dive_order_s and climb_order_s are the times the depth set point
/// changed.  The crossing depths default to the paper's 6 and 12 m.
DiveClimbMetrics AnalyseDiveClimb(const VerticalTrack& track, double dive_order_s, double climb_order_s,
    double upper_m = 6.0, double lower_m = 12.0);

/// The first times the (shaped) depth set point starts down and, after that, up: the dive
/// and climb orders of a waypoint mission.  -1 where there is none.
void DiveClimbOrdersFromRun(
    const std::vector<MissionSample>& samples, double* dive_order_s, double* climb_order_s);

/// The Table 2 analysis of a mission run: the request's orders, or those of the run where the
/// request has none; invalid (with a message) when the set point never went down and up.
DiveClimbAnalysis AnalyseDiveClimb(
    const std::vector<MissionSample>& samples, const DiveClimbRequest& request);

/// The Table 1 means over [from_s, to_s] of a mission run in `env` (its current gives the
/// speed over ground).
SteadyMeans AnalyseSteady(
    const std::vector<MissionSample>& samples, const Environment& env, const SteadyRequest& request);

}  // namespace simauv
