// Direct collocation over distance: the solver-neutral NLP (variables, bounds, rows, exact
// sparse Jacobian and Hessian) of a PlanningProblem, optimize/README.md §2.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "optimize/collocation_functors.h"
#include "optimize/planning_problem.h"
#include "optimize/schedule.h"

namespace simauv::optimize {

/// How the motor's torque and speed limits (core/motor.h MotorTorqueAvailable) enter.
enum class MotorLimit {
  /// Along the steady balance the motor torque and speed increase with V, so the limit is
  /// exactly V <= V_top, the speed where it is first reached (bisection on the core's
  /// model); that bound replaces the rows.  The monotonicity is checked at 65 speeds and the
  /// rows are used instead if it fails.
  kSpeedBound,
  kRows,  ///< the four smooth rows of optimize/README.md §1 at every collocation point
};

struct CollocationOptions {
  int nodes = 200;  ///< total nodes requested, shared out by segment length (>= 3 per segment)
  Scheme scheme = Scheme::kHermiteSimpson;
  MotorLimit motor_limit = MotorLimit::kSpeedBound;

  bool IsValid(std::string* why) const;
};

/// "trapezoidal" or "hermite-simpson".
const char* SchemeName(Scheme scheme);

/// The starting point: one speed per segment (clamped into each point's bounds) and the
/// free length (ignored without a free segment).
struct CollocationGuess {
  std::vector<double> stw_mps;
  double free_length_m = 0;
};

/// The NLP.  Variables x and rows g are in scaled units (the table in optimize/README.md
/// §2); everything is evaluated from x alone, so the object is reentrant.  Evaluations
/// return false where the model is undefined (a ground speed <= 0, an OCV-R power beyond
/// the ceiling, a non-finite value) so that a solver can cut its step.
class CollocationProblem {
 public:
  /// `plan` (and its vehicle) must outlive the problem: it is held by reference.
  /// @throws std::invalid_argument for invalid options or a guess of the wrong size
  CollocationProblem(
      const PlanningProblem& plan, const CollocationOptions& options, const CollocationGuess& guess);
  ~CollocationProblem();
  CollocationProblem(const CollocationProblem&) = delete;
  CollocationProblem& operator=(const CollocationProblem&) = delete;

  int NumVariables() const;
  int NumConstraints() const;
  int NumNodes() const;  ///< nodes (segment ends counted twice), midpoints excluded
  int NumIntervals() const;
  int NumMotorLimitPoints() const;  ///< points that carry the motor-limit rows
  const PlanningProblem& plan() const;
  const CollocationOptions& options() const;

  void Bounds(double* x_lo, double* x_hi, double* g_lo, double* g_hi) const;
  /// The guess, with t and E integrated by the scheme's own rule (zero defects).
  void InitialPoint(double* x) const;

  /// Linear objective: E(end), t(end) or -L_free, scaled.
  bool Objective(const double* x, double* f) const;
  bool ObjectiveGradient(const double* x, double* grad) const;
  bool Constraints(const double* x, double* g) const;

  int JacobianNonzeros() const;
  /// Row and column of every Jacobian entry (fixed once; may contain structural zeros).
  void JacobianStructure(int* rows, int* cols) const;
  bool JacobianValues(const double* x, double* values) const;

  int HessianNonzeros() const;
  /// Lower triangle (row >= col) of the Lagrangian Hessian; duplicates are to be summed.
  void HessianStructure(int* rows, int* cols) const;
  /// obj_factor * Hess f + sum lambda_i Hess g_i (f is linear, so obj_factor is unused).
  bool HessianValues(const double* x, double obj_factor, const double* lambda, double* values) const;

  /// The schedule rows, totals (range, energy, duration, final SOC) and interpolation of x.
  void Extract(const double* x, Schedule* schedule) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace simauv::optimize
