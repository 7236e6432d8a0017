// Steady flight at one speed: the core's balance, its speed derivative and the motor limits.
#include "optimize/steady_point.h"

#include <ceres/jet.h>

#include <cmath>

#include "core/motor.h"
#include "core/powering.h"
#include "optimize/collocation_functors.h"

namespace simauv::optimize {

using Jet2 = ceres::Jet<double, 2>;

struct SteadyModel::Impl {
  VehicleT<Jet2> jet_vehicle;
};

SteadyModel::SteadyModel(const Vehicle& vehicle, const Environment& env)
    : vehicle_(vehicle), env_(env), impl_(std::make_unique<Impl>()) {
  impl_->jet_vehicle = vehicle.Cast<Jet2>();
}

SteadyModel::~SteadyModel() = default;

SteadyPoint SteadyModel::At(double speed_mps) const {
  SteadyPoint p;
  p.speed_mps = speed_mps;
  double n = 0, power = 0;
  // Hotel 0: propulsion power alone; the caller adds each segment's hotel load.
  if (!SteadyPropellerSpeed(vehicle_, env_, speed_mps, &n, &power, 0.0)) return p;
  const AxialBalance<Jet2> b =
      CoreSteadyBalance<Jet2>(impl_->jet_vehicle, env_, Jet2(speed_mps, 0), Jet2(n, 1), 0.0);
  const double s_v = b.surplus_N.v[0], s_n = b.surplus_N.v[1];
  if (!(std::abs(s_n) > 0)) return p;
  p.ok = true;
  p.n_rps = n;
  p.propulsion_power_W = b.electrical_power_W.a;
  p.dpower_dspeed = b.electrical_power_W.v[0] - b.electrical_power_W.v[1] * s_v / s_n;
  const PropulsionT<double>& pr = vehicle_.propulsion;
  p.motor_torque_Nm = b.torque_Nm.a / (pr.gear_ratio * pr.gear_efficiency);
  p.motor_speed_radps = 2.0 * M_PI * n * pr.gear_ratio;
  p.torque_available_Nm = MotorTorqueAvailable(pr, p.motor_speed_radps);
  p.within_motor_limits = p.motor_torque_Nm <= p.torque_available_Nm;
  return p;
}

double SteadyModel::TopSpeed(double v_lo, double v_hi, double hotel_W, double power_ceiling_W) const {
  auto feasible = [&](double v) {
    const SteadyPoint p = At(v);
    return p.ok && p.within_motor_limits && p.ElectricalPower(vehicle_, hotel_W) <= power_ceiling_W;
  };
  if (feasible(v_hi)) return v_hi;
  if (!feasible(v_lo)) return v_lo - 1.0;
  double a = v_lo, b = v_hi;
  for (int i = 0; i < 60 && b - a > 1e-10; ++i) {
    const double m = 0.5 * (a + b);
    (feasible(m) ? a : b) = m;
  }
  return a;
}

}  // namespace simauv::optimize
