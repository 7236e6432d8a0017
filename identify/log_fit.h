// Prediction-error fit of time-series logs: free-start segments, Jets through a fixed-step
// RK4 of StateDerivative with the logged plane angles and rpm as inputs (identify/README.md).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/vehicle.h"
#include "identify/fit_statistics.h"
#include "identify/parameter_registry.h"
#include "identify/trials_data.h"

namespace simauv::identify {

/// Settings of the time-series fit.
struct LogFitOptions {
  double segment_s = 30;    ///< length of each free-start segment
  double rk4_step_s = 0.5;  ///< RK4 step (rounded to a whole number of log samples)
  /// Channel noise sigmas (SI); <= 0 means estimate from the residuals.
  std::array<double, kNumLogChannels> sigma{};
  int sigma_passes = 2;  ///< fits with re-estimated sigmas
  bool robust = false;   ///< Huber loss by iteratively reweighted least squares
  double huber_k = 2.0;  ///< Huber threshold, sigmas
  int irls_passes = 3;
  int max_iterations = 40;
  int num_threads = 2;
  IdentifiabilityOptions identifiability;
  /// Errors in the inputs (issue 11): the logged plane angles and rpm carry sensor noise the
  /// fit flies as exact.  Each fit propagates it into `sigma_propagated` by this many seeded
  /// draws of the input noise per segment (0: not propagated).
  int input_noise_draws = 8;
  /// Input noise sigmas (rev/min; rad, every plane); < 0: estimated model-free from the
  /// logged inputs (`EstimateInputNoise`); 0: the inputs are exact.
  double rpm_noise = -1, plane_noise_rad = -1;

  bool IsValid(std::string* why) const;
};

/// Default sigma of each channel before it is estimated (SI): a starting weight only.
std::array<double, kNumLogChannels> DefaultChannelSigma();

/// Model-free white-noise sigma of the logged inputs (SI: rev/min, rad per plane): the
/// high-frequency part, 1.4826 MAD(second differences) / sqrt(6) pooled over the runs (a
/// smooth signal's second difference is near zero; white noise's has variance 6 sigma^2).
struct InputNoise {
  double rpm = 0;
  std::vector<double> plane_rad;  ///< per plane of LoggedRun::plane_rad
};
InputNoise EstimateInputNoise(const std::vector<LoggedRun>& runs);

/// Error statistics of one channel (SI): residual = predicted - measured.
struct ChannelStats {
  long n = 0;
  double rms = 0, bias = 0;
};

/// One run's residuals, per channel, at its samples (SI, predicted - measured); empty for
/// channels not logged; samples dropped at segment ends are NaN.
struct RunResiduals {
  std::string label;
  std::vector<double> t_s;
  std::array<std::vector<double>, kNumLogChannels> r;
  double mean_stw_mps = 0, mean_rpm = 0, mean_depth_m = 0, mean_heading_rad = 0;
};

/// A fitted parameter in file units.
struct FittedParameter {
  std::string label, unit;
  /// sigma: white noise (S^-1); sigma_inflated: what the search, the report and the
  /// corrected folder use: the larger of sigma sqrt(N / N_eff) (the pooled lag-1 inflation)
  /// and sigma_propagated (when computed); sigma_sandwich: S^-1 M S^-1 with each
  /// channel's residual an AR(1) of its own lag-1 autocorrelation (reported beside it).
  /// sigma_propagated: S^-1 (M_out + M_in + P) S^-1 with M_out the output noise as each
  /// channel's model-free AR(1) (the residual's variogram, VariogramNoise), M_in the logged
  /// inputs' noise propagated through the model along the fit (seeded draws, the segment
  /// states and parameters held), P the priors' information (identify/README.md §2); 0 when
  /// not computed (LogFitOptions::input_noise_draws 0, or a score evaluation).
  double initial = 0, value = 0, sigma = 0, sigma_inflated = 0, sigma_sandwich = 0;
  double sigma_propagated = 0;
  std::optional<Prior> prior;
  bool at_bound = false;  ///< stopped at its physical range (ParameterDef::lower/upper): not identified
};

/// Warm start of a fit: the solver variables and every segment's start state.
struct LogFitState {
  std::vector<double> s;
  std::vector<std::array<double, 12>> segment_x0;
};

struct LogFitResult {
  bool ok = false;
  /// false: the solver stopped at its iteration (or time) limit, not at a tolerance: the
  /// estimates are usable but not a minimum (a warning in report.md, JSON and exit status).
  bool converged = true;
  std::string message;  ///< Ceres' termination or the failure
  int iterations = 0;
  double wall_s = 0;
  std::vector<ParameterDef> defs;
  LogFitState state;
  std::vector<FittedParameter> parameters;
  Identifiability identifiability;
  std::array<double, kNumLogChannels> sigma{};                       ///< used (SI)
  std::array<ChannelStats, kNumLogChannels> stats{};                 ///< per channel, at the solution
  std::vector<std::array<ChannelStats, kNumLogChannels>> run_stats;  ///< per run and channel
  std::vector<RunResiduals> residuals;
  double chi2 = 0;  ///< whitened, without priors
  long n_residuals = 0;
  double rho1 = 0, n_eff = 0;  ///< pooled lag-1 autocorrelation and effective sample size
  std::array<double, kNumLogChannels> chi2_channel{}, rho1_channel{};  ///< per channel
  std::array<long, kNumLogChannels> n_channel{};
  /// Model-free output noise of each channel at the solution (SI; AR(1) sigma and phi from
  /// the residual's variogram): the output part of sigma_propagated.
  std::array<double, kNumLogChannels> noise_channel{}, noise_phi_channel{};
  InputNoise input_noise;  ///< the input noise propagated (given or estimated)
  int segments = 0;
  long dropped_samples = 0;
  /// Each run's share of the reduced information at the solution (indexed by the problem's
  /// run, over `defs`, priors left out): what `Score(defs, state, {}, sigma, {r}, false)`
  /// returns, kept from the fit's own Jacobian.  Empty when `defs` is, when a parameter was
  /// held, or when only some runs were fitted.
  std::vector<ReducedInformation> run_information;
  ReducedInformation information;  ///< the total, with the priors (Score(defs, state, {}, sigma))
};

/// The time-series problem: segments built once from the runs; fits with any parameter set.
class LogProblem {
 public:
  /// @throws std::invalid_argument for invalid options or runs too short for one segment
  LogProblem(const Vehicle& vehicle, const Environment& environment, std::vector<LoggedRun> runs,
      LogFitOptions options);
  ~LogProblem();
  LogProblem(const LogProblem&) = delete;
  LogProblem& operator=(const LogProblem&) = delete;

  const std::vector<LoggedRun>& runs() const;
  const LogFitOptions& options() const;
  const Vehicle& vehicle() const;

  /// Expands per-run parameters into one per run (labels name the run).
  std::vector<ParameterDef> Expand(const std::vector<ParameterDef>& defs) const;

  /// Fits the segment states and the free parameters with fixed channel sigmas.
  /// `runs_used` (empty: all) restricts the data; parameters listed in `held` keep their value
  /// in `start.s`; per-run parameters of unused runs are held too.  `start` may be empty (zero
  /// s, states from the log).  Numerical failure is in the result.
  LogFitResult Fit(const std::vector<ParameterDef>& defs, const LogFitState* start,
      const std::array<double, kNumLogChannels>& sigma, const std::vector<int>& runs_used = {},
      const std::vector<bool>& held = {}) const;

  /// Fit with sigma estimation (the options' passes) and the robust option, from the
  /// reference values: what `simauv identify` runs.  `before` receives the fit of the segment
  /// states alone with every parameter at its reference value (may be null).
  LogFitResult FitWithNoise(const std::vector<ParameterDef>& defs, LogFitResult* before = nullptr) const;

  /// Score test at `at` (a fit of `defs`): for candidate parameters `extra` (held at
  /// reference, s = 0), the reduced information and gradient over [defs, extra] with the
  /// segment states eliminated.
  /// `runs_used` (empty: all) restricts the data (per-run parameters of other runs get zero
  /// rows and columns); `with_priors` false leaves the priors' information out (one run's
  /// share of the data, for the approximate leave-one-run-out of effects.cc).
  ReducedInformation Score(const std::vector<ParameterDef>& defs, const LogFitState& at,
      const std::vector<ParameterDef>& extra, const std::array<double, kNumLogChannels>& sigma,
      const std::vector<int>& runs_used = {}, bool with_priors = true) const;

  struct Impl;  ///< opaque: segments and data (log_fit.cc)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace simauv::identify
