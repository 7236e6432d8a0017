// Inverse dynamics along a logged trajectory: the force and moment the model is missing,
// per degree of freedom, from the measured (Savitzky-Golay smoothed and differentiated)
// motion.  identify/README.md, "Residual to physics".
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/dynamics.h"
#include "core/vehicle.h"
#include "identify/parameter_registry.h"
#include "identify/trials_data.h"

namespace simauv::identify {

struct InverseDynamicsOptions {
  double window_s = 3.0;    ///< Savitzky-Golay window (centred), s
  int poly_order = 2;       ///< local polynomial order (2: value and slope of a parabola)
  double interval_s = 1.0;  ///< spacing of the evaluation points, s (>= the log's interval)

  bool IsValid(std::string* why) const;
};

/// One evaluation point of one run: the smoothed state and inputs, and nu_dot measured.
struct InverseSample {
  int run = 0;
  double t_s = 0;
  StateVector<double> x;  ///< smoothed: nu, depth, attitude (yaw 0), planes, shaft, tanks
  ActuatorCommand cmd;    ///< payload as logged (or the vehicle's)
  Vec6T<double> nu_dot;   ///< d/dt of the smoothed body velocities
};

/// The samples of every run (independent of the vehicle's parameters).
struct InverseData {
  std::vector<InverseSample> samples;
  std::vector<std::string> run_labels;
  std::string skipped;  ///< non-empty: why no sample could be made (a channel not logged)
};

/// Smooths and differentiates the logged body velocities, rates, roll, pitch, depth and the
/// inputs at points `interval_s` apart; roll and pitch are corrected by `sensors` (measured =
/// true + offset).  Needs u v w p q r roll pitch depth logged; otherwise `skipped` says which.
/// @throws std::invalid_argument for invalid options
InverseData SmoothTrajectory(const std::vector<LoggedRun>& runs, const Vehicle& vehicle,
    const SensorOffsets<double>& sensors, const InverseDynamicsOptions& options);

/// Residual wrench [X Y Z K M N] (N, N m) at one sample: M nu_dot_measured - tau(x, u), with
/// M = M_RB + M_A and tau every force of core's StateDerivative (so that M^-1 tau is its
/// acceleration).  Zero when the vehicle explains the motion.
Vec6T<double> ResidualWrench(const Vehicle& vehicle, const InverseSample& s);

}  // namespace simauv::identify
