// The vehicle's own control computer: the set-point law {delta} = [G]{dY} + [I]{dYm} + [F]{dYp}
// for the planes, and feed-forward plus PID on speed over ground for the propeller.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/faults.h"
#include "core/state.h"
#include "core/vehicle.h"

namespace simauv {

/// Order of the controller's state-error vector {dY} (Watt et al. 2000):
/// yaw, pitch, roll (rad), yaw rate, pitch rate, roll rate (rad/s), depth (m), depth rate (m/s).
/// Errors are measured minus set point (yaw wrapped to [-pi, pi)).
enum ControlChannel {
  kYaw = 0,
  kPitch,
  kRoll,
  kYawRate,
  kPitchRate,
  kRollRate,
  kDepth,
  kDepthRate,
  kNumChannels
};

/// The file and registry spelling of the ControlChannel entries.
inline constexpr const char* kControlChannelNames[kNumChannels] = {
    "yaw", "pitch", "roll", "yaw_rate", "pitch_rate", "roll_rate", "depth", "depth_rate"};

/// The file and registry spelling of the VirtualCommand rows of the gain matrices.
inline constexpr const char* kVirtualCommandNames[kNumVirtualCommands] = {
    "rudder", "sternplane", "bowplane", "roll"};

using GainMatrix = Eigen::Matrix<double, kNumVirtualCommands, kNumChannels>;

/// Gains and limits of the control computer, read from the vehicle's control.yaml.
/// Sign senses (SNAME): a positive pitch error (nose too high) wants a positive sternplane
/// (nose-down moment), so G(sternplane, pitch) > 0; a positive depth error (too deep) wants
/// a positive bowplane (nose-up, rising), G(bowplane, depth) > 0; a positive yaw error wants a
/// positive rudder (turn to port), G(rudder, yaw) > 0; a positive roll error (starboard down)
/// wants a negative roll command, G(roll, roll) < 0.
struct ControllerGains {
  double rate_hz = 5.0;                         ///< control computer update rate
  int mode = 0;                                 ///< plane mixing mode 0, 1, 2
  GainMatrix feedback = GainMatrix::Zero();     ///< [G]: P and D gains
  GainMatrix integral = GainMatrix::Zero();     ///< [I]: on the integrated error, per second
  GainMatrix feedforward = GainMatrix::Zero();  ///< [F]: on the commanded set points
  /// Pitch correction (paper s4.0): a preset virtual sternplane deflection equal to what the
  /// pitch gain commands for this many radians of pitch error, regardless of speed:
  /// sternplane bias = -G(sternplane, pitch) * pitch_correction_rad (corrects nose-down trim).
  double pitch_correction_rad = 0.0;
  double virtual_limit_rad = 0.44;  ///< clamp on each virtual command
  double integrator_limit = 1.0;    ///< |integrated error| clamp per channel (rad s or m s)
  // Speed over ground: rpm = rpm_ff(V_set) + kp e + ki int e + kd de/dt, e = V_set - SOG.
  double speed_kp_rpm_per_mps = 20.0;
  double speed_ki_rpm_per_m = 0.5;
  double speed_kd_rpm_s_per_mps = 0.0;
  double speed_integrator_limit_m = 200.0;
  // Set-point shaping (the vehicle's own limits on how fast set points move).
  double depth_rate_limit_mps = 0.5;
  double heading_rate_limit_radps = 0.05;
  double speed_rate_limit_mps2 = 0.02;
  /// The emergency logic of control.yaml `emergency:` (absent: none; core/faults.h).
  EmergencyPlan emergency;

  bool IsValid(std::string* why) const;
};

/// What the mission asks of the controller at one tick.
struct SetPoints {
  double depth_m = 0;
  double heading_rad = 0;
  double pitch_rad = 0;
  double roll_rad = 0;
  bool speed_control = true;  ///< true: hold speed over ground; false: command rpm directly
  double sog_mps = 0;         ///< speed over ground set point
  double rpm = 0;             ///< direct propeller command when !speed_control
};

/// Measurements the control computer sees (from the state and the current).
struct Measurements {
  double depth_m, depth_rate_mps, roll_rad, pitch_rad, heading_rad, p_radps, q_radps, r_radps;
  double sog_mps;  ///< horizontal speed over ground
  double stw_mps;  ///< horizontal speed through the water (the log's); = sog_mps in still water
};

Measurements Measure(const StateVector<double>& x, const Environment& env);

/// The control computer's state: integrators and set-point shapers, updated each tick.
class Controller {
 public:
  /// `rpm_feedforward` gives propeller rpm for a steady speed (m/s) in still water, from
  /// the core's own propulsion model (see SpeedFeedForward).
  Controller(const Vehicle& vehicle, ControllerGains gains, std::vector<double> ff_stw_mps,
      std::vector<double> ff_rpm);

  /// Starts the set-point shapers at the vehicle's present condition.
  void Reset(const Measurements& m, const SetPoints& sp);

  /// One tick: new plane and rpm commands from the measurements and set points; dt_s is
  /// the time since the previous tick.  Tank and payload fields of `cmd` are left alone.
  void Update(const Measurements& m, const SetPoints& sp, double dt_s, ActuatorCommand* cmd);

  /// Everything the control computer remembers between ticks: the integrators, the speed
  /// loop's last error and the set-point shapers.  Read and restored by the closed-loop
  /// linearisation (design/closed_loop.h), which perturbs it like any other state.
  struct Memory {
    Eigen::Matrix<double, kNumChannels, 1> integral = Eigen::Matrix<double, kNumChannels, 1>::Zero();
    double speed_integral = 0, last_speed_error = 0;
    bool have_last_speed_error = false;
    SetPoints shaped;
  };
  Memory memory() const {
    return {integral_, speed_integral_, last_speed_error_, have_last_speed_error_, shaped_};
  }
  void set_memory(const Memory& m);

  /// Opens one loop for analysis: from now on virtual command `channel` (VirtualCommand), or
  /// the propeller's rpm (kBreakPropeller), is `value` instead of what the law computes;
  /// virtual_command() and computed_rpm() still report what the law computed, so (injected
  /// -> computed) is the loop's transfer.  channel < 0 closes it again.
  static constexpr int kBreakPropeller = kNumVirtualCommands;
  void BreakLoop(int channel, double value) {
    break_channel_ = channel;
    break_value_ = value;
  }

  /// The set points after shaping (what the loops actually track) and the last outputs.
  const SetPoints& shaped() const { return shaped_; }
  const Eigen::Matrix<double, kNumVirtualCommands, 1>& virtual_command() const { return virt_; }
  double FeedForwardRpm(double stw_mps) const;
  const ControllerGains& gains() const { return gains_; }
  double computed_rpm() const { return computed_rpm_; }

 private:
  void ApplyRpmBreak(ActuatorCommand* cmd);

  const Vehicle& vehicle_;
  ControllerGains gains_;
  std::vector<double> ff_speed_, ff_rpm_;
  Eigen::Matrix<double, kNumChannels, 1> integral_ = Eigen::Matrix<double, kNumChannels, 1>::Zero();
  Eigen::Matrix<double, kNumVirtualCommands, 1> virt_ =
      Eigen::Matrix<double, kNumVirtualCommands, 1>::Zero();
  double speed_integral_ = 0, last_speed_error_ = 0;
  bool have_last_speed_error_ = false;
  SetPoints shaped_;
  int break_channel_ = -1;
  double break_value_ = 0, computed_rpm_ = 0;
};

/// Feed-forward table: rpm that holds each speed in steady level flight in still water,
/// from SteadyPropellerSpeed over [0.1, max] m/s (max where the motor saturates).
void SpeedFeedForward(const Vehicle& vehicle, const Environment& env, std::vector<double>* stw_mps,
    std::vector<double>* rpm);

/// Angle wrapped to [-pi, pi).
double WrapAngle(double a);

}  // namespace simauv
