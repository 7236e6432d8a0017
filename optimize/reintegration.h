// After the solve: the exact ODE integrated between the schedule's rows, and its defect.
#pragma once

#include "optimize/planning_problem.h"
#include "optimize/schedule.h"
#include "optimize/steady_point.h"

namespace simauv::optimize {

struct ReintegrationOptions {
  double relative_tolerance = 1e-10;  ///< adaptive Simpson, per interval
  int max_depth = 24;                 ///< bisections per interval

  bool IsValid(std::string* why) const;
};

/// Interpolates the control between the schedule's rows as `schedule.interpolation` says
/// (linear; quadratic through node, midpoint, node; constant), re-solves the steady balance
/// exactly (core SteadyPropellerSpeed) at every sub-point, and integrates dt/ds = 1/w and
/// dE/ds = g(P)/w by adaptive Simpson quadrature (the right-hand side does not depend on the
/// state, so this is the exact ODE's solution to the tolerance).  Also checks the motor
/// torque (core MotorTorqueAvailable) and the power ceiling at every sub-point.
DefectReport Reintegrate(const PlanningProblem& plan, const SteadyModel& steady,
    const Schedule& schedule, const ReintegrationOptions& options = {});

}  // namespace simauv::optimize
