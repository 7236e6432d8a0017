// Inverse dynamics along a logged trajectory: the force and moment the model is missing,
// per degree of freedom, from the measured motion, in integral form over short windows.
// identify/README.md, "Residual to physics".
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/dynamics.h"
#include "core/vehicle.h"
#include "identify/parameter_registry.h"
#include "identify/trials_data.h"

namespace simauv::identify {

struct InverseDynamicsOptions {
  double window_s = 10.0;          ///< integration window T, s
  double interval_s = 5.0;         ///< spacing of the windows' starts, s
  double endpoint_window_s = 3.0;  ///< Savitzky-Golay window (parabola) of the end velocities, s

  bool IsValid(std::string* why) const;
};

/// One window [t_a, t_b] of one run: the logged states and inputs at its samples and the
/// smoothed change of the body velocities across it.
struct InverseSample {
  int run = 0;
  double t_s = 0;                      ///< centre of the window
  double T = 0;                        ///< t_b - t_a
  Vec6T<double> dnu;                   ///< nu(t_b) - nu(t_a), end points Savitzky-Golay smoothed
  std::vector<StateVector<double>> x;  ///< measured: nu, depth, attitude (yaw 0), planes, shaft, tanks
  std::vector<StateVector<double>> x_pred;  ///< the same from the fit's prediction (if has_pred)
  std::vector<ActuatorCommand> cmd;
  std::vector<double> w;  ///< trapezoid weights over the samples, summing to 1
  bool has_pred = false;
};

/// The windows of every run (independent of the vehicle's parameters).
struct InverseData {
  std::vector<InverseSample> samples;
  std::vector<std::string> run_labels;
  std::string skipped;  ///< non-empty: why no window could be made (a channel not logged)
};

/// Cuts every run into windows of `window_s` starting `interval_s` apart, with the logged u v
/// w p q r, roll and pitch (less `sensors`: measured = true + offset), depth, plane angles,
/// rpm and tank water at each sample; u v w, depth and rpm divided by `sensors`' scale
/// factors (speed log, depth sensor, tachometer: measured = k true).  Needs u v w p q r roll pitch depth logged; otherwise
/// `skipped` says which.
///
/// `predicted` (may be null): the output-error fit's residuals (predicted - measured) of the
/// same runs; then `x_pred` holds the fit's predicted states (has_pred false where a window
/// holds a dropped prediction).  The measured state is noisy, and the noise sits in both the
/// residual and the dictionary columns: plain least squares is then biased towards the large
/// velocity derivatives (errors in variables: the Munk moment times the sway noise reads as a
/// yaw derivative Nv three times the declared on a vehicle with nothing wrong).  The
/// noise-free prediction is the instrument that removes the bias (identify/term_search.cc).
/// @throws std::invalid_argument for invalid options
InverseData SmoothTrajectory(const std::vector<LoggedRun>& runs, const Vehicle& vehicle,
    const SensorOffsets<double>& sensors, const InverseDynamicsOptions& options,
    const std::vector<std::array<std::vector<double>, kNumLogChannels>>* predicted = nullptr);

/// Residual wrench [X Y Z K M N] (N, N m) of one window, the time mean of M nu_dot - tau:
///   M (nu(t_b) - nu(t_a)) / T - sum_k w_k tau(x_k, u_k),
/// with M = M_RB + M_A at the window's middle and tau = M_k nu_dot_model(x_k) every force of
/// core's StateDerivative.  Integral form: no differentiated noise, and both sides average the
/// same interval.  Zero when the vehicle explains the motion.  `predicted`: at x_pred.
Vec6T<double> ResidualWrench(const Vehicle& vehicle, const InverseSample& s, bool predicted = false);

}  // namespace simauv::identify
