// Flying a schedule through the 6-DOF model: open loop (pilot rpm) and closed loop (the control computer).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/simulator.h"
#include "core/vehicle.h"
#include "optimize/discharge.h"
#include "optimize/schedule.h"

namespace simauv::optimize {

/// Predicted against simulated, over the route's distance.
struct FlightCheck {
  bool ok = false;
  std::string method;             ///< "open-loop pilot: rpm against time" (or the closed-loop flier's)
  std::string message;            ///< why not, or notes
  double distance_m = 0;          ///< the distance compared over
  double predicted_energy_J = 0;  ///< effective (rated capacity used)
  double simulated_energy_J = 0;
  double predicted_electrical_J = 0;  ///< integral of battery power
  double simulated_electrical_J = 0;
  double predicted_duration_s = 0;
  double simulated_duration_s = 0;  ///< to cover the distance
  double energy_error = 0;          ///< simulated / predicted - 1 (effective energy)
  double duration_error = 0;
  double max_pitch_deg = 0;  ///< of the simulated vehicle (open-loop drift)
  double depth_error_m = 0;  ///< largest departure from the schedule's depth
  long integrator_steps = 0;
  double wall_time_s = 0;
};

struct FlightCheckOptions {
  double output_interval_s = 10;  ///< samples for the distance integration
  double time_margin = 1.3;       ///< simulate up to this times the planned duration
  int control_mode = 0;           ///< the vehicle's mixing mode used for trim
  /// Pump ballast to offset each segment's payload (beyond the vehicle file's) in mass and
  /// fore-aft moment, as the pilot of a cable-laying vehicle does; without it a payload
  /// change leaves the open-loop vehicle out of trim for hours.
  bool compensate_payload = true;
  IntegratorOptions integrator;
  /// Called now and then with the fraction of the schedule's time flown (may be empty): the
  /// caller's progress display; the library prints nothing.
  std::function<void(double)> progress;

  bool IsValid(std::string* why) const;
};

/// The open-loop check (optimize/README.md §6): SolveTrim at the first row, then the core's
/// SimulatePilot flying the schedule's rpm against time (each interval at its mean rpm),
/// the plane angles re-trimmed per segment, the segment's hotel load and payload; the ground
/// distance integrated from the simulated surge speed and the schedule's currents.  The
/// energy compared is at the moment the simulated vehicle reaches the schedule's end.
/// Numerical trouble (trim or integrator failure, the end never reached) is reported in the
/// result.  @throws std::invalid_argument for invalid options or a schedule without rows
FlightCheck FlyScheduleOpenLoop(const Vehicle& vehicle, const Environment& env,
    const DischargeModel& battery, const Schedule& schedule, const FlightCheckOptions& options = {});

/// The closed-loop check: each segment of the schedule flown by core's RunMission with the
/// vehicle's own control computer (`gains`) in pilot mode, holding the schedule's speed
/// (one set point per interval, its mean), depth and heading, with the segment's hotel load
/// and payload (ballast offsetting it).  Each segment starts from the closed-loop trim at
/// its first speed.  Flown in still water, the ground distance integrated from the surge
/// speed and the schedule's currents, as in FlyScheduleOpenLoop.
/// @throws std::invalid_argument for invalid options or gains, or a schedule without rows
FlightCheck FlyScheduleWithController(const Vehicle& vehicle, const ControllerGains& gains,
    const Environment& env, const DischargeModel& battery, const Schedule& schedule,
    const FlightCheckOptions& options = {});

}  // namespace simauv::optimize
