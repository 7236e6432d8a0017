// Identifiability and covariance from a whitened Jacobian: Schur complement onto the shared
// parameters, equilibrated eigen-analysis, correlations, near-null directions.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace simauv::identify {

/// The information about the shared parameters with the nuisance states eliminated.
struct ReducedInformation {
  Eigen::MatrixXd S;  ///< Schur complement of J'J onto the parameters (whitened units of s)
  Eigen::VectorXd g;  ///< reduced gradient J' r onto the parameters
};

/// Thresholds of the identifiability warning.
struct IdentifiabilityOptions {
  /// Warn when cond(J) of the column-equilibrated reduced Jacobian exceeds this (cond(S) is its
  /// square): correlations beyond about 0.9998.
  double max_condition = 1e2;
  /// Warn when a correlation exceeds this in magnitude.
  double max_correlation = 0.99;
  /// Directions with eigenvalue / largest below this are null (sigma unbounded).
  double null_ratio = 1e-12;
};

/// Results of the analysis of S, in the solver variables s and in file units via `scale`.
struct Identifiability {
  Eigen::MatrixXd covariance;  ///< of s: pseudo-inverse of S
  Eigen::MatrixXd correlation;
  Eigen::VectorXd sigma;                     ///< sqrt(diag(covariance)); +inf on null directions
  Eigen::VectorXd equilibrated_eigenvalues;  ///< ascending
  double condition_number = 1;        ///< cond(J) = sqrt(lambda_max / lambda_min) after equilibration
  Eigen::VectorXd weakest_direction;  ///< eigenvector of the smallest eigenvalue (equilibrated)
  std::string weakest_combination;    ///< "0.71 Xuu + 0.70 pitch_ratio"
  std::vector<std::string> warnings;
  bool warned = false;
};

/// Analyses S for parameters named `names`.
Identifiability AnalyseInformation(const Eigen::MatrixXd& S, const std::vector<std::string>& names,
    const IdentifiabilityOptions& options = {});

/// Lag-1 autocorrelation pooled over series (each series a contiguous vector of residuals).
double PooledLag1(const std::vector<std::vector<double>>& series);

/// Autocorrelation of one series at lags 0..max_lag.
std::vector<double> Autocorrelation(const std::vector<double>& x, int max_lag);

/// Ljung-Box Q over lags 1..h of a series of length n with autocorrelations acf (acf[0] = 1).
double LjungBox(const std::vector<double>& acf, std::size_t n, int h);

/// Effective sample size N (1 - rho1) / (1 + rho1), at least 1 and at most N.
double EffectiveSampleSize(double n, double rho1);

/// BIC with an effective sample size: n_eff ln(chi2 / n) + k ln(n_eff).
double Bic(double chi2, double n, double n_eff, int k);

}  // namespace simauv::identify
