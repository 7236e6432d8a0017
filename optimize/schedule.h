// The answer: a speed schedule per distance with its status, diagnostics and comparisons.
#pragma once

#include <string>
#include <vector>

#include "optimize/speed_problem.h"

namespace simauv::optimize {

/// One row of the schedule, at a collocation point (node or Hermite-Simpson midpoint).
/// Energy is the effective energy drawn (rated capacity used, optimize/discharge.h);
/// electrical_energy_J is the integral of the delivered power.
struct ScheduleNode {
  double distance_m = 0;  ///< along the (unrolled) route, from the original start
  double time_s = 0;      ///< mission time
  int leg = 0;            ///< index into SpeedProblem::legs
  int segment = 0;        ///< index into PlanningProblem::segments
  bool outbound = true;
  bool midpoint = false;  ///< a Hermite-Simpson midpoint (states interpolated)
  double stw_mps = 0;     ///< speed through the water: the set point
  double sog_mps = 0;     ///< speed over the ground along the track
  double rpm = 0;         ///< propeller
  double power_W = 0;     ///< battery power, hotel included
  double energy_J = 0;
  double electrical_energy_J = 0;
  double soc = 0;
  double current_along_mps = 0, current_cross_mps = 0;
  double depth_m = 0, heading_rad = 0, payload_kg = 0, hotel_W = 0;
};

/// How the control is meant between rows (what the re-integration interpolates).
enum class ControlInterpolation { kLinear, kQuadratic, kPiecewiseConstant };

/// What the optimiser's answer is.
enum class PlanStatus {
  kOptimal,        ///< the solver's convergence test passed (Ipopt Solve_Succeeded, NLopt success)
  kAcceptable,     ///< Ipopt Solved_To_Acceptable_Level: looser tolerances only
  kInfeasible,     ///< the request cannot be met; `infeasibility` says why and what can
  kSolverFailure,  ///< the solver stopped without an answer; `message` has its status
};
const char* PlanStatusName(PlanStatus status);

/// Re-integration of the exact ODE between nodes under the interpolated control.
struct DefectReport {
  bool computed = false;
  double max_defect = 0;           ///< max over intervals of |dE|/budget and |dt|/duration
  double max_energy_defect_J = 0;  ///< largest per-interval energy defect
  double max_time_defect_s = 0;
  int worst_interval = -1;
  double end_energy_drift_J = 0;  ///< integrated from the start vs the schedule, at the end
  double end_time_drift_s = 0;
  double max_torque_violation_Nm = 0;  ///< motor torque beyond MotorTorqueAvailable between nodes
  double max_power_violation_W = 0;    ///< beyond the battery power ceiling
  int substeps = 0;                    ///< sub-points evaluated
};

/// The best single speed through the water for the whole route, for comparison.
struct ConstantSpeedPlan {
  bool feasible = false;
  std::string message;
  double stw_mps = 0;
  double range_m = 0;   ///< distance flown (max_range: until the budget is spent)
  double energy_J = 0;  ///< effective energy used
  double duration_s = 0;
  double rpm_first = 0;  ///< rpm on the first segment
};

/// Why a request cannot be met, and the best that can be done instead.
struct Infeasibility {
  std::string reason;           ///< "energy", "current", "window", "time_limit"
  std::string message;          ///< the sentence for the reader
  double needed_J = 0;          ///< least energy the request needs (energy reasons)
  double available_J = 0;       ///< the budget
  double farthest_m = 0;        ///< farthest along the route (round trip: turn-around point)
  double farthest_stw_mps = 0;  ///< distance-weighted mean speed through the water there
  double farthest_duration_s = 0;
};

/// Solver diagnostics, whichever back end ran.
struct SolverReport {
  std::string solver;  ///< "ipopt" or "nlopt"
  std::string status;  ///< the solver's own status name
  int iterations = 0;
  int evaluations = 0;      ///< objective or constraint evaluations
  double solve_wall_s = 0;  ///< wall-clock time of the solve call
  double objective = 0;     ///< in the solver's scaled units
  double primal_infeasibility = 0;
  double dual_infeasibility = 0;
  int variables = 0, constraints = 0, jacobian_nonzeros = 0, hessian_nonzeros = 0;
  std::string hessian;                  ///< "exact", "limited-memory" or "" (NLopt)
  std::string scheme;                   ///< collocation scheme or "piecewise-constant"
  int nodes = 0;                        ///< collocation nodes (or pieces)
  double max_constraint_violation = 0;  ///< re-checked after return, unscaled where possible
};

/// The optimiser's answer.
struct Schedule {
  PlanStatus status = PlanStatus::kSolverFailure;
  std::string message;
  Objective objective = Objective::kMaxRange;
  std::vector<ScheduleNode> nodes;  ///< in order of distance; segment ends are duplicated
  ControlInterpolation interpolation = ControlInterpolation::kLinear;
  double start_distance_m = 0;
  double range_m = 0;         ///< distance flown by this plan
  double end_distance_m = 0;  ///< along the route where it ends
  double energy_J = 0;        ///< effective energy used
  double electrical_energy_J = 0;
  double duration_s = 0;
  double budget_J = 0;
  double final_soc = 0;
  SolverReport solver;
  DefectReport defect;
  ConstantSpeedPlan constant;
  Infeasibility infeasibility;     ///< filled when status is kInfeasible
  std::vector<std::string> notes;  ///< what was assumed or dropped along the way

  bool HasAnswer() const { return status == PlanStatus::kOptimal || status == PlanStatus::kAcceptable; }
};

}  // namespace simauv::optimize
