// Eigen-analysis of the reduced information, autocorrelation and information criteria.
#include "identify/fit_statistics.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace simauv::identify {

Identifiability AnalyseInformation(
    const Eigen::MatrixXd& S, const std::vector<std::string>& names, const IdentifiabilityOptions& o) {
  Identifiability out;
  const int p = static_cast<int>(S.rows());
  out.covariance = Eigen::MatrixXd::Zero(p, p);
  out.correlation = Eigen::MatrixXd::Identity(p, p);
  out.sigma = Eigen::VectorXd::Constant(p, std::numeric_limits<double>::infinity());
  if (p == 0) return out;
  Eigen::VectorXd d(p);
  for (int i = 0; i < p; ++i) d(i) = S(i, i) > 0 ? 1.0 / std::sqrt(S(i, i)) : 0.0;
  for (int i = 0; i < p; ++i) {
    if (d(i) == 0) {
      out.warnings.push_back(fmt::format(
          "'{}' does not affect any residual: it cannot be identified from these data", names[i]));
      out.warned = true;
    }
  }
  const Eigen::MatrixXd Se = d.asDiagonal() * S * d.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Se);
  const Eigen::VectorXd lam = es.eigenvalues();
  const Eigen::MatrixXd V = es.eigenvectors();
  out.equilibrated_eigenvalues = lam;
  const double lmax = std::max(lam(p - 1), 1e-300);
  out.condition_number = lam(0) > 0 ? std::sqrt(lmax / lam(0)) : std::numeric_limits<double>::infinity();
  out.weakest_direction = V.col(0);
  // Pseudo-inverse over the determined directions, in equilibrated units, then back.
  Eigen::MatrixXd Ce = Eigen::MatrixXd::Zero(p, p);
  std::vector<int> null_dirs;
  for (int k = 0; k < p; ++k) {
    if (lam(k) > o.null_ratio * lmax) {
      Ce += V.col(k) * V.col(k).transpose() / lam(k);
    } else {
      null_dirs.push_back(k);
    }
  }
  out.covariance = d.asDiagonal() * Ce * d.asDiagonal();
  for (int i = 0; i < p; ++i) {
    bool in_null = d(i) == 0;
    for (int k : null_dirs) in_null = in_null || std::abs(V(i, k)) > 1e-3;
    out.sigma(i) = in_null ? std::numeric_limits<double>::infinity()
                           : std::sqrt(std::max(0.0, out.covariance(i, i)));
  }
  for (int i = 0; i < p; ++i)
    for (int j = 0; j < p; ++j) {
      const double den = std::sqrt(out.covariance(i, i) * out.covariance(j, j));
      out.correlation(i, j) = den > 0 ? out.covariance(i, j) / den : (i == j ? 1.0 : 0.0);
    }
  // The weakest combination, in equilibrated parameters (each scaled by its own sigma-free size).
  std::vector<int> order(p);
  for (int i = 0; i < p; ++i) order[i] = i;
  std::sort(
      order.begin(), order.end(), [&](int a, int b) { return std::abs(V(a, 0)) > std::abs(V(b, 0)); });
  std::string combo;
  for (int i : order) {
    if (std::abs(V(i, 0)) < 0.1) break;
    const double c = V(i, 0) * (V(order[0], 0) < 0 ? -1 : 1);
    combo += fmt::format("{}{:.2f} {}", combo.empty() ? (c < 0 ? "-" : "") : (c < 0 ? " - " : " + "),
        std::abs(c), names[i]);
  }
  out.weakest_combination = combo;
  if (p >= 2 && out.condition_number > o.max_condition) {
    out.warned = true;
    out.warnings.push_back(
        fmt::format("near-unidentifiable combination: {} (condition number {:.3g} > {:.0f} after "
                    "equilibration; the data "
                    "fix only the orthogonal combinations: add a prior, fix one of them, or excite the "
                    "vehicle differently)",
            combo, out.condition_number, o.max_condition));
  }
  for (int i = 0; i < p; ++i)
    for (int j = i + 1; j < p; ++j)
      if (std::isfinite(out.correlation(i, j)) && std::abs(out.correlation(i, j)) > o.max_correlation) {
        out.warned = true;
        out.warnings.push_back(fmt::format(
            "'{}' and '{}' are correlated {:+.4f}", names[i], names[j], out.correlation(i, j)));
      }
  return out;
}

double PooledLag1(const std::vector<std::vector<double>>& series) {
  double num = 0, den = 0;
  for (const auto& s : series) {
    if (s.size() < 2) continue;
    double mean = 0;
    for (double x : s) mean += x;
    mean /= static_cast<double>(s.size());
    for (std::size_t k = 0; k < s.size(); ++k) {
      den += (s[k] - mean) * (s[k] - mean);
      if (k + 1 < s.size()) num += (s[k] - mean) * (s[k + 1] - mean);
    }
  }
  return den > 0 ? num / den : 0.0;
}

std::vector<double> Autocorrelation(const std::vector<double>& x, int max_lag) {
  const std::size_t n = x.size();
  std::vector<double> acf(max_lag + 1, 0.0);
  if (n < 2) return acf;
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  double c0 = 0;
  for (double v : x) c0 += (v - mean) * (v - mean);
  if (c0 <= 0) return acf;
  for (int k = 0; k <= max_lag && static_cast<std::size_t>(k) < n; ++k) {
    double c = 0;
    for (std::size_t t = 0; t + k < n; ++t) c += (x[t] - mean) * (x[t + k] - mean);
    acf[k] = c / c0;
  }
  return acf;
}

double LjungBox(const std::vector<double>& acf, std::size_t n, int h) {
  double q = 0;
  for (int k = 1; k <= h && k < static_cast<int>(acf.size()) && static_cast<std::size_t>(k) < n; ++k)
    q += acf[k] * acf[k] / static_cast<double>(n - k);
  return static_cast<double>(n) * (n + 2.0) * q;
}

double EffectiveSampleSize(double n, double rho1) {
  const double r = std::clamp(rho1, 0.0, 0.999);
  return std::clamp(n * (1 - r) / (1 + r), 1.0, n);
}

double Bic(double chi2, double n, double n_eff, int k) {
  return n_eff * std::log(std::max(chi2, 1e-300) / n) + k * std::log(n_eff);
}

}  // namespace simauv::identify
