// A planned schedule with what the optimize command reports about it: the flight check,
// the segments, the gain over the best constant speed, and whether it is flown over budget.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/vehicle.h"
#include "optimize/discharge.h"
#include "optimize/flight_check.h"
#include "optimize/schedule.h"
#include "optimize/speed_optimizer.h"
#include "optimize/speed_problem.h"

namespace simauv::optimize {

/// How (and whether) the schedule is flown through the 6-DOF model after the solve.
enum class FlightCheckChoice { kNone, kController, kOpenLoop };

struct PlanOptions {
  OptimizeOptions optimize;
  FlightCheckChoice fly = FlightCheckChoice::kNone;
  /// The vehicle's control computer, needed for FlightCheckChoice::kController.
  std::optional<ControllerGains> gains;
  /// The flight check's progress (FlightCheckOptions::progress), may be empty.
  std::function<void(double)> flight_progress;
};

/// Distance-weighted figures of one segment of the schedule (rows from `from_m` to `to_m`).
struct SegmentSummary {
  int leg = 0, segment = 0;
  bool outbound = true;
  double from_m = 0, to_m = 0, duration_s = 0, energy_J = 0;
  double stw_mps = 0, sog_mps = 0, rpm = 0, power_W = 0;  ///< means over distance
  double stw_min_mps = 1e9, stw_max_mps = 0;
};

/// The schedule against the best constant speed, in the objective's measure.
struct ConstantSpeedGain {
  bool computed = false;  ///< an answer and a feasible constant speed
  Objective objective = Objective::kMaxRange;
  /// max_range: range / constant range - 1; min_time: 1 - duration / constant duration;
  /// otherwise 1 - energy / constant energy.
  double fraction = 0;
};

/// The optimize command's answer.
struct PlanResult {
  Schedule schedule;
  DischargeModel battery;             ///< the planning problem's battery (budget, capacities)
  std::optional<FlightCheck> flight;  ///< when asked and the schedule has an answer
  std::vector<SegmentSummary> segments;
  ConstantSpeedGain gain;
  /// Flown (flight check ok), the schedule needs this much more effective energy than the
  /// budget (J); 0 when it does not.
  double flown_over_budget_J = 0;
};

/// The segments of a schedule, distance-weighted by the trapezoidal rule over its rows.
std::vector<SegmentSummary> SummarizeSegments(const Schedule& schedule);

/// Solves `problem` (OptimizeSpeedSchedule), then flies the schedule as asked and compares
/// it with the best constant speed.  Numerical outcomes are in the result.
/// @throws std::invalid_argument for an invalid problem or options, or kController without gains
PlanResult PlanSchedule(const Vehicle& vehicle, const SpeedProblem& problem, const PlanOptions& options);

}  // namespace simauv::optimize
