// Time integration of the vehicle with SUNDIALS CVODE, commands held between updates.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/dynamics.h"
#include "core/state.h"
#include "core/vehicle.h"

namespace simauv {

/// How CVODE's Newton iteration gets the Jacobian df/dx of the right-hand side.
enum class JacobianMethod {
  kDifferences,  ///< CVODE's difference quotients: 34 right-hand sides per Jacobian
  kExact,        ///< the templated right-hand side on dual numbers (core/dual.h): exact
};
const char* JacobianMethodName(JacobianMethod m);

/// Integrator settings.  The absolute tolerances are per state group (units of the state).
struct IntegratorOptions {
  double relative_tolerance = 1e-6;
  double abs_tol_velocity = 1e-5;  ///< m/s and rad/s
  double abs_tol_position = 1e-3;  ///< m
  double abs_tol_quaternion = 1e-8;
  double abs_tol_actuator = 1e-4;  ///< rad, rad/s, rev/s: 0.006 deg, far below plane accuracy
  double abs_tol_tank = 1e-3;      ///< kg
  double abs_tol_energy = 1.0;     ///< J
  double max_step_s = 5.0;
  long max_steps_per_call = 100000;
  JacobianMethod jacobian = JacobianMethod::kDifferences;

  bool IsValid(std::string* why) const;
};

/// Counters reported by CVODE.
struct IntegratorStats {
  long steps = 0, rhs_evals = 0, jacobian_evals = 0, nonlinear_iters = 0, error_test_fails = 0,
       convergence_fails = 0, linear_setups = 0;  ///< Newton matrix factorisations
  long jacobian_rhs_evals = 0;  ///< right-hand sides spent on difference Jacobians (0 if exact)
  double last_step_s = 0;
};

/// Result of an advance: the integrator's verdict with its diagnostics.
struct AdvanceResult {
  bool ok = true;
  double t_reached = 0;
  std::string message;  ///< CVODE's flag name and text on failure
};

/// A CVODE integrator of StateDerivative with a piecewise-constant actuator command.
/// Not copyable; one per thread.
class Integrator {
 public:
  Integrator(const Vehicle& vehicle, const Environment& env, IntegratorOptions options = {});
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  /// Restarts at (t, x); the next step re-learns its step size.
  void Reset(double t, const StateVector<double>& x);
  /// Sets the command used from now on (held until changed).
  void SetCommand(const ActuatorCommand& cmd) { command_ = cmd; }
  const ActuatorCommand& command() const { return command_; }
  /// The vehicle (its mass, tanks or propulsion) changed under the integrator, as a fault
  /// changes it: forgets the cached mass model; with `restart`, restarts CVODE at the present
  /// (t, x) as after a discontinuity.
  void VehicleChanged(bool restart);
  /// Integrates to t_end (exactly, not past it).
  AdvanceResult AdvanceTo(double t_end);
  double time() const { return t_; }
  const StateVector<double>& state() const { return x_; }
  IntegratorStats Stats() const;
  const Vehicle& vehicle() const { return vehicle_; }
  const Environment& environment() const { return env_; }

 private:
  struct Impl;
  const Vehicle& vehicle_;
  Environment env_;
  IntegratorOptions options_;
  ActuatorCommand command_;
  double t_ = 0;
  StateVector<double> x_;
  std::unique_ptr<Impl> impl_;
};

/// One output sample.
struct Sample {
  double t_s;
  StateVector<double> x;
  ActuatorCommand command;
  DynamicsOutputs<double> out;
};

/// A timed open-loop command schedule (the paper's pilot mode): each entry holds from its
/// time until the next.  Times strictly increase; the first is at or before the start.
struct PilotSchedule {
  std::vector<double> t_s;
  std::vector<ActuatorCommand> command;
};

struct SimulationResult {
  bool ok = true;
  std::string message;
  std::vector<Sample> samples;
  IntegratorStats stats;
  double wall_time_s = 0;
};

/// Runs the schedule from x0 over [0, duration] and samples every output_interval_s.
SimulationResult SimulatePilot(const Vehicle& vehicle, const Environment& env,
    const StateVector<double>& x0, const PilotSchedule& schedule, double duration_s,
    double output_interval_s, const IntegratorOptions& options = {});

using StateJacobianMatrix = Eigen::Matrix<double, StateIndex::kSize, StateIndex::kSize>;

/// df/dx of StateDerivative at (x, cmd), exact: the right-hand side on dual numbers
/// (core/dual.h), the Jacobian the integrator gives CVODE with JacobianMethod::kExact.  All
/// NaN if an entry is not finite.
StateJacobianMatrix StateJacobian(const Vehicle& vehicle, const Environment& env,
    const StateVector<double>& x, const ActuatorCommand& cmd);

/// Evaluates the outputs (thrust, powers, ...) at a state.
DynamicsOutputs<double> EvaluateOutputs(const Vehicle& vehicle, const Environment& env,
    const StateVector<double>& x, const ActuatorCommand& cmd);

}  // namespace simauv
