// What a run comes to: distances, energy, extremes, manoeuvre metrics, integrator counts.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/manoeuvre_metrics.h"
#include "core/mission.h"
#include "core/simulator.h"
#include "core/vehicle.h"

namespace simauv {

/// The largest value of a per-plane quantity and the plane it was on ("" when none).
struct PlaneExtreme {
  double value = 0;
  std::string plane;
};

/// A time the hull broke the sea surface (part of its profile out of the water,
/// core/free_surface.h), seen in the output samples.
struct SurfacingEvent {
  double start_s = 0;        ///< first sample with the hull breaking the surface
  double duration_s = 0;     ///< until the first sample wholly under water again, or the run's end
  bool ended = true;         ///< false: still at the surface when the run ended
  double min_immersion = 1;  ///< smallest submerged fraction of the hull's volume meanwhile
};

/// Extremes over a run.  Depth, attitude and cross-track over the output samples; the
/// planes' |rate| (rad/s) and |angle| (rad) over every controller tick in a mission, over the
/// output samples in open loop.
struct RunExtremes {
  double max_depth_m = 0;
  double min_depth_m = 0;
  double min_pitch_rad = 0, max_pitch_rad = 0;
  double max_abs_pitch_rad = 0;
  double max_abs_roll_rad = 0;
  double max_abs_cross_track_m = 0;
  PlaneExtreme max_plane_rate_radps;
  PlaneExtreme max_plane_angle_rad;
  std::vector<SurfacingEvent> surfacings;  ///< in time order; empty: never at the surface
};

/// The end of a run: where, with how much energy and ballast.
struct RunFinalState {
  double north_m = 0, east_m = 0, depth_m = 0;
  double energy_J = 0;  ///< drawn from the battery since the start
  double soc = 1;       ///< state of charge (core/battery.h)
  double payload_kg = 0;
  double fore_kg = 0, aft_kg = 0;  ///< water in the trim tanks
};

/// The navigation solution at the end of a mission (core/navigation.h): what the vehicle
/// believed against where it was, and whether it came back to its recovery point.
struct NavigationOutcome {
  NavigationSource source = NavigationSource::kTruth;
  double final_error_north_m = 0, final_error_east_m = 0;  ///< estimated minus true
  double final_error_m = 0;                                ///< horizontal length of the above
  double max_error_m = 0;                                  ///< over the output samples
  long fixes = 0;                                          ///< position fixes blended
  /// The first fix (has_first_fix): its time and the error just before it (dead reckoning
  /// alone) and just after it.
  bool has_first_fix = false;
  double first_fix_t_s = 0, first_fix_error_before_m = 0, first_fix_error_after_m = 0;
  /// final_error_m per metre over ground (the paper's "0.5 % of distance traveled").
  double final_error_fraction = 0;
  bool has_recovery = false;   ///< the mission names a recovery point
  double recovery_miss_m = 0;  ///< true end position to the recovery point, horizontal
  double capture_radius_m = 0;
  bool captured = false;  ///< recovery_miss_m <= capture_radius_m
};

/// The summary of a closed-loop mission or an open-loop pilot run (Ceres' Solver::Summary
/// in spirit): every figure `simauv simulate` prints and stores, SI units and radians.
struct RunSummary {
  bool ok = true;  ///< false: trim or integrator failure, or below the maximum depth
  std::string message;
  std::string stop_reason;   ///< missions: "time", "last waypoint", ... (core/mission.h)
  bool has_samples = false;  ///< false when the run never started (trim failure)
  double duration_s = 0;
  double distance_over_ground_m = 0, distance_through_water_m = 0;
  RunFinalState final_state;
  int waypoints_reached = -1;  ///< waypoint missions; -1 otherwise
  RunExtremes extremes;
  std::optional<DiveClimbAnalysis> dive_climb;  ///< Table 2, when the mission asks
  std::optional<SteadyMeans> steady;            ///< Table 1, when the mission asks
  IntegratorStats integrator;
  long controller_ticks = 0;                 ///< missions only
  std::vector<FaultEvent> fault_events;      ///< missions: faults fired, the emergency reaction
  std::vector<SaturationCount> saturations;  ///< missions: time and episodes at each limit
  /// Missions flown on the `estimated` solution or naming a recovery point.
  std::optional<NavigationOutcome> navigation;
  double wall_time_s = 0;  ///< of the integration
  /// Simulated seconds per wall-clock second (0 when the wall time is 0).
  double RealTimeFactor() const { return wall_time_s > 0 ? duration_s / wall_time_s : 0; }
};

/// Extremes of a mission's output samples and of the per-tick plane maxima in `result`.
RunExtremes MissionExtremes(const Vehicle& vehicle, const MissionResult& result);

/// Extremes of open-loop samples (planes over the samples too).
RunExtremes PilotExtremes(const Vehicle& vehicle, const std::vector<Sample>& samples);

/// Summarises a flown mission: the final state, the extremes, and the manoeuvre metrics
/// `requests` asks for.
RunSummary SummarizeMission(const Vehicle& vehicle, const MissionSpec& spec, const MissionResult& result,
    const ManoeuvreRequests& requests);

/// The navigation outcome of a mission's samples, or nullopt when it flies on the truth
/// and names no recovery point.
std::optional<NavigationOutcome> MissionNavigation(const MissionSpec& spec, const MissionResult& result);

/// Summarises an open-loop run; distances by the trapezoid rule over the output samples.
RunSummary SummarizePilot(const Vehicle& vehicle, const SimulationResult& result);

}  // namespace simauv
