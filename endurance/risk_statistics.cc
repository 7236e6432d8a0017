// The statistics of a Monte Carlo study.
#include "endurance/risk_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace simauv::endurance {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

double Mean(const std::vector<double>& x) {
  return x.empty() ? kNaN : std::accumulate(x.begin(), x.end(), 0.0) / x.size();
}

// Mean and standard error of the mean of a series of estimator terms.
SobolEstimate MeanAndError(const std::vector<double>& terms, double variance) {
  const double n = static_cast<double>(terms.size());
  const double m = Mean(terms);
  double ss = 0;
  for (double t : terms) ss += (t - m) * (t - m);
  const double se = n > 1 ? std::sqrt(ss / (n - 1) / n) : kNaN;
  if (!(variance > 0)) return {0, kNaN};
  return {m / variance, se / variance};
}

double PooledVariance(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size() + b.size());
  double s = 0;
  for (double x : a) s += x;
  for (double x : b) s += x;
  const double m = s / n;
  double ss = 0;
  for (double x : a) ss += (x - m) * (x - m);
  for (double x : b) ss += (x - m) * (x - m);
  return n > 1 ? ss / (n - 1) : 0;
}

std::vector<double> Ranks(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(
      order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> rank(n);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && x[order[j + 1]] == x[order[i]]) ++j;
    const double r = 0.5 * (static_cast<double>(i) + static_cast<double>(j)) + 1;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = r;
    i = j + 1;
  }
  return rank;
}

}  // namespace

double NormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double NormalQuantile(double p) {
  if (!(p > 0)) return -std::numeric_limits<double>::infinity();
  if (!(p < 1)) return std::numeric_limits<double>::infinity();
  // Acklam's coefficients.
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
      1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
      6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
      -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
  static const double d[] = {
      7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  double x = 0;
  if (p < kLow || p > 1 - kLow) {
    const double q = std::sqrt(-2 * std::log(p < kLow ? p : 1 - p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    if (p > 1 - kLow) x = -x;
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  // One Halley step on Phi(x) - p.
  const double e = NormalCdf(x) - p;
  const double u = e * std::sqrt(2 * kPi) * std::exp(0.5 * x * x);
  return x - u / (1 + 0.5 * x * u);
}

double SortedQuantile(const std::vector<double>& sorted, double alpha) {
  if (sorted.empty()) return kNaN;
  const double h = (static_cast<double>(sorted.size()) - 1) * alpha;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  if (sorted[lo] == sorted[hi] || h == static_cast<double>(lo)) return sorted[lo];
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

double QuantileError(const std::vector<double>& sorted, double alpha) {
  const double q = SortedQuantile(sorted, alpha);
  if (!std::isfinite(q)) return kNaN;
  std::vector<double> finite;
  for (double x : sorted)
    if (std::isfinite(x)) finite.push_back(x);
  const double n = static_cast<double>(finite.size());
  if (n < 2) return kNaN;
  const double m = Mean(finite);
  double ss = 0;
  for (double x : finite) ss += (x - m) * (x - m);
  const double sd = std::sqrt(ss / (n - 1));
  const double iqr = SortedQuantile(finite, 0.75) - SortedQuantile(finite, 0.25);
  const double spread = iqr > 0 ? std::min(sd, iqr / 1.349) : sd;
  if (!(spread > 0)) return kNaN;
  const double h = 0.9 * spread * std::pow(n, -0.2);  // Silverman's rule of thumb
  double f = 0;
  for (double x : finite) {
    const double z = (q - x) / h;
    f += std::exp(-0.5 * z * z);
  }
  // Density of all values (the non-finite ones carry no density), at q.
  f /= static_cast<double>(sorted.size()) * h * std::sqrt(2 * kPi);
  if (!(f > 0)) return kNaN;
  return std::sqrt(alpha * (1 - alpha) / static_cast<double>(sorted.size())) / f;
}

double Spearman(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) return 0;
  const std::vector<double> rx = Ranks(x), ry = Ranks(y);
  const double mx = Mean(rx), my = Mean(ry);
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mx) * (ry[i] - my);
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0;
}

SobolEstimate SobolFirstOrder(
    const std::vector<double>& f_A, const std::vector<double>& f_B, const std::vector<double>& f_ABi) {
  // Centred on the pooled mean: the estimator is unbiased either way, but f_B's mean would
  // multiply the noise of the difference (a range of 500 km spread by 20 km).
  const double m =
      (std::accumulate(f_A.begin(), f_A.end(), 0.0) + std::accumulate(f_B.begin(), f_B.end(), 0.0)) /
      static_cast<double>(f_A.size() + f_B.size());
  std::vector<double> terms(f_A.size());
  for (std::size_t j = 0; j < f_A.size(); ++j) terms[j] = (f_B[j] - m) * (f_ABi[j] - f_A[j]);
  return MeanAndError(terms, PooledVariance(f_A, f_B));
}

SobolEstimate SobolTotal(
    const std::vector<double>& f_A, const std::vector<double>& f_B, const std::vector<double>& f_ABi) {
  std::vector<double> terms(f_A.size());
  for (std::size_t j = 0; j < f_A.size(); ++j)
    terms[j] = 0.5 * (f_A[j] - f_ABi[j]) * (f_A[j] - f_ABi[j]);
  return MeanAndError(terms, PooledVariance(f_A, f_B));
}

}  // namespace simauv::endurance
