// The mission loop's side of emergencies (core/faults.h): fires the scheduled faults, runs
// the control computer's emergency logic, overrides the commands a fault or the reaction
// takes over, and counts the time at each limit.  The physics stay in core/dynamics.h: a
// fault changes the plant's parameters (mass, tanks, propulsion) or the commands, never the
// equations.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/controller.h"
#include "core/faults.h"
#include "core/state.h"

namespace simauv {

class FaultRunner {
 public:
  /// `vehicle` is the intact vehicle (the plant's starting point); dt_s the controller's tick.
  FaultRunner(const Vehicle& vehicle, const EmergencyPlan& plan, std::vector<Fault> faults, double dt_s);

  /// Fires the faults due at t (at_s <= t) on `plant`; true when the plant changed so that
  /// the integrator must restart.
  bool FireDue(double t, Vehicle* plant, std::vector<FaultEvent>* events);

  /// The measurements as the stuck sensors report them.
  Measurements Measured(Measurements m);

  /// The emergency logic on the measurements: on its first trigger logs the reaction and
  /// applies it to the plant (a drop weight, a blow rate); afterwards orders the surface
  /// (depth set point 0) and a stopped screw if asked.  True when the plant changed.
  bool Emergency(double t, const Measurements& m, double rpm_command, Vehicle* plant,
      std::vector<FaultEvent>* events, SetPoints* sp);

  /// The commands the reaction and the faults take over: blown tanks, full-rise planes, a
  /// stopped screw, jammed planes, frozen pumps.  `virtual_command` is the controller's.
  void Override(const Eigen::Matrix<double, kNumVirtualCommands, 1>& virtual_command,
      const ControllerGains& gains, ActuatorCommand* cmd) const;

  /// Flood water aboard at t_mid (the middle of the coming tick) into the plant's mass;
  /// true when it changed.
  bool UpdateMass(double t_mid, Vehicle* plant);

  /// Counts the interval of `dt_s` just flown with `held` (the command of that interval)
  /// ending at state x.
  void Count(const Vehicle& plant, double rho_kgpm3, const StateVector<double>& x,
      const ActuatorCommand& held, double dt_s);

  std::vector<SaturationCount> saturations() const;
  bool emergency_active() const { return emergency_on_; }

 private:
  struct Counter {
    bool on = false;
    SaturationCount count;
    void Update(bool now, double dt) {
      if (now && !on) ++count.episodes;
      if (now) count.time_s += dt;
      on = now;
    }
  };
  void Rebuild(Vehicle* plant) const;
  double FloodedKg(double t) const;

  const Vehicle& vehicle_;
  EmergencyPlan plan_;
  std::vector<Fault> faults_;  ///< by time
  double dt_s_;
  std::size_t next_ = 0;
  std::array<std::optional<double>, kMaxPlanes> jam_rad_{};
  std::array<bool, 2> pump_frozen_{};
  std::array<bool, 4> stuck_pending_{};  ///< by StuckSensor: capture at the next measurement
  std::array<std::optional<double>, 4> stuck_{};
  std::vector<std::pair<double, Vec3>> released_;  ///< drop weights gone: kg, position
  std::vector<const Fault*> floods_;
  double flood_mass_kg_ = 0;  ///< in the plant now
  double flood_time_s_ = 0;   ///< the time flood_mass_kg_ is for
  bool emergency_on_ = false;
  double no_thrust_for_s_ = 0;
  std::vector<Counter> counters_;
};

}  // namespace simauv
