// A `simauv simulate` run from its inputs: a mission file flown closed loop, or an
// open-loop pilot run; each read, flown and summarised by one call.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "core/controller.h"
#include "core/mission.h"
#include "core/mission_summary.h"
#include "core/pilot_run.h"
#include "core/vehicle.h"
#include "missions/geo_frame.h"
#include "missions/mission_reader.h"

namespace simauv {

/// The control loops linearised at a mission's start (design/closed_loop.h) before it is flown:
/// an unstable or lightly damped loop, or a margin below its floor, is a warning, not a refusal.
struct LoopCheck {
  bool run = false;  ///< false: not asked for (--no-loop-check) or the mission has no loops to check
  double stw_mps = 0, depth_m = 0;
  std::vector<std::string> warnings, notes;
  std::string failure;  ///< the linearisation itself failed (no trim): said, not fatal
  double wall_time_s = 0;
};

/// Linearises the mission's vehicle with its control computer (the mission's overrides
/// applied) at the start speed and depth, heading north in still water.
/// @throws InputError for bad input files
LoopCheck CheckMissionLoops(const std::filesystem::path& mission_file, double min_damping = 0.3);

/// A mission file as flown: its inputs as used (the effective configuration) and the result.
struct MissionRun {
  MissionFile mission;
  Vehicle vehicle;
  ControllerGains gains;  ///< control.yaml with the mission's overrides
  IntegratorOptions options;
  std::optional<LocalGeoFrame> frame;  ///< geographic missions
  MissionResult result;
  RunSummary summary;
  double cpu_time_s = 0;         ///< of RunMission; below the wall time on a loaded machine
  double total_wall_time_s = 0;  ///< reading, flying and summarising
  LoopCheck loop_check;          ///< set by the caller (simauv simulate) when it ran one
};

/// Reads the mission file and its vehicle, flies it (core/mission.h) and summarises it with
/// the manoeuvre metrics it asks for.  `progress` as for RunMission.
/// @throws InputError for bad input files; numerical failure is in the result's summary
MissionRun FlyMissionFile(
    const std::filesystem::path& mission_file, const std::function<void(double)>& progress = {});

/// As above with the mission's vehicle and control computer replaced by `vehicle` and
/// `gains` (null: the mission's own), e.g. a vehicle whose quantities were changed in Python;
/// the mission's controller overrides still apply on top of `gains`.
MissionRun FlyMissionFile(const std::filesystem::path& mission_file, const Vehicle* vehicle,
    const ControllerGains* gains, const std::function<void(double)>& progress = {});

/// The open-loop inputs as given on the command line (degrees, 1-based mode).
struct PilotInputs {
  std::string vehicle = "theseus";       ///< as given
  std::filesystem::path vehicle_folder;  ///< resolved
  std::string pilot_file;                ///< empty: hold the initial trim
  double duration_s = 300;
  double interval_s = 1.0;     ///< output interval
  double start_stw_mps = 2.0;  ///< through the water
  double depth_m = 50;
  double heading_deg = 0;
  int mode = 1;  ///< control mode 1, 2 or 3
  double current_north_mps = 0, current_east_mps = 0;
};

/// An open-loop run as flown.
struct PilotFlight {
  PilotInputs inputs;
  Vehicle vehicle;
  PilotResult result;
};

/// Reads the vehicle and the pilot file, flies FlyPilot (core/pilot_run.h).
/// @throws InputError for bad input files, std::invalid_argument for invalid inputs
PilotFlight FlyPilotInputs(const PilotInputs& inputs);

}  // namespace simauv
