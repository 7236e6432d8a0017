// The entry point: a SpeedProblem and a vehicle in, a Schedule (or the answer why not) out.
#pragma once

#include <string>

#include "core/vehicle.h"
#include "optimize/collocation.h"
#include "optimize/ipopt_solver.h"
#include "optimize/nlopt_solver.h"
#include "optimize/planning_problem.h"
#include "optimize/reintegration.h"
#include "optimize/schedule.h"
#include "optimize/speed_problem.h"
#include "optimize/steady_point.h"

namespace simauv::optimize {

enum class SolverKind { kIpopt, kNlopt };
/// "ipopt" or "nlopt".
const char* SolverName(SolverKind solver);

struct OptimizeOptions {
  SolverKind solver = SolverKind::kIpopt;
  CollocationOptions collocation;  ///< Ipopt's transcription
  IpoptSettings ipopt;
  NloptSettings nlopt;
  bool reintegrate = true;  ///< the defect check after the solve
  ReintegrationOptions reintegration;

  bool IsValid(std::string* why) const;
};

/// Solves `problem` for `vehicle` (optimize/README.md §4-5).  Numerical outcomes, an
/// infeasible request included, are in the result's status; nothing is printed.
/// @throws std::invalid_argument for an invalid problem or options
Schedule OptimizeSpeedSchedule(
    const Vehicle& vehicle, const SpeedProblem& problem, const OptimizeOptions& options);

/// One solve of an already built plan with the chosen back end, the guess from the best
/// constant speed, the schedule extracted and (optionally) re-integrated.  No feasibility
/// analysis: OptimizeSpeedSchedule does that.
Schedule SolvePlan(
    const PlanningProblem& plan, const SteadyModel& steady, const OptimizeOptions& options);

/// The least energy per metre of one segment alone at one speed, and that speed, by
/// golden-section search over its admissible speeds (the per-segment energy is convex in V).
struct SegmentOptimum {
  bool feasible = false;
  double stw_mps = 0;
  double energy_per_m_J = 0;  ///< over its whole length (profile averaged)
};
SegmentOptimum LeastEnergySpeed(
    const PlanningProblem& plan, const SteadyModel& steady, const Segment& segment);

}  // namespace simauv::optimize
