// Ipopt back end: solves a CollocationProblem through Ipopt's TNLP interface (MUMPS).
#pragma once

#include <string>
#include <vector>

#include "optimize/collocation.h"
#include "optimize/schedule.h"

namespace simauv::optimize {

/// Which Hessian Ipopt gets (optimize/README.md §2 says why exact is the default).
enum class HessianMode { kExact, kLimitedMemory };

/// Ipopt options that are set explicitly on every solve (optimisation.md §4: defaults that
/// changed between 3.11 and 3.14 are never relied on).  Fixed in the solver, not here:
/// linear_solver mumps, honor_original_bounds yes, bound_relax_factor 0,
/// nlp_scaling_method none (the problem is scaled by hand), print_level 0, sb yes.
struct IpoptSettings {
  HessianMode hessian = HessianMode::kExact;
  double tol = 1e-8;             ///< overall convergence tolerance (scaled NLP)
  double acceptable_tol = 1e-6;  ///< "solved to acceptable level" below this
  int acceptable_iter = 15;
  double constr_viol_tol = 1e-8;  ///< rows are scaled (optimize/README.md §2)
  int max_iter = 3000;
  double max_cpu_time_s = 600;
  bool adaptive_mu = true;  ///< mu_strategy adaptive, else monotone
  int limited_memory_max_history = 6;

  bool IsValid(std::string* why) const;
};

/// The result of one Ipopt solve.
struct IpoptOutcome {
  PlanStatus status = PlanStatus::kSolverFailure;  ///< kOptimal, kAcceptable or kSolverFailure
  std::string message;
  SolverReport report;
  std::vector<double> x;  ///< the final iterate (scaled), empty if Ipopt gave none
};

/// Runs Ipopt 3.11 on `problem`: Solve_Succeeded -> kOptimal, Solved_To_Acceptable_Level ->
/// kAcceptable, anything else kSolverFailure with Ipopt's status name.  Prints nothing
/// (print_level 0, no console journal).  Not thread-safe (MUMPS before Ipopt 3.14).
/// @throws std::invalid_argument for invalid settings
IpoptOutcome SolveIpopt(const CollocationProblem& problem, const IpoptSettings& settings);

}  // namespace simauv::optimize
