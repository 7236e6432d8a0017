// The propulsion motor against hand numbers: the torque it can give (torque limit, constant
// power, taper to the top speed), the shaft acceleration bound, and mechanical power.
#include "core/motor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace simauv {
namespace {

// 30 N m up to 1500 rpm, 5 kW above, top speed 1800 rpm (taper from 0.95 x 1800 = 1710 rpm),
// gear 5.5 at 96 %, shaft inertia 1 kg m^2.
PropulsionT<double> Motor() {
  PropulsionT<double> p;
  p.motor_torque_max_Nm = 30;
  p.motor_base_speed_rpm = 1500;
  p.motor_power_max_W = 5000;
  p.motor_speed_max_rpm = 1800;
  p.gear_ratio = 5.5;
  p.gear_efficiency = 0.96;
  p.shaft_inertia_kgm2 = 1.0;
  p.rpm_natural_frequency_radps = 2.0;
  p.rpm_damping_ratio = 0.9;
  return p;
}

double RadPerS(double rpm) { return rpm * 2 * M_PI / 60; }

TEST(Motor, TorqueIsLimitedUpToBaseSpeedThenPowerLimitedThenTapersToZero) {
  const PropulsionT<double> p = Motor();
  EXPECT_DOUBLE_EQ(MotorTorqueAvailable(p, RadPerS(0)), 30.0);
  EXPECT_DOUBLE_EQ(MotorTorqueAvailable(p, RadPerS(1000)), 30.0);
  EXPECT_DOUBLE_EQ(MotorTorqueAvailable(p, RadPerS(1500)), 30.0);
  // 5000 W / (1700 rpm = 178.024 rad/s) = 28.0862 N m
  EXPECT_NEAR(MotorTorqueAvailable(p, RadPerS(1700)), 28.086166, 1e-5);
  // in the taper: 5000 W / (1750 rpm) x (1800 - 1750) / (1800 - 1710) = 27.2837 x 5/9 = 15.1576 N m
  EXPECT_NEAR(MotorTorqueAvailable(p, RadPerS(1750)), 15.157614, 1e-5);
  EXPECT_DOUBLE_EQ(MotorTorqueAvailable(p, RadPerS(1800)), 0.0);
  EXPECT_DOUBLE_EQ(MotorTorqueAvailable(p, RadPerS(2000)), 0.0);
}

// Power = torque x speed: just above base speed the motor gives its rated 5 kW.
TEST(Motor, AboveBaseSpeedTheMotorGivesItsRatedPower) {
  const PropulsionT<double> p = Motor();
  for (double rpm : {1600.0, 1650.0, 1700.0})
    EXPECT_NEAR(MotorTorqueAvailable(p, RadPerS(rpm)) * RadPerS(rpm), 5000.0, 1e-9) << rpm;
}

// At n = 5 rev/s the motor turns at 5 x 5.5 x 60 = 1650 rpm and gives 28.9373 N m, so with
// a 50 N m propeller torque the shaft can accelerate at most
// (5.5 x 0.96 x 28.9373 - 50) / (2 pi x 1) = 16.3593 rev/s^2.  Below that bound the
// acceleration is the second-order law wn^2 (n_c - n) - 2 zeta wn n'; 0.1 rev/s^2 above it a
// stiff term (time constant 0.01 s) pulls back by 0.1 / 0.01 = 10 rev/s^2.
TEST(Motor, ShaftAccelerationIsBoundByTheMotorTorque) {
  const PropulsionT<double> p = Motor();
  const double n = 5.0, q_prop = 50.0, rpm_cmd = 1800 / 5.5;  // the top command
  const double ndot_max = 16.359337;
  auto law = [&](double n_dot) { return 4.0 * (rpm_cmd / 60 - n) - 2 * 0.9 * 2.0 * n_dot; };
  const double below = ndot_max - 0.1, above = ndot_max + 0.1;
  EXPECT_NEAR(ShaftAcceleration<double>(p, rpm_cmd, n, below, q_prop), law(below), 1e-9);
  EXPECT_NEAR(ShaftAcceleration<double>(p, rpm_cmd, n, above, q_prop), law(above) - 10.0, 1e-4);
  // Braking: the bound is (-5.5 x 28.9373 / 0.96 - 50) / (2 pi) = -34.3435 rev/s^2.
  const double ndot_min = -34.343472;
  EXPECT_NEAR(ShaftAcceleration<double>(p, 0.0, n, ndot_min + 0.1, q_prop),
      4.0 * (0 - n) - 3.6 * (ndot_min + 0.1), 1e-9);
  EXPECT_NEAR(ShaftAcceleration<double>(p, 0.0, n, ndot_min - 0.1, q_prop),
      4.0 * (0 - n) - 3.6 * (ndot_min - 0.1) + 10.0, 1e-4);
}

// Mechanical power = (2 pi J n' + Q) x 2 pi n / gear efficiency:
// steady 20 N m at 10 rev/s: 20 x 62.8319 / 0.96 = 1308.997 W; accelerating at 0.5 rev/s^2
// adds pi N m: 23.1416 x 62.8319 / 0.96 = 1514.614 W; negative shaft power is not recovered.
TEST(Motor, MechanicalPowerIsShaftTorqueTimesSpeedOverEfficiency) {
  const PropulsionT<double> p = Motor();
  EXPECT_NEAR(MotorMechanicalPower<double>(p, 10.0, 0.0, 20.0), 1308.996939, 1e-5);
  EXPECT_NEAR(MotorMechanicalPower<double>(p, 10.0, 0.5, 20.0), 1514.613697, 1e-5);
  EXPECT_DOUBLE_EQ(MotorMechanicalPower<double>(p, 10.0, 0.0, -5.0), 0.0);
  EXPECT_DOUBLE_EQ(MotorMechanicalPower<double>(p, 0.0, 0.0, 20.0), 0.0);
}

}  // namespace
}  // namespace simauv
