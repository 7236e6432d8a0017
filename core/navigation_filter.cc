// The dead-reckoning EKF: Euler prediction with its Jacobian, position fixes in Joseph form.
#include "core/navigation_filter.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace simauv {

NavigationFilter::NavigationFilter(const NavigationFilterOptions& o, double north_m, double east_m)
    : options_(o) {
  if (!(o.initial_position_m > 0) || !(o.initial_heading_bias_rad >= 0) ||
      !(o.initial_scale_error >= 0) || !(o.velocity_noise_mps >= 0) ||
      !(o.heading_walk_rad_per_sqrt_s >= 0) || !(o.heading_drift_radps >= 0))
    throw std::invalid_argument(
        "navigation filter: the initial position sigma must be positive and the other sigmas >= 0");
  z_(kNorth) = north_m;
  z_(kEast) = east_m;
  P_(kNorth, kNorth) = P_(kEast, kEast) = o.initial_position_m * o.initial_position_m;
  P_(kHeadingBias, kHeadingBias) = o.initial_heading_bias_rad * o.initial_heading_bias_rad;
  P_(kScale, kScale) = o.initial_scale_error * o.initial_scale_error;
  P_(kHeadingDrift, kHeadingDrift) = o.heading_drift_radps * o.heading_drift_radps;
}

void NavigationFilter::Predict(
    double dt, const Eigen::Vector3d& dvl_B, double roll_rad, double pitch_rad, double heading_rad) {
  // The DVL velocity levelled (Ry(theta) Rx(phi)), then turned by the corrected heading.
  const double cr = std::cos(roll_rad), sr = std::sin(roll_rad);
  const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  const double vy = cr * dvl_B(1) - sr * dvl_B(2);
  const double vz = sr * dvl_B(1) + cr * dvl_B(2);
  const double a = cp * dvl_B(0) + sp * vz;  // forward, level
  const double c = vy;                       // starboard, level
  const double psi = heading_rad - z_(kHeadingBias);
  const double k1 = 1.0 + z_(kScale);
  const double cs = std::cos(psi), sn = std::sin(psi);
  v_ne_ = Eigen::Vector2d(cs * a - sn * c, sn * a + cs * c) / k1;
  if (!(dt > 0)) return;

  z_(kNorth) += dt * v_ne_(0);
  z_(kEast) += dt * v_ne_(1);
  z_(kHeadingBias) += dt * z_(kHeadingDrift);
  Mat F = Mat::Identity();
  F(kNorth, kHeadingBias) = dt * v_ne_(1);  // d vN / d b = vE
  F(kEast, kHeadingBias) = -dt * v_ne_(0);  // d vE / d b = -vN
  F(kNorth, kScale) = -dt * v_ne_(0) / k1;
  F(kEast, kScale) = -dt * v_ne_(1) / k1;
  F(kHeadingBias, kHeadingDrift) = dt;
  Mat Q = Mat::Zero();
  const double sv = options_.velocity_noise_mps * dt;
  Q(kNorth, kNorth) = Q(kEast, kEast) = sv * sv;
  Q(kHeadingBias, kHeadingBias) =
      options_.heading_walk_rad_per_sqrt_s * options_.heading_walk_rad_per_sqrt_s * dt;
  P_ = F * P_ * F.transpose() + Q;
}

double NavigationFilter::UpdateFix(const Eigen::Vector2d& fix_ne_m, double sigma_m) {
  Eigen::Matrix<double, 2, kSize> H = Eigen::Matrix<double, 2, kSize>::Zero();
  H(0, kNorth) = H(1, kEast) = 1.0;
  const Eigen::Vector2d y = fix_ne_m - z_.head<2>();
  const Eigen::Matrix2d Rm = Eigen::Matrix2d::Identity() * sigma_m * sigma_m;
  const Eigen::Matrix2d S = H * P_ * H.transpose() + Rm;
  const Eigen::Matrix<double, kSize, 2> K = P_ * H.transpose() * S.inverse();
  z_ += K * y;
  const Mat IKH = Mat::Identity() - K * H;
  P_ = IKH * P_ * IKH.transpose() + K * Rm * K.transpose();
  return y.norm();
}

}  // namespace simauv
