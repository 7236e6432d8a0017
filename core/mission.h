// A mission flown closed loop: navigation (pilot, heading, waypoint), the control computer at
// its discrete rate, ballast and payload changes, stop conditions.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/faults.h"
#include "core/guidance.h"
#include "core/navigation.h"
#include "core/simulator.h"

namespace simauv {

enum class NavigationMode { kPilot, kHeading, kWaypoint };

/// `pilot`, `heading`, `waypoint`: the mode's name in mission files and outputs.
const char* NavigationModeName(NavigationMode mode);

/// A set-point change at a time (pilot and heading modes): holds until the next one.
struct TimedSetPoints {
  double t_s = 0;
  SetPoints set_points;
};

/// Tank set points from a time on (kg of water in each tank; < 0 keeps the present one).
struct BallastCommand {
  double t_s = 0;
  double fore_kg = -1, aft_kg = -1;
};

/// A payload paid out along the ground track (Theseus's fibre-optic cable): its net
/// in-water mass falls by rate_kg_per_m per metre over ground, from the start until
/// `until_m` of track or until it is gone.  With `compensate`, the tanks take on the same
/// water mass, split fore and aft so the centre of gravity does not move.
struct PayloadPayout {
  double initial_kg = 0;
  double rate_kg_per_m = 0;
  double until_m = 0;
  bool compensate = true;
};

struct StopConditions {
  double max_time_s = 3600;
  bool at_last_waypoint = true;
  double soc_reserve = 0.0;  ///< stop when the state of charge falls to this
  double max_depth_m = 1e9;  ///< stop (as a failure) below this depth
};

struct MissionSpec {
  std::string name;
  double start_north_m = 0, start_east_m = 0, start_depth_m = 0, start_heading_rad = 0;
  double start_stw_mps = 0;  ///< through the water, trimmed at the start
  Environment environment;
  NavigationMode mode = NavigationMode::kPilot;
  std::vector<TimedSetPoints> schedule;  ///< pilot and heading modes (first at t = 0)
  std::vector<Waypoint> waypoints;       ///< waypoint mode
  GuidanceOptions guidance;
  std::vector<BallastCommand> ballast;
  PayloadPayout payload;
  double output_interval_s = 1.0;
  StopConditions stop;
  std::vector<Fault> faults;  ///< scheduled faults (core/faults.h), any order
  /// What the control computer and guidance see: the truth (default) or the instruments and
  /// the navigation filter (core/navigation.h).
  NavigationSolutionSpec navigation_solution;

  bool IsValid(std::string* why) const;
};

/// One output row.
struct MissionSample {
  double t_s = 0;
  StateVector<double> x;
  ActuatorCommand command;
  SetPoints set_points;  ///< shaped, as the loops track them
  Eigen::Vector4d virtual_command = Eigen::Vector4d::Zero();
  double payload_kg = 0;
  double cross_track_m = 0;
  int leg = -1;
  double distance_ground_m = 0, distance_water_m = 0;
  /// The navigation solution's north and east (m): the filter's estimate, or the truth.
  double nav_north_m = 0, nav_east_m = 0;
  DynamicsOutputs<double> out;
};

struct MissionResult {
  bool ok = true;  ///< false: the integrator failed (message says why)
  std::string message;
  std::string
      stop_reason;  ///< "time", "last waypoint", "battery reserve", "max depth", "integrator failure"
  std::vector<MissionSample> samples;
  IntegratorStats stats;
  double wall_time_s = 0;
  long controller_ticks = 0;
  /// Per plane, the largest |rate| (rad/s) and |deflection| (rad) at any controller tick
  /// (not only at the output samples).
  std::vector<double> max_plane_rate_radps, max_plane_angle_rad;
  /// Faults that fired and the emergency reaction, in time order (core/faults.h).
  std::vector<FaultEvent> fault_events;
  /// Time and episodes at each limit, counted at every controller tick: each plane
  /// commanded to its stop, the motor at its torque limit, each tank empty or full with its
  /// set point at or past that end.
  std::vector<SaturationCount> saturations;
  NavigationSource navigation_source = NavigationSource::kTruth;  ///< the spec's, as flown
  long navigation_fixes = 0;  ///< position fixes blended by the filter (`estimated` only)
  /// The first fix's time (-1: none) and the horizontal navigation error just before and
  /// after it (core/navigation.h Navigator).
  double first_fix_t_s = -1, first_fix_error_before_m = 0, first_fix_error_after_m = 0;
};

/// Called at every controller tick (t = 0 first) with the true state the instruments read
/// and the water at t: what core/navigation_replay.h records to replay the navigation.
using TickObserver =
    std::function<void(double t_s, const StateVector<double>& x, const Environment& env)>;

/// Flies the mission.  `progress` (may be empty) is called now and then with the fraction
/// done; `on_tick` (may be empty) at every controller tick.  Invalid specs throw
/// std::invalid_argument; numerical failure is in the result.
MissionResult RunMission(const Vehicle& vehicle, const ControllerGains& gains, const MissionSpec& spec,
    const IntegratorOptions& options = {}, const std::function<void(double)>& progress = {},
    const TickObserver& on_tick = {});

}  // namespace simauv
