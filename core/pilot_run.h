// The open-loop pilot run (the paper's pilot mode): trimmed at a start speed, depth and
// heading, then flown under a timed schedule of direct commands.
#pragma once

#include <string>

#include "core/mission_summary.h"
#include "core/simulator.h"
#include "core/trim.h"
#include "core/vehicle.h"

namespace simauv {

/// What to fly open loop.  An empty schedule holds the initial trim's command throughout.
struct PilotRun {
  double start_stw_mps = 2.0;  ///< through the water, trimmed at the start
  double depth_m = 50;
  double heading_rad = 0;
  int control_mode = 0;  ///< 0, 1, 2: the vehicle's mixing mode for the trim
  Environment environment;
  PilotSchedule schedule;
  double duration_s = 300;
  double output_interval_s = 1.0;

  bool IsValid(std::string* why) const;
};

/// How a pilot run ended.
enum class PilotStatus { kDone, kTrimFailure, kIntegratorFailure };

/// The run, its initial trim, and its summary.  Numerical failure is a status, not a throw.
struct PilotResult {
  PilotStatus status = PilotStatus::kDone;
  std::string message;
  TrimResult trim;
  SimulationResult simulation;  ///< empty on a trim failure
  RunSummary summary;
};

/// Trims at (start_speed, depth), turns to the heading, flies the schedule (core/simulator.h).
/// @throws std::invalid_argument for an invalid run (PilotRun::IsValid)
PilotResult FlyPilot(const Vehicle& vehicle, const PilotRun& run, const IntegratorOptions& options = {});

}  // namespace simauv
