// Unit conversions for the boundaries (files, screens): degrees, rpm, knots, kWh, hours.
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
