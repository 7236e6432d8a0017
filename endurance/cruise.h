// The quick model of a cruise: steady battery power at a speed, range, endurance, energy per
// distance, margin on a route, and the speed of least energy per metre over the ground.
#pragma once

#include <memory>
#include <string>

#include "core/controller.h"
#include "core/steady_performance.h"
#include "core/vehicle.h"
#include "endurance/study.h"

namespace simauv::endurance {

/// Where the case's payload and ballast are (used by the trim model and the simulation).
struct CaseBallast {
  double payload_kg = 0;    ///< in-water payload mass aboard
  double fore_fill_kg = 0;  ///< tank water (kg)
  double aft_fill_kg = 0;
};

/// Steady straight flight at one speed through the water.
struct CruisePoint {
  bool ok = false;      ///< the balance (or trim) converged
  std::string message;  ///< why not
  double stw_mps = 0;
  double rpm = 0;      ///< propeller
  double power_W = 0;  ///< battery power, hotel load included
  double motor_torque_Nm = 0;
  double torque_available_Nm = 0;  ///< core/motor.h MotorTorqueAvailable at that motor speed
  bool within_motor_limits = false;
  double pitch_rad = 0;  ///< trim model only (0 for steady)
};

/// The trim options of the quick model: kSteady the table of the optimiser's trims (open loop,
/// the vehicle's payload and fills, the default depth: what `simauv trim` prints), kTrim the
/// closed-loop trim of `gains` with the case's ballast and depth, trimmed at each speed.
SteadyPerformanceOptions QuickModelOptions(
    QuickModel model, const ControllerGains& gains, const CaseBallast& ballast, double depth_m);

/// P(V) of one vehicle by the chosen quick model (endurance/README.md §2), both from the
/// core's trimmed steady model (core/steady_performance.h): kSteady its table of open-loop
/// trims (the optimiser's model), kTrim the closed-loop trim at each speed.  Holds references
/// to the vehicle and gains, which must outlive it.  Each evaluation is independent; one
/// CruiseModel per thread.
class CruiseModel {
 public:
  /// @param gains    the controller whose steady state the trim model holds (kTrim only)
  /// @param ballast  payload and tank fills (kTrim only; kSteady trims the vehicle's own)
  /// @param depth_m  the trim's depth (kTrim only; it does not enter the core's physics)
  /// @param table    kSteady only: a table built for the same trim inputs (endurance/steady_tables.h),
  ///                 read, not owned (it must outlive the model); nullptr: the model builds its own
  CruiseModel(const Vehicle& vehicle, const Environment& env, QuickModel model,
      const ControllerGains& gains, const CaseBallast& ballast, double depth_m = 50.0,
      const SteadyPerformance* table = nullptr);
  ~CruiseModel();

  /// The steady point at speed V (m/s).  Never throws for a speed > 0.05 m/s; a failed
  /// balance is `ok = false` with the reason.
  CruisePoint At(double stw_mps) const;

  /// The largest V in [lo, hi] at which the balance holds within the motor's torque, by
  /// core/steady_performance.h TopSpeed to 1e-6 m/s; a value below lo if lo is beyond it.
  double TopSpeed(double lo, double hi) const;
  /// The core's point at V (what At converts).
  SteadyPerformancePoint Performance(double stw_mps) const;

  QuickModel model() const { return model_; }
  const Vehicle& vehicle() const { return vehicle_; }

 private:
  const Vehicle& vehicle_;
  Environment env_;
  QuickModel model_;
  SteadyPerformanceOptions options_;
  std::unique_ptr<const SteadyPerformance> owned_table_;  ///< kSteady without a shared table
  const SteadyPerformance* table_ = nullptr;              ///< kSteady only
};

/// A cruise's figures at one speed (endurance/README.md §2), SI units.
struct CruiseFigures {
  bool feasible = false;
  std::string reason;  ///< why not: balance failed, beyond the motor, cannot stem the current
  double stw_mps = 0;  ///< through the water
  double sog_mps = 0;  ///< V + c
  double rpm = 0;
  double power_W = 0;          ///< battery power, hotel included
  double endurance_s = 0;      ///< E_u / P
  double range_m = 0;          ///< E_u (V + c) / P
  double energy_per_m_J = 0;   ///< P / (V + c)
  double route_energy_J = 0;   ///< e L
  double margin_J = 0;         ///< E_u - e L (< 0: the route is not reached)
  double margin_fraction = 0;  ///< margin / E_u
  bool reaches_route = false;
};

/// The figures of `point` in an along-track current (m/s, > 0 following) with usable energy
/// `usable_J` on a route of `route_m`.  Infeasible when the point failed, exceeds the motor,
/// or the ground speed is below `min_sog_mps`.
CruiseFigures EvaluateCruise(const CruisePoint& point, double current_mps, double usable_J,
    double route_m, double min_sog_mps = 0.05);

/// The speed of least energy per metre over the ground.
struct OptimalSpeed {
  bool ok = false;
  std::string message;
  double stw_mps = 0;
  double energy_per_m_J = 0;
  double lower_mps = 0, upper_mps = 0;  ///< the interval searched
  bool at_bound = false;  ///< the optimum is at an end of the interval (a speed limit binds)
  int evaluations = 0;
};

/// Minimises P(V)/(V + c) over V in [max(speed_min, -c + min_ground), min(speed_max, top
/// speed)]: a grid of 64 speeds, then golden-section search to 1e-7 m/s around the best.
/// The function is convex there for the cubic law (optimisation.md §1), so this is the global
/// minimum for the core's near-cubic model.
OptimalSpeed OptimalCruiseSpeed(const CruiseModel& model, double current_mps, double stw_min_mps,
    double stw_max_mps, double min_sog_mps = 0.05);

/// The closed form for P = P_h + k V^3 (optimisation.md §1): the positive root of
/// 2k V^3 + 3k c V^2 - P_h = 0 with V > max(0, -c), by bisection to 1e-12 m/s; for c = 0 it is
/// (P_h / 2k)^(1/3).  P_h is the hotel power at the battery (W), k in W/(m/s)^3.
/// @throws std::invalid_argument unless P_h > 0 and k > 0
double CubicLawOptimalSpeed(double hotel_at_battery_W, double k, double current_mps);

}  // namespace simauv::endurance
