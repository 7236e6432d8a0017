// The statistics of a Monte Carlo study: the normal law's CDF and quantile, sample quantiles
// with their sampling error, rank correlation and the Saltelli/Jansen Sobol estimators.
#pragma once

#include <vector>

namespace simauv::endurance {

/// Phi(x), the standard normal CDF.
double NormalCdf(double x);
/// Phi^-1(p) for p in (0, 1): Acklam's rational approximation refined by one Halley step
/// (relative error below 1e-13); -inf / +inf at 0 / 1.
double NormalQuantile(double p);

/// The sample quantile at probability alpha of sorted finite-or-infinite values (linear
/// interpolation between order statistics, Hyndman-Fan type 7).  NaN for no values.
double SortedQuantile(const std::vector<double>& sorted, double alpha);

/// The standard error of that quantile, sqrt(alpha (1 - alpha) / N) / f(q), the density f at
/// q by a Gaussian kernel with Silverman's bandwidth over the finite values.  NaN when the
/// quantile is not finite or the values do not spread.
double QuantileError(const std::vector<double>& sorted, double alpha);

/// Spearman's rank correlation (average ranks for ties); 0 when either series is constant.
double Spearman(const std::vector<double>& x, const std::vector<double>& y);

/// A Sobol index with its standard error (the error of the mean of the estimator's terms over
/// the variance, which is taken as known).
struct SobolEstimate {
  double value = 0, error = 0;
};

/// First-order index of a factor from Saltelli's matrices (Saltelli et al. 2010, Comput. Phys.
/// Commun. 181:259, eq. (b) of table 2): S = mean(f_B (f_ABi - f_A)) / Var, Var the variance of
/// f_A and f_B pooled.  f_A, f_B, f_ABi of equal size N >= 2.
SobolEstimate SobolFirstOrder(
    const std::vector<double>& f_A, const std::vector<double>& f_B, const std::vector<double>& f_ABi);
/// Total index by Jansen's estimator (same paper, table 2 (f)): mean((f_A - f_ABi)^2) / (2 Var).
SobolEstimate SobolTotal(
    const std::vector<double>& f_A, const std::vector<double>& f_B, const std::vector<double>& f_ABi);

}  // namespace simauv::endurance
