// Identification from manoeuvre metrics: quantities the paper does not publish (control
// gains and set-point limits, bow-plane effectiveness, fore/aft trim, net weight) fitted to
// Table 2's dive-and-climb metrics by flying the closed-loop manoeuvre, and the
// cross-validation protocol that decides which of them to keep.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/manoeuvre_metrics.h"
#include "core/mission.h"
#include "core/vehicle.h"
#include "identify/fit_statistics.h"
#include "identify/parameter_registry.h"

namespace simauv::identify {

/// Table 2's six quantities of one dive and climb, in this order (SI: m/s, rad).
enum ManoeuvreMetric {
  kDiveRate = 0,
  kClimbRate,
  kDiveTrajectory,
  kClimbTrajectory,
  kMaxDivePitch,
  kMaxClimbPitch,
  kNumManoeuvreMetrics
};
using MetricVector = std::array<double, kNumManoeuvreMetrics>;

/// "dive_rate", "climb_rate", ...: the metric's key in files.
const char* ManoeuvreMetricKey(int metric);

/// The metrics of an analysis in the order above.
MetricVector ToMetricVector(const DiveClimbMetrics& m);

/// One measured manoeuvre: the mission flown (the trial's conditions) and Table 2's figures.
struct ManoeuvreCase {
  std::string label;  ///< "1.5 m/s"
  MissionSpec spec;
  DiveClimbRequest request;  ///< the orders and crossing depths
  MetricVector measured{};   ///< SI
};

/// The quantities the fit refits are names of the parameter registry
/// (identify/parameter_registry.h): the control computer's `control.*` rows of the quantity
/// table (`control.feedback.bowplane.depth`, `control.pitch_correction_deg`,
/// `control.virtual_limit_deg`, `control.set_point_limits.depth_rate_mps`, ...) and every
/// vehicle quantity or effect (`net_weight_kg`, `cg_x`, `bow.effectiveness`, ...).

/// A quantity of the manoeuvre fit: a registry parameter, or a control-computer one.
/// Internal value = reference + scale * s; file value = internal * file_factor.
struct ManoeuvreParameter {
  std::string name;
  bool control = false;  ///< a control.yaml quantity (def.kind == kControl)
  ParameterDef def;      ///< the registry's definition, with the manoeuvre's scale and bounds
};

/// Resolves `name` for the vehicle and gains; scales are chosen for the manoeuvre (a unit of
/// s moves a metric by a visible amount: 10 % of a gain, 10 kg, 5 mm of cg).
/// @throws std::invalid_argument for an unknown name
ManoeuvreParameter ResolveManoeuvreParameter(
    const std::string& name, const Vehicle& vehicle, const ControllerGains& gains);

/// The vehicle and gains with parameter values s (dimensionless) written in.
void ApplyManoeuvreParameters(const std::vector<ManoeuvreParameter>& params,
    const std::vector<double>& s, Vehicle* vehicle, ControllerGains* gains, Environment* env);

/// The metrics of `c` flown by `vehicle` with `gains` (the mission's environment from `env`).
/// ok = false (with the message) when the run fails or the depths are never crossed.
struct ManoeuvrePrediction {
  bool ok = false;
  std::string message;
  MetricVector metrics{};
};
ManoeuvrePrediction PredictManoeuvre(const Vehicle& vehicle, const ControllerGains& gains,
    const ManoeuvreCase& c, const Environment& env);

/// Measurement sigmas of Table 2's figures (the paper gives none: assumptions, stated).
struct ManoeuvreSigmas {
  double rate_mps = 0.01;          ///< the table's last digit
  double trajectory_rad = 0.0052;  ///< 0.3 deg
  double pitch_rad = 0.0087;       ///< 0.5 deg: the pitches are given to half a degree
  double Of(int metric) const;
};

struct ManoeuvreFitOptions {
  ManoeuvreSigmas sigmas;
  int max_iterations = 15;
  double fd_step = 0.02;             ///< forward-difference step in s
  double function_tolerance = 1e-4;  ///< relative cost change that ends the fit
  double step_tolerance = 1e-3;      ///< largest |change of s| that ends the fit
  /// Cross-validation: a candidate is kept only if it lowers the mean held-out RMS by at
  /// least this fraction (a candidate with no effect moves it by the fits' path alone).
  double min_relative_improvement = 0.02;
  /// ... and by at least this much in measurement sigmas: once the held-out error is well
  /// inside the noise, a relative gain on it is the integrator's rounding, not evidence.
  double min_absolute_improvement = 0.05;
  IdentifiabilityOptions identifiability;
  bool IsValid(std::string* why) const;
};

/// A fit of parameters to the metrics of some cases (Levenberg-Marquardt, forward-difference
/// Jacobian of the flown metrics, values kept inside each parameter's bounds).
struct ManoeuvreFit {
  bool ok = false;         ///< false: the start or every step failed to fly
  bool converged = false;  ///< false: stopped at the iteration limit (message says)
  std::string message;
  std::vector<std::string> names;
  std::vector<double> s;      ///< solver variables
  std::vector<double> value;  ///< file units
  std::vector<double> sigma;  ///< file units, from the measurement sigmas
  std::vector<std::string> units;
  std::vector<bool> at_bound;
  Identifiability identifiability;  ///< correlations, condition number, warnings
  double chi2_start = 0, chi2 = 0;  ///< sum of squared normalised residuals
  int iterations = 0, flights = 0;
};

ManoeuvreFit FitManoeuvres(const Vehicle& vehicle, const ControllerGains& gains,
    const std::vector<ManoeuvreParameter>& params, const std::vector<ManoeuvreCase>& cases,
    const ManoeuvreFitOptions& options = {});

/// One fold of the cross-validation: fitted on one case, predicting every case.
struct ManoeuvreFold {
  int train = -1;
  ManoeuvreFit fit;
  std::vector<ManoeuvrePrediction> predicted;  ///< per case (the trained one too)
  double held_out_rms = 0;                     ///< RMS of the normalised residuals over the other cases
};

/// One step of the forward selection: a candidate tried with the kept set.
struct SelectionStep {
  int round = 0;
  std::string candidate;
  double held_out_rms = 0;  ///< mean over the folds
  bool kept = false;
  std::string note;
  /// The candidate's value and sigma (file units) in each fold, trained on case k.
  std::vector<double> fold_value, fold_sigma;
};

/// The cross-validated manoeuvre identification (identify/README.md, s6).
struct ManoeuvreCrossValidation {
  bool ok = false;
  std::string message;
  std::vector<std::string> labels;  ///< per case
  std::vector<MetricVector> measured;
  std::vector<ManoeuvrePrediction> baseline;  ///< the vehicle and gains as given
  double baseline_held_out_rms = 0;
  std::vector<std::string> kept;     ///< the parameters that lowered the held-out error
  std::vector<ManoeuvreFold> folds;  ///< with the kept set (empty when none was kept)
  double held_out_rms = 0;           ///< mean over the folds of the kept set (= baseline when none)
  std::vector<SelectionStep> steps;
  /// Per case, the mean prediction of the folds that held it out (the validation figure).
  std::vector<MetricVector> held_out_prediction;
  int flights = 0;
};

/// Cross-validation over the cases (leave-all-but-one-out: fit on one, predict the others,
/// for each choice), with forward selection over `candidates`: each round adds the
/// candidate that lowers the mean held-out RMS most, by at least min_relative_improvement
/// and min_absolute_improvement; it stops when none does.
/// `on_step` (may be empty) is called after each candidate is tried, for progress.
ManoeuvreCrossValidation CrossValidateManoeuvres(const Vehicle& vehicle, const ControllerGains& gains,
    const std::vector<std::string>& candidates, const std::vector<ManoeuvreCase>& cases,
    const ManoeuvreFitOptions& options = {},
    const std::function<void(const SelectionStep&)>& on_step = {});

}  // namespace simauv::identify
