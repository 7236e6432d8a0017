// Steady, straight, level flight: the propeller speed, attitude and plane angles that hold it.
#pragma once

#include <string>

#include "core/controller.h"
#include "core/dynamics.h"
#include "core/state.h"
#include "core/vehicle.h"

namespace simauv {

/// What the trim holds fixed.  Unknowns: rpm, pitch, virtual sternplane, sway velocity, roll
/// and virtual rudder; the bowplane and roll commands are given (their controllers' steady
/// values), as is the tank state.
struct TrimOptions {
  double stw_mps = 2.0;  ///< through the water
  double depth_m = 50.0;
  int control_mode = 0;  ///< 0, 1, 2: the vehicle's mixing modes
  double bowplane_rad = 0.0;
  double roll_command_rad = 0.0;
  double fore_fill_kg = -1;  ///< < 0: the vehicle's initial fill
  double aft_fill_kg = -1;
  double payload_kg = -1;    ///< < 0: the vehicle's payload
  double tolerance = 1e-10;  ///< on the scaled residual
  /// When set, the trim is the steady state of this control computer (closed loop): the
  /// sternplane and roll commands follow the controller's law from the steady pitch and
  /// roll errors (with its pitch-correction bias), channels with integral action hold their
  /// set point exactly, and the depth and yaw loops take whatever error (or integral) holds
  /// the bowplane and rudder where the balance needs them.  bowplane_rad, roll_command_rad
  /// and control_mode are then ignored (the controller's mode is used).
  const ControllerGains* controller = nullptr;
  double pitch_set_point_rad = 0;  ///< closed loop only
  double roll_set_point_rad = 0;   ///< closed loop only

  bool IsValid(std::string* why) const;
};

struct TrimResult {
  bool converged = false;
  std::string message;
  double residual_norm = 0;  ///< |nu_dot| at the solution, m/s^2 and rad/s^2
  int evaluations = 0;
  double stw_mps = 0, rpm = 0, pitch_rad = 0, roll_rad = 0, sway_mps = 0;
  double sternplane_rad = 0, rudder_rad = 0, bowplane_rad = 0, roll_command_rad = 0;
  std::vector<double> plane_rad;  ///< each plane's deflection
  /// Closed loop: the steady depth and heading errors (measured - set point) the P-only
  /// loops settle at, 0 where the loop integrates.
  double depth_error_m = 0, heading_error_rad = 0;
  double thrust_N = 0, drag_N = 0, advance_ratio = 0, KT = 0, KQ = 0;
  double propeller_efficiency = 0, hull_efficiency = 0;
  double propeller_torque_Nm = 0, motor_torque_Nm = 0, motor_rpm = 0;
  double shaft_power_W = 0, electrical_power_W = 0;
  bool motor_limited = false;  ///< the motor cannot give the torque this needs
  StateVector<double> state;   ///< the trimmed state (at the origin, heading north)
  ActuatorCommand command;
};

/// Solves the six steady equations nu_dot = 0 by MINPACK's hybrid Powell method (Eigen's
/// HybridNonLinearSolver).  Failure to converge is reported in the result, not thrown;
/// invalid options throw std::invalid_argument.
TrimResult SolveTrim(const Vehicle& vehicle, const Environment& env, const TrimOptions& options);

}  // namespace simauv
