// A case confirmed by the full closed-loop mission simulation, shortened and scaled.
#pragma once

#include <string>

#include "core/controller.h"
#include "core/simulator.h"
#include "core/vehicle.h"
#include "endurance/cruise.h"
#include "endurance/study.h"

namespace simauv::endurance {

/// The full simulation's figures (endurance/README.md §3), SI units.
struct FullSimulationFigures {
  bool ok = false;                              ///< the mission flew and the window was measured
  std::string message;                          ///< why not
  std::string stop_reason;                      ///< RunMission's
  double window_start_s = 0, window_end_s = 0;  ///< the measurement window
  double window_m = 0;                          ///< ground distance in the window
  double window_energy_J = 0;                   ///< energy drawn in the window
  double energy_per_m_J = 0;                    ///< dE / ds
  double power_W = 0;                           ///< dE / dt
  double sog_mps = 0;                           ///< ds / dt
  double mean_rpm = 0, mean_pitch_rad = 0;      ///< over the window's samples
  double range_m = 0;                           ///< E_u / e_full
  double endurance_s = 0;                       ///< E_u / P_full
  double simulated_s = 0;                       ///< mission time flown
  IntegratorStats stats;
  double wall_time_s = 0;  ///< RunMission's (not written to files: not reproducible)
};

/// Flies the case by core/mission.h RunMission: pilot mode, heading north at `depth_m`, a
/// speed-over-ground set point V + c under `gains`, the current (c, 0, 0) in N, the payload
/// and tank fills of `ballast` from the start, trimmed at V; `options.settle_s` of settling,
/// then `options.length_m` over ground measured.  `vehicle` is the case's vehicle (its
/// battery and hotel load).  Numerical failure is in the result; never throws for a valid
/// case.
/// @throws std::invalid_argument if `options` is invalid
FullSimulationFigures ConfirmByMission(const Vehicle& vehicle, const ControllerGains& gains,
    const Environment& env, const CaseBallast& ballast, double stw_mps, double current_mps,
    double depth_m, double usable_J, const ConfirmOptions& options,
    const IntegratorOptions& integrator = {});

}  // namespace simauv::endurance
