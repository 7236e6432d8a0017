// The best single speed through the water for a whole plan: the comparison and the guess.
#pragma once

#include <vector>

#include "optimize/planning_problem.h"
#include "optimize/schedule.h"
#include "optimize/steady_point.h"

namespace simauv::optimize {

/// The plan flown at one speed V through the water.
struct ConstantSpeedRun {
  bool feasible = false;
  std::string reason;  ///< why not, when not feasible
  double range_m = 0;  ///< max_range: until the budget is spent; else the route
  double energy_J = 0;
  double duration_s = 0;
  std::vector<double> segment_end_time_s;  ///< mission time at each segment's end
  double free_length_m = 0;                ///< the free segment's length flown (max_range)
};

/// Per-segment time integral of dx / w(V, x) over [0, length] (exact for a constant
/// current, 8-point Gauss-Legendre per profile piece otherwise).
double SegmentTime(const Segment& segment, double stw_mps, double length_m);

/// The speed limits every segment allows: [max of the lower bounds, min of the upper
/// bounds and of SteadyModel::TopSpeed with each segment's hotel load].
void ConstantSpeedInterval(
    const PlanningProblem& plan, const SteadyModel& steady, double* lo, double* hi);

/// Flies `plan` at V (free segment: as far as the budget allows, up to its bound).
ConstantSpeedRun RunAtConstantSpeed(
    const PlanningProblem& plan, const SteadyModel& steady, double stw_mps);

/// The V that is best for the plan's goal (most range, least energy or least time) with
/// every window, limit and (when capped) the budget satisfied: a grid of 200 speeds over
/// ConstantSpeedInterval, then golden-section search to 1e-9 m/s around the best.
ConstantSpeedPlan BestConstantSpeed(const PlanningProblem& plan, const SteadyModel& steady);

}  // namespace simauv::optimize
