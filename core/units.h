// Unit conversions for the boundaries (files, screens): degrees, rpm, knots, kWh, hours; and
// the one value of each physical constant simauv uses (g, sea-water density and viscosity).
#pragma once

#include <cmath>

namespace simauv {

inline constexpr double kDegPerRad = 180.0 / M_PI;
inline constexpr double kRadPerDeg = M_PI / 180.0;
inline constexpr double kSecondsPerMinute = 60.0;
inline constexpr double kSecondsPerHour = 3600.0;
inline constexpr double kJPerKWh = 3.6e6;
inline constexpr double kJPerWh = 3600.0;
inline constexpr double kMpsPerKnot = 1852.0 / 3600.0;

/// Standard gravity (3rd CGPM, 1901), m/s^2: the g of every weight, buoyancy and of the
/// vehicle files' mass and volume derivations (data/vehicles/*/mass.yaml).
inline constexpr double kStandardGravityMps2 = 9.80665;
/// Sea-water density, kg/m^3: the default of every environment, option and prime system.
inline constexpr double kSeaWaterDensityKgpm3 = 1025.0;
/// Sea-water kinematic viscosity at 15 C, 35 g/kg (ITTC 2011 fresh- and sea-water tables:
/// 1.1883e-6), m^2/s: the default for every Reynolds number (drag, derivative estimate).
inline constexpr double kSeaWaterKinematicViscosityM2ps = 1.19e-6;

/// Revolutions per minute from revolutions per second, and back.
constexpr double RpmFromRps(double n_rps) { return kSecondsPerMinute * n_rps; }
constexpr double RpsFromRpm(double rpm) { return rpm / kSecondsPerMinute; }
/// Angular speed (rad/s) from rpm, and back.
constexpr double RadpsFromRpm(double rpm) { return rpm * 2.0 * M_PI / kSecondsPerMinute; }
constexpr double RpmFromRadps(double radps) { return radps * kSecondsPerMinute / (2.0 * M_PI); }
constexpr double KnotsFromMps(double mps) { return mps / kMpsPerKnot; }
constexpr double MpsFromKnots(double kn) { return kn * kMpsPerKnot; }
constexpr double KWhFromJ(double J) { return J / kJPerKWh; }
constexpr double JFromKWh(double kWh) { return kWh * kJPerKWh; }
constexpr double HoursFromS(double s) { return s / kSecondsPerHour; }

}  // namespace simauv
