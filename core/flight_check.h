// One closed-loop flier of a flight plan: legs flown by the control computer through
// RunMission in still water, the ground distance from the speed through the water and the
// plan's current; optionally a measured window after a settling time.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/simulator.h"
#include "core/state.h"
#include "core/vehicle.h"

namespace simauv {

/// The current along and across the track (m/s, along > 0 following) at `distance_m` over
/// ground from the plan's start.
using TrackCurrent = std::function<void(double distance_m, double* along_mps, double* cross_mps)>;

/// A speed and depth held from a time on (s from the leg's start).
struct FlightStep {
  double t_s = 0;
  double stw_mps = 0;  ///< through the water (used when sog_mps is 0)
  double depth_m = 0;
  /// > 0: the step is a speed over ground instead, flown in still water at the through-water
  /// V = sqrt((sog - c_along)^2 + c_cross^2) that makes it with the leg's current.
  double sog_mps = 0;
};

/// One leg of a plan, flown from the trim at `start_stw_mps` (core/mission.h: a fresh
/// RunMission in pilot mode) for `duration_s`, holding the steps' speeds, depth and
/// `heading_rad`, with the leg's hotel load, payload and tank fills.
struct FlightLeg {
  double duration_s = 0;
  double start_stw_mps = 1.0;
  std::vector<FlightStep> steps;  ///< the first at t = 0
  double heading_rad = 0;
  double hotel_W = -1;  ///< < 0: the vehicle's
  double payload_kg = 0;
  double fore_fill_kg = -1, aft_fill_kg = -1;  ///< tank set points; < 0: the vehicle's initial fill
  double planned_depth_m = 0;                  ///< what the depth error is measured against
  double current_along_mps = 0,
         current_cross_mps = 0;  ///< uniform over the leg (unless FlightPlan::current)
};

/// A solver-neutral plan: what the optimiser's schedule and an endurance case both become.
struct FlightPlan {
  std::string name = "flight plan";
  std::vector<FlightLeg> legs;
  double output_interval_s = 10;
  TrackCurrent current;            ///< when set, replaces the legs' uniform currents
  double battery_capacity_J = -1;  ///< > 0: the vehicle's battery for this flight
  /// The measured window (FlightWindow): from the first sample at or after settle_s to the
  /// first that has covered window_m over ground; none when window_m <= 0.
  double settle_s = 0;
  double window_m = 0;

  bool IsValid(std::string* why) const;
};

/// One output sample of the flight, legs joined (time and energy run on across legs).
struct FlightSample {
  double t_s = 0;
  double ground_m = 0;      ///< over ground from the start (trapezoidal in w = c + sqrt(u^2 - c_perp^2))
  double stw_mps = 0;       ///< horizontal speed through the water (the log's; not the surge u)
  double power_W = 0;       ///< battery power
  double electrical_J = 0;  ///< battery energy drawn since the start
  double rpm = 0;
  double pitch_rad = 0;
  double depth_m = 0;
  double planned_depth_m = 0;
};

/// The sample of state `x` at `t_s` (ground_m left 0: IntegrateGroundDistance fills it).
FlightSample SampleOf(double t_s, const StateVector<double>& x, double power_W, double planned_depth_m,
    double energy_offset_J = 0);

/// Fills ground_m of samples[from..] on from samples[from - 1] (from >= 1), trapezoidal in
/// w = c + sqrt(u^2 - c_perp^2) (u at least |c_perp|: crabbing), the current taken where
/// each interval starts.
void IntegrateGroundDistance(
    const TrackCurrent& current, std::size_t from, std::vector<FlightSample>* samples);

/// The measured window of a flight.
struct FlightWindow {
  bool ok = false;
  std::string message;              ///< why not
  std::size_t first = 0, last = 0;  ///< sample indices
  double start_s = 0, end_s = 0, distance_m = 0, energy_J = 0;
  double mean_rpm = 0, mean_pitch_rad = 0;  ///< over the window's samples
};

struct Flight {
  bool ok = false;          ///< every leg flew
  std::string message;      ///< why not (RunMission's message when a leg failed)
  int failed_leg = -1;      ///< the leg whose RunMission failed
  std::string stop_reason;  ///< the last leg's RunMission
  std::vector<FlightSample> samples;
  IntegratorStats stats;   ///< summed over legs (last_step_s: the last leg's)
  double wall_time_s = 0;  ///< RunMission's, summed
  FlightWindow window;     ///< when the plan asks for one
};

/// Flies `plan` (core/flight_check.cc).  Still water: in a uniform current the motion
/// through the water is the current's carrying the vehicle along (core/dynamics.h), so the
/// legs are flown in still water and the current added to the ground distance; a speed
/// over ground w is flown as the through-water speed that gives w in the leg's current.
/// Numerical failure is in the result.  `progress` (may be empty) is called now and then with
/// the fraction of the plan's leg time flown.
/// @throws std::invalid_argument for an invalid plan or gains
Flight FlyPlan(const Vehicle& vehicle, const ControllerGains& gains, const Environment& env,
    const FlightPlan& plan, const IntegratorOptions& integrator = {},
    const std::function<void(double)>& progress = {});

}  // namespace simauv
