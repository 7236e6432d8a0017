// What the residuals of a time-series fit still say: per-channel bias against speed, rpm,
// depth and heading across runs, and whiteness (lag-1 autocorrelation, Ljung-Box).
#pragma once

#include <string>
#include <vector>

#include "identify/log_fit.h"

namespace simauv::identify {

/// How a channel's per-run bias varies with one run property, across runs.
struct BiasTrend {
  std::string regressor;  ///< "speed", "1/u^2", "rpm", "depth", "heading"
  std::string unit;       ///< of the slope, in file units per unit of the regressor
  bool fitted = false;    ///< false: too few runs, no spread in the regressor, or refused
  std::string refused;    ///< why the trend is not fitted when the runs cannot determine it
  double slope = 0;       ///< bias per unit of the regressor (heading: the amplitude of cos/sin)
  double sigma = 0;       ///< its standard error from the scatter about the fit
  double phase_deg = 0;   ///< heading only: the heading of the largest positive bias
  double r2 = 0;          ///< share of the bias variance across runs it explains
  double change =
      0;  ///< the bias change it implies across the runs (slope x spread; heading: 2 x amplitude)
  /// |slope| / sigma above the threshold with at least one residual degree of freedom, and a
  /// change across the runs that matters against the channel's noise: worth a look.
  bool significant = false;
};

/// One channel's residuals over every run (file units: deg, m, m/s).
struct ChannelResiduals {
  int channel = 0;
  long n = 0;
  double bias = 0, rms = 0;
  double rho1 = 0;         ///< pooled lag-1 autocorrelation
  int lags = 0;            ///< Ljung-Box lags h (per run)
  double ljung_box_q = 0;  ///< summed over runs
  int dof = 0;             ///< h per run, summed
  double q_critical = 0;   ///< the chi-square 95 % point for dof
  bool white = false;      ///< Q below the critical value
  std::vector<BiasTrend> trends;

  // The honest ending (issue 11): is what is left noise?
  /// Model-free noise estimate (file units): sigma of an AR(1) noise fitted to the residual's
  /// variogram at short lags, D_k = 2 sigma^2 (1 - phi^k) + c k^2 (the c k^2 term takes a
  /// misfit that is smooth over the lags), so the noise is not the misfit itself.
  double noise = 0;
  double noise_phi = 0;  ///< its AR(1) coefficient per sample
  /// Ljung-Box on the innovations e_t - phi e_(t-1): white if the residual is that noise.
  double innovation_q = 0, innovation_q95 = 0;
  bool innovations_white = false;
  double period_s = 0, period_amplitude = 0;  ///< strongest periodic component of the residual
  bool unexplained = false;                   ///< RMS well above the noise, or not white and above it
  std::string statement;                      ///< "an unexplained residual remains in pitch: RMS ..."
};

struct ResidualAnalysis {
  int runs = 0;
  std::vector<ChannelResiduals> channels;  ///< the logged channels, in Channel order
  std::vector<std::string> unexplained;    ///< the channels' statements, for the report's top
};

/// Model-free noise of a residual: AR(1) sigma and phi from the variogram at lags 1..lags of
/// each series (pooled), with a c k^2 term for a smooth misfit.  {0, 0} for too few samples.
std::pair<double, double> VariogramNoise(const std::vector<std::vector<double>>& series, int lags);
/// The pooled variogram D_k = mean (x_j - x_(j-k))^2, k = 0..lags (D_0 = 0); empty for too
/// few samples.  VariogramNoise = VariogramNoiseOf(Variogram(series, lags)).
std::vector<double> Variogram(const std::vector<std::vector<double>>& series, int lags);
/// The AR(1) noise fit of VariogramNoise to a variogram already formed (e.g. one with a
/// known part taken out: the log fit's input-noise response).
std::pair<double, double> VariogramNoiseOf(const std::vector<double>& D);

struct ResidualAnalysisOptions {
  int ljung_box_lags = 20;
  double significance = 3.0;  ///< |slope| / sigma for BiasTrend::significant
  /// ... and the change across runs at least this fraction of the channel's noise sigma
  /// (LogFitResult::sigma): a trend of 1e-10 m in a position channel fitted to its
  /// segment starts is not one.
  double min_change_of_noise = 0.2;
  int variogram_lags = 10;        ///< lags of the noise estimate
  double max_rms_of_noise = 1.5;  ///< RMS above this many noise sigmas: unexplained
  /// ... or above this many with innovations that are not white: unexplained.
  double nonwhite_rms_of_noise = 1.3;
  /// Trends: a regressor whose correlation with an earlier one across the runs is beyond this
  /// is refused (the runs cannot tell the two apart).
  double max_regressor_correlation = 0.99;
  /// Heading sinusoid: refused when the smallest singular value of the run-weighted,
  /// column-normalised [1, cos psi, sin psi] design is below this fraction of the largest.
  double min_heading_design = 0.15;
};

/// Analyses the residuals of `fit` (LogFitResult::residuals and ::run_stats).  NaN samples
/// (dropped at segment ends) are skipped; a run shorter than the lag count is left out of
/// the whiteness test.  Trends are weighted least squares of the run biases on
/// [1, x] (heading: [1, cos psi, sin psi]) over the runs' mean speed, 1/u^2, rpm and depth.
ResidualAnalysis AnalyseResiduals(const LogFitResult& fit, const ResidualAnalysisOptions& options = {});

/// The upper 95 % point of chi-square with `dof` degrees of freedom (Wilson-Hilferty
/// approximation, relative error below 0.5 % for dof >= 5).
double ChiSquare95(int dof);

}  // namespace simauv::identify
