// Steady straight level flight performance from trim: one model for the optimiser, the
// endurance study and `simauv trim`, tabulated over through-water speed and interpolated C2.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/motor.h"
#include "core/trim.h"
#include "core/vehicle.h"

namespace simauv {

/// The trim a performance point is taken from (core/trim.h SolveTrim): rpm, pitch, planes
/// and roll trimmed at the given depth, payload and fills, open loop in `control_mode`
/// (what `simauv trim` prints), or closed loop on `controller` when it is set.
struct SteadyPerformanceOptions {
  double depth_m = 50.0;
  int control_mode = 0;      ///< open loop only
  double payload_kg = -1;    ///< < 0: the vehicle's
  double fore_fill_kg = -1;  ///< < 0: the vehicle's initial fill
  double aft_fill_kg = -1;
  const ControllerGains* controller = nullptr;  ///< closed loop when set (must outlive uses)
  // The table (SteadyPerformance): grid over [stw_min_mps, stw_max_mps] with this step.
  double stw_min_mps = 0.3;
  double stw_max_mps = 4.5;
  double step_mps = 0.01;  ///< 0.25 ms a trim: 420 trims, about 0.1 s

  bool IsValid(std::string* why) const;
};

/// Steady flight at one through-water speed.
struct SteadyPerformancePoint {
  bool ok = false;      ///< the trim converged (or the speed is inside the table)
  std::string message;  ///< why not
  double stw_mps = 0;
  double n_rps = 0;               ///< propeller
  double propulsion_power_W = 0;  ///< battery power for propulsion alone (no hotel load)
  double dpower_dstw = 0;         ///< d(propulsion_power)/dV, W/(m/s) (table only; 0 direct)
  double motor_torque_Nm = 0;
  double motor_speed_radps = 0;
  double torque_available_Nm = 0;  ///< core/motor.h MotorTorqueAvailable at that motor speed
  bool within_motor_limits = false;
  double pitch_rad = 0;

  double rpm() const { return 60.0 * n_rps; }
  /// Battery power with a hotel load (W): propulsion + hotel / distribution efficiency.
  double ElectricalPower(const Vehicle& v, double hotel_W) const {
    return propulsion_power_W + hotel_W / v.power.distribution_efficiency;
  }
};

/// The trim options of one performance point at through-water speed `stw_mps`.
TrimOptions SteadyTrimOptions(const SteadyPerformanceOptions& options, double stw_mps);

/// One point by a direct trim (no table): what `simauv trim` reports, as a point.
SteadyPerformancePoint TrimmedPerformance(const Vehicle& vehicle, const Environment& env,
    const SteadyPerformanceOptions& options, double stw_mps);

/// The trimmed performance tabulated once on a uniform speed grid and interpolated by a
/// clamped cubic spline (C2; end slopes by central differences of direct trims) in the
/// propulsion power, propeller speed and motor torque.  The torque available is
/// MotorTorqueAvailable at the interpolated motor speed.  Trims that fail end the table:
/// its range is [lower_mps(), upper_mps()] (failures below the first converged speed raise
/// the lower end), points outside it are `ok = false`.  The interpolation error against
/// direct trims at mid-grid speeds is in optimize/README.md §1 and
/// tests/core/steady_performance_test.cc.
class SteadyPerformance {
 public:
  /// Interpolated values at a speed, on any scalar type the core's physics accepts
  /// (double, ceres::Jet, optimize::SecondOrder): the interval is chosen from the value part.
  template <typename T>
  struct Values {
    T n_rps, propulsion_power_W, motor_torque_Nm;
  };

  /// @throws std::invalid_argument if `options` is invalid
  SteadyPerformance(
      const Vehicle& vehicle, const Environment& env, const SteadyPerformanceOptions& options);

  bool ok() const { return ok_; }
  const std::string& message() const { return message_; }
  double lower_mps() const { return x0_; }
  double upper_mps() const { return x0_ + h_ * (nodes() - 1); }
  int nodes() const { return static_cast<int>(power_.y.size()); }
  int trims() const { return trims_; }  ///< SolveTrim calls made to build the table

  /// The point at `stw_mps` from the table.
  SteadyPerformancePoint At(double stw_mps) const;

  template <typename T>
  Values<T> Evaluate(const T& stw_mps) const {
    const double value = ValueOf(stw_mps);
    const int k = Interval(value);
    const T t = stw_mps - (x0_ + h_ * k);
    return {Cubic(n_, k, t), Cubic(power_, k, t), Cubic(torque_, k, t)};
  }

  const Vehicle& vehicle() const { return vehicle_; }

 private:
  struct Spline {
    std::vector<double> y, b, c, d;  ///< y + b t + c t^2 + d t^3 on interval k
  };
  static void Fit(Spline* s, double h, double slope0, double slope1);
  template <typename T>
  static T Cubic(const Spline& s, int k, const T& t) {
    return s.y[k] + t * (s.b[k] + t * (s.c[k] + t * s.d[k]));
  }
  int Interval(double stw_mps) const;

  const Vehicle& vehicle_;
  bool ok_ = false;
  std::string message_;
  double x0_ = 0, h_ = 1;
  int trims_ = 0;
  Spline power_, n_, torque_, pitch_;
};

/// Whether a point can be flown: converged, within the motor's torque, and its battery
/// power with `hotel_W` (at the vehicle's distribution efficiency) within `power_ceiling_W`.
bool WithinLimits(
    const Vehicle& vehicle, const SteadyPerformancePoint& point, double hotel_W, double power_ceiling_W);

/// The top speed: the largest V in [lo, hi] with WithinLimits(At(V)), by bisection to
/// `tolerance_mps`; returns hi if hi is within the limits and a value below lo (lo - 1) if
/// lo is not.  The one top-speed search of the optimiser and the endurance study.
double TopSpeed(const Vehicle& vehicle, const std::function<SteadyPerformancePoint(double)>& at,
    double lo, double hi, double hotel_W, double power_ceiling_W, double tolerance_mps);

}  // namespace simauv
