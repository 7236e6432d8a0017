// The control computer's navigation filter: dead reckoning of north and east from the DVL
// velocity rotated by the measured attitude and heading, as an extended Kalman filter whose
// state also holds the heading bias, its drift rate and the DVL scale factor error, so that
// position fixes (beacon, GPS) correct them as well as the position.
//
// State z = [north_m, east_m, heading_bias_rad, dvl_scale_error, heading_drift_radps]:
//   v_N = Rz(psi_m - b) Ry(theta_m) Rx(phi_m) v_dvl / (1 + k)      (horizontal rows)
//   north' = v_N(0), east' = v_N(1), b' = d + w_b (random walk), k' = 0, d' = 0
// with the Euler step over the tick.  A fix z_fix = [north, east] + noise updates it.
#pragma once

#include <Eigen/Core>

namespace simauv {

/// The filter's tuning (1-sigma figures; SI units and radians).
struct NavigationFilterOptions {
  double initial_position_m = 1.0;         ///< how well the start is known
  double initial_heading_bias_rad = 0;     ///< the AHRS's heading accuracy
  double initial_scale_error = 0;          ///< the DVL's scale factor accuracy
  double velocity_noise_mps = 0.01;        ///< per axis, per sample of the DVL
  double heading_walk_rad_per_sqrt_s = 0;  ///< the bias's random walk
  double heading_drift_radps = 0;          ///< 1-sigma of the constant drift rate
};

class NavigationFilter {
 public:
  static constexpr int kSize = 5;
  using Vec = Eigen::Matrix<double, kSize, 1>;
  using Mat = Eigen::Matrix<double, kSize, kSize>;
  static constexpr int kNorth = 0, kEast = 1, kHeadingBias = 2, kScale = 3, kHeadingDrift = 4;

  NavigationFilter(const NavigationFilterOptions& options, double north_m, double east_m);

  /// Dead reckons over dt_s with the DVL velocity `dvl_B` (body axes) and the measured
  /// roll, pitch, heading.
  void Predict(
      double dt_s, const Eigen::Vector3d& dvl_B, double roll_rad, double pitch_rad, double heading_rad);

  /// Blends a position fix of `sigma_m` (per axis) into the estimate; returns the
  /// innovation's length (m).
  double UpdateFix(const Eigen::Vector2d& fix_ne_m, double sigma_m);

  double north_m() const { return z_(kNorth); }
  double east_m() const { return z_(kEast); }
  double heading_bias_rad() const { return z_(kHeadingBias); }
  double scale_error() const { return z_(kScale); }
  double heading_drift_radps() const { return z_(kHeadingDrift); }
  const Vec& state() const { return z_; }
  const Mat& covariance() const { return P_; }
  /// The corrected horizontal velocity of the last Predict (north, east; m/s).
  const Eigen::Vector2d& velocity_ne_mps() const { return v_ne_; }

 private:
  NavigationFilterOptions options_;
  Vec z_ = Vec::Zero();
  Mat P_ = Mat::Zero();
  Eigen::Vector2d v_ne_ = Eigen::Vector2d::Zero();
};

}  // namespace simauv
