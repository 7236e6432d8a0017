// NLopt back end: the reduced parametrisation (constant speed per piece) solved by SLSQP.
#pragma once

#include <string>
#include <vector>

#include "optimize/collocation.h"
#include "optimize/planning_problem.h"
#include "optimize/schedule.h"
#include "optimize/steady_point.h"

namespace simauv::optimize {

struct NloptSettings {
  int pieces_per_segment = 1;  ///< constant-speed pieces per segment (free segment: 1)
  double xtol_rel = 1e-10;
  double ftol_rel = 1e-12;
  int maxeval = 3000;
  double constraint_tol = 1e-10;  ///< SLSQP's tolerance on each (scaled) inequality
  double recheck_tol = 1e-7;      ///< scaled violation accepted when re-checking after return

  bool IsValid(std::string* why) const;
};

struct NloptOutcome {
  PlanStatus status = PlanStatus::kSolverFailure;
  std::string message;
  SolverReport report;
  std::vector<double> piece_stw_mps;  ///< per piece, in route order
  double free_length_m = 0;
  Schedule schedule;  ///< nodes (two per piece, plus profile points), totals, interpolation
};

/// The size of the SLSQP problem SolveReducedNlopt builds for `plan`: one variable a piece
/// (`pieces_per_segment` a fixed segment, one for the free segment) plus the free length,
/// and one inequality row for the energy budget, each leg's arrival window end and the time
/// limit.  Computed before the solve so that the CLI can refuse a problem whose QP steps
/// would take too long to be interrupted (missions/run_limits.h EstimateSlsqp).
struct NloptSize {
  int variables = 0;
  int constraints = 0;
};
NloptSize ReducedNloptSize(const PlanningProblem& plan, const NloptSettings& settings);

/// Minimises the plan's goal over one speed per piece (plus the free length), the time and
/// energy of each piece integrated exactly at its constant speed, with the budget, windows
/// and time limit as inequalities and the motor and power limits as speed bounds.  SLSQP
/// (LD_SLSQP); nlopt::roundoff_limited is caught with x kept; every constraint is
/// re-checked after return, and a violated one makes the result a failure whatever NLopt
/// said.  Roundoff-limited with all constraints satisfied is reported as kAcceptable.
/// @throws std::invalid_argument for invalid settings or a guess of the wrong size
NloptOutcome SolveReducedNlopt(const PlanningProblem& plan, const SteadyModel& steady,
    const NloptSettings& settings, const CollocationGuess& guess);

}  // namespace simauv::optimize
