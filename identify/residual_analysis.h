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
  bool fitted = false;    ///< false: too few runs or no spread in the regressor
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
};

struct ResidualAnalysis {
  int runs = 0;
  std::vector<ChannelResiduals> channels;  ///< the logged channels, in Channel order
};

struct ResidualAnalysisOptions {
  int ljung_box_lags = 20;
  double significance = 3.0;  ///< |slope| / sigma for BiasTrend::significant
  /// ... and the change across runs at least this fraction of the channel's noise sigma
  /// (LogFitResult::sigma): a trend of 1e-10 m in a position channel fitted to its
  /// segment starts is not one.
  double min_change_of_noise = 0.2;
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
