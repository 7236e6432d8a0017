// Runs a study's cases in parallel: quick model, optimal speed, optimiser and confirmation.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/simulator.h"
#include "core/vehicle.h"
#include "endurance/confirmation.h"
#include "endurance/cruise.h"
#include "endurance/schedule_speed.h"
#include "endurance/study.h"

namespace simauv::endurance {

/// A case's conditions with every default filled in from the vehicle, SI units.
struct CaseConditions {
  double capacity_J = 0;  ///< nominal (rated)
  double capacity_fraction = 1;
  double temperature_factor = 1;
  double effective_capacity_J = 0;  ///< capacity x health x cold derating
  double initial_soc = 1;
  double reserve_fraction = 0;
  double usable_J = 0;  ///< effective capacity x (initial SOC - reserve)
  double hotel_W = 0;
  double current_mps = 0;
  double depth_m = 50;
  CaseBallast ballast;  ///< payload and tank fills
};

/// What became of a case.
enum class CaseStatus {
  kOk,          ///< figures computed (and confirmed, when asked)
  kInfeasible,  ///< an answer: the speed is beyond the motor, the current cannot be stemmed, ...
  kFailed,      ///< a numerical failure: balance, trim, optimiser or simulation
};
/// `ok`, `infeasible`, `failed`.
const char* CaseStatusName(CaseStatus status);

/// One case's answer.
struct CaseResult {
  int index = 0;
  CaseSpec spec;
  CaseConditions conditions;
  CaseStatus status = CaseStatus::kFailed;
  std::string message;                        ///< why not ok; notes otherwise
  double stw_mps = 0;                         ///< flown (fixed, optimal or the schedule's mean)
  CruiseFigures quick;                        ///< at stw_mps, by the quick model
  OptimalSpeed optimal;                       ///< least energy per metre for the same conditions
  CruiseFigures at_optimal;                   ///< the quick figures at the optimal speed
  std::optional<ScheduleAnswer> schedule;     ///< SpeedChoice::kSchedule
  std::optional<FullSimulationFigures> full;  ///< confirmed cases
  /// full range / quick range - 1 (confirmed and both feasible), else NaN.
  double range_difference = 0;
};

/// How RunStudy runs.
struct RunOptions {
  int threads = 0;  ///< 0: std::thread::hardware_concurrency()
  /// Called with (cases done, total) after each case, under a lock (one call at a time,
  /// from worker threads); may be empty.
  std::function<void(int, int)> progress;
  IntegratorOptions integrator;  ///< for confirmations

  bool IsValid(std::string* why) const;
};

/// All cases, in case order.
struct StudyResult {
  std::vector<CaseResult> cases;
  int threads = 1;  ///< used
  double wall_time_s = 0;
  int ok = 0, infeasible = 0, failed = 0, confirmed = 0;
  double max_abs_range_difference = 0;  ///< over confirmed cases (NaN-free); 0 if none
};

/// The case's vehicle: `base` with the case's rated capacity x health x cold derating as
/// battery_capacity_J, its initial SOC and hotel load; and its conditions.  The ballast: the
/// case's payload, and the tanks at the vehicle's initial fill, or (compensated) less the
/// payload's mass split fore and aft so the cg does not move.
/// @throws std::invalid_argument if a compensated payload exceeds what the tanks hold
Vehicle CaseVehicle(
    const Vehicle& base, const StudyOptions& options, const CaseSpec& spec, CaseConditions* conditions);

/// One case (what a worker runs).  Never throws for a valid study: failures are in the result.
/// `table`: the kSteady table for this case's trim inputs (endurance/steady_tables.h), shared
/// and read-only; nullptr builds the case's own.
CaseResult RunCase(const Vehicle& base, const ControllerGains& gains, const StudyOptions& options,
    const CaseSpec& spec, int index, const IntegratorOptions& integrator = {},
    const SteadyPerformance* table = nullptr);

/// Runs every case of `study` on a pool of threads; results by case index, so the output
/// does not depend on the thread count.
/// @throws std::invalid_argument if the study or the options are invalid
StudyResult RunStudy(const Vehicle& vehicle, const ControllerGains& gains, const Study& study,
    const RunOptions& options = {});

}  // namespace simauv::endurance
