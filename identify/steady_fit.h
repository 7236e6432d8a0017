// Fit of steady-run tables: each row predicted by core's closed-loop trim (SolveTrim with the
// vehicle's controller), differentiated numerically; see identify/README.md.
#pragma once

#include <string>
#include <vector>

#include "core/controller.h"
#include "core/vehicle.h"
#include "identify/fit_statistics.h"
#include "identify/log_fit.h"
#include "identify/parameter_registry.h"
#include "identify/trials_data.h"

namespace simauv::identify {

struct SteadyFitOptions {
  /// Sigmas used where a row gives none (SI).
  double stw_sigma_mps = 0.04;
  double rpm_sigma = 2.0;
  double pitch_sigma_rad = 0.2 / kDegPerRad;
  double roll_sigma_rad = 0.3 / kDegPerRad;
  double relative_step = 1e-3;  ///< central-difference step, relative (absolute at 0) in s units
  int max_iterations = 50;
  IdentifiabilityOptions identifiability;

  bool IsValid(std::string* why) const;
};

/// The model's steady state for one row.
struct SteadyPrediction {
  bool converged = false;
  std::string message;
  double rpm = 0, pitch_rad = 0, roll_rad = 0, sternplane_rad = 0, bowplane_rad = 0;
};

/// The closed-loop steady state at through-water `stw_mps` with the parameters applied:
/// the vehicle's to the vehicle, the control.yaml ones (kControl) to a copy of `gains`
/// (sensor offsets added to the predicted attitude).
SteadyPrediction PredictSteady(const Vehicle& vehicle, const ControllerGains& gains,
    const std::vector<ParameterDef>& defs, const std::vector<double>& s, double stw_mps,
    const SteadyRun& row);

struct SteadyRowResult {
  std::string label;
  double speed_measured = 0, speed_fitted = 0, speed_sigma = 0;
  double rpm_measured = 0, rpm_before = 0, rpm_after = 0, rpm_sigma = 0;
  bool has_pitch = false, has_roll = false;
  double pitch_measured = 0, pitch_before = 0, pitch_after = 0, pitch_sigma = 0;  ///< rad
  double roll_measured = 0, roll_before = 0, roll_after = 0, roll_sigma = 0;
  double sternplane_after = 0;
  bool sigmas_assumed = false;
};

/// Per-channel error of the steady rows (file units: m/s, rpm, deg).
struct SteadyChannelError {
  std::string channel, unit;
  double rms_before = 0, bias_before = 0, rms_after = 0, bias_after = 0;
  int n = 0;
};

struct SteadyFitResult {
  bool ok = false;
  std::string message;
  int iterations = 0;
  std::vector<ParameterDef> defs;
  std::vector<double> s;
  std::vector<FittedParameter> parameters;
  Identifiability identifiability;
  bool ceres_covariance_ok = false;  ///< sigmas from ceres::Covariance (DENSE_SVD)
  std::vector<SteadyRowResult> rows;
  std::vector<SteadyChannelError> errors;
  double chi2 = 0, chi2_before = 0;
  int n_residuals = 0;
};

/// Fits `defs` to the rows `rows_used` (empty: all) of `runs`; `start` (may be empty) is the
/// starting s.  Invalid options throw std::invalid_argument; a failed trim or solve is in
/// the result.
SteadyFitResult FitSteadyRuns(const Vehicle& vehicle, const ControllerGains& gains,
    const std::vector<SteadyRun>& runs, const std::vector<ParameterDef>& defs,
    const SteadyFitOptions& options, const std::vector<int>& rows_used = {},
    const std::vector<double>& start = {});

/// Chi-square of one row with the parameters held and its speed refit: the held-out error.
double SteadyRowChi2(const Vehicle& vehicle, const ControllerGains& gains, const SteadyRun& row,
    const std::vector<ParameterDef>& defs, const std::vector<double>& s,
    const SteadyFitOptions& options);

}  // namespace simauv::identify
