// What the control computer's instruments report: depth, attitude and heading (AHRS/INS), a
// Doppler velocity log (bottom track within its range of the sea floor, water track beyond),
// a speed-through-water log, and position fixes (an acoustic beacon, GPS at the surface).
// Each error is seeded: a run's biases are drawn once from the datasheet's 1-sigma figures
// (SensorErrors), the noise each sample from a counter-based generator, so a seed gives the
// same readings on every machine.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

#include "core/state.h"
#include "core/vehicle.h"

namespace simauv {

/// The instruments' error figures, from the vehicle's sensors.yaml (SI units and radians;
/// every figure a 1-sigma).  Zero everywhere: perfect instruments.
struct SensorSpec {
  // Depth (pressure) sensor.
  double depth_noise_m = 0;
  double depth_bias_m = 0;          ///< 1-sigma of the run's constant offset
  double depth_rate_noise_mps = 0;  ///< the INS's vertical velocity, per sample
  // Attitude and heading (AHRS or INS).
  double attitude_noise_rad = 0;                  ///< roll and pitch, per sample
  double attitude_bias_rad = 0;                   ///< roll and pitch, 1-sigma constant offset
  double rate_noise_radps = 0;                    ///< p, q, r per sample
  double heading_noise_rad = 0;                   ///< per sample
  double heading_bias_rad = 0;                    ///< 1-sigma of the initial heading offset
  double heading_drift_radps = 0;                 ///< 1-sigma of a constant drift rate
  double heading_random_walk_rad_per_sqrt_s = 0;  ///< angle random walk of the heading offset
  // Doppler velocity log.
  double dvl_max_altitude_m = 0;         ///< bottom lock up to this height above the sea floor
  double dvl_scale_error = 0;            ///< 1-sigma of the scale factor error (fraction)
  double dvl_misalignment_rad = 0;       ///< 1-sigma of the yaw misalignment to the body axes
  double dvl_noise_mps = 0;              ///< bottom track, per axis per sample
  double dvl_water_track_noise_mps = 0;  ///< water track, per axis per sample
  // Speed-through-water log.
  double stw_noise_mps = 0;
  double stw_scale_error = 0;  ///< 1-sigma of the scale factor error (fraction)
  // Position fixes.
  double beacon_fix_noise_m = 0;  ///< per axis, a range-and-bearing fix from a beacon
  double beacon_fix_interval_s = 10;
  double gps_noise_m = 0;        ///< per axis
  double gps_max_depth_m = 0.5;  ///< the antenna is clear of the water above this depth
  double gps_fix_interval_s = 1;

  bool IsValid(std::string* why) const;
};

/// One run's realisation of the constant errors (drawn by DrawSensorErrors, or set by a test).
struct SensorErrors {
  double depth_bias_m = 0;
  double roll_bias_rad = 0, pitch_bias_rad = 0;
  double heading_bias_rad = 0;     ///< at t = 0
  double heading_drift_radps = 0;  ///< constant rate on top of the random walk
  double dvl_scale_error = 0;      ///< measured = (1 + this) x true
  double dvl_misalignment_rad = 0;
  double stw_scale_error = 0;
};

/// The constant errors of a run: each a normal draw with its SensorSpec 1-sigma.
SensorErrors DrawSensorErrors(const SensorSpec& spec, std::uint64_t seed);

/// A standard normal variate that depends only on (seed, stream, index): the same on every
/// machine and independent of the order of the calls (splitmix64 and Box-Muller).
double SeededNormal(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

/// One sample of the instruments at a controller tick.
struct SensorReadings {
  double depth_m = 0, depth_rate_mps = 0;
  double roll_rad = 0, pitch_rad = 0, heading_rad = 0;  ///< heading wrapped to [-pi, pi)
  double p_radps = 0, q_radps = 0, r_radps = 0;
  bool bottom_lock = false;                         ///< the DVL sees the sea floor: dvl_B is over ground
  Eigen::Vector3d dvl_B = Eigen::Vector3d::Zero();  ///< DVL velocity, body axes (m/s)
  double stw_mps = 0;                       ///< the speed log's horizontal speed through the water
  std::optional<Eigen::Vector2d> fix_ne_m;  ///< a position fix (north, east) this tick
  double fix_noise_m = 0;                   ///< its 1-sigma per axis
};

/// Where fixes come from in a mission: an acoustic beacon and GPS at the surface.
struct FixSources {
  bool beacon = false;
  Eigen::Vector3d beacon_ned_m = Eigen::Vector3d::Zero();  ///< north, east, depth
  double beacon_range_m = 0;                               ///< fixes only within this slant range
  bool gps = false;
};

/// The instruments over a run: the truth in, readings out, one call per controller tick.
class SensorSuite {
 public:
  SensorSuite(const SensorSpec& spec, const SensorErrors& errors, std::uint64_t seed,
      const FixSources& fixes, double bottom_depth_m);

  /// The readings at time t of state x in water `env` (its current at t).
  SensorReadings Read(double t, const StateVector<double>& x, const Environment& env);

  const SensorErrors& errors() const { return errors_; }
  /// The heading offset now (bias + drift x t + random walk).
  double heading_error_rad() const { return heading_error_rad_; }

 private:
  double Noise(std::uint64_t stream, double sigma);

  SensorSpec spec_;
  SensorErrors errors_;
  std::uint64_t seed_;
  FixSources fixes_;
  double bottom_depth_m_;
  std::uint64_t tick_ = 0;
  double walk_rad_ = 0, last_t_ = 0, heading_error_rad_ = 0;
  double next_beacon_s_ = 0, next_gps_s_ = 0;
};

}  // namespace simauv
