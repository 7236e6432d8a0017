// Residual analysis after a time-series fit: bias trends across runs, whiteness.
#include "identify/residual_analysis.h"

#include <Eigen/Dense>

#include <cmath>

#include "core/units.h"
#include "identify/fit_statistics.h"

namespace simauv::identify {

namespace {

// Weighted least squares of y on the columns of X; fills slope (column 1, or the amplitude
// of columns 1 and 2), its sigma and r2.  Needs more rows than columns for a sigma.
void FitTrend(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& w,
    double threshold, double min_change, BiasTrend* t) {
  const int n = static_cast<int>(y.size()), k = static_cast<int>(X.cols());
  if (n < k) return;
  const Eigen::VectorXd sw = w.cwiseSqrt();
  const Eigen::MatrixXd A = sw.asDiagonal() * X;
  const Eigen::VectorXd b = sw.asDiagonal() * y;
  const Eigen::MatrixXd AtA = A.transpose() * A;
  Eigen::LDLT<Eigen::MatrixXd> ldlt(AtA);
  if (ldlt.info() != Eigen::Success || ldlt.rcond() < 1e-12) return;  // no spread in the regressor
  const Eigen::VectorXd beta = ldlt.solve(A.transpose() * b);
  const Eigen::VectorXd res = b - A * beta;
  const double ybar = b.dot(sw) / sw.squaredNorm();
  const double ss_tot = (b - ybar * sw).squaredNorm();
  t->fitted = true;
  t->r2 = ss_tot > 0 ? std::max(0.0, 1 - res.squaredNorm() / ss_tot) : 0.0;
  const int dof = n - k;
  const double s2 = dof > 0 ? res.squaredNorm() / dof : std::nan("");
  const Eigen::MatrixXd cov = s2 * ldlt.solve(Eigen::MatrixXd::Identity(k, k));
  if (k == 2) {
    t->slope = beta(1);
    t->sigma = std::sqrt(std::max(0.0, cov(1, 1)));
  } else {
    // Heading: amplitude of a cos psi + b sin psi, the heading of its maximum, and the
    // amplitude's sigma by linearisation.
    const double a = beta(1), c = beta(2), amp = std::hypot(a, c);
    t->slope = amp;
    t->phase_deg = std::fmod(std::atan2(c, a) * kDegPerRad + 360.0, 360.0);
    if (amp > 0) {
      Eigen::Vector2d g(a / amp, c / amp);
      t->sigma = std::sqrt(std::max(0.0, g.dot(cov.block<2, 2>(1, 1) * g)));
    } else {
      t->sigma = std::sqrt(std::max(0.0, cov(1, 1)));
    }
  }
  t->change =
      k == 2 ? std::abs(t->slope) * (X.col(1).maxCoeff() - X.col(1).minCoeff()) : 2 * std::abs(t->slope);
  t->significant =
      dof > 0 && t->sigma > 0 && std::abs(t->slope) > threshold * t->sigma && t->change >= min_change;
}

}  // namespace

double ChiSquare95(int dof) {
  if (dof <= 0) return 0;
  constexpr double z = 1.6448536269514722;  // standard normal 95 % point
  const double k = dof, c = 2.0 / (9.0 * k);
  const double v = 1 - c + z * std::sqrt(c);
  return k * v * v * v;
}

ResidualAnalysis AnalyseResiduals(const LogFitResult& fit, const ResidualAnalysisOptions& options) {
  ResidualAnalysis out;
  const std::size_t runs = fit.residuals.size();
  out.runs = static_cast<int>(runs);
  for (int c = 0; c < kNumLogChannels; ++c) {
    ChannelResiduals ch;
    ch.channel = c;
    ch.lags = options.ljung_box_lags;
    const double f = kChannelFileFactor[c];
    std::vector<std::vector<double>> series;
    double sum = 0, sum2 = 0;
    for (std::size_t r = 0; r < runs; ++r) {
      std::vector<double> x;
      for (double v : fit.residuals[r].r[c])
        if (std::isfinite(v)) x.push_back(v * f);
      for (double v : x) sum += v, sum2 += v * v;
      ch.n += static_cast<long>(x.size());
      if (static_cast<int>(x.size()) > 2 * options.ljung_box_lags) {
        ch.ljung_box_q +=
            LjungBox(Autocorrelation(x, options.ljung_box_lags), x.size(), options.ljung_box_lags);
        ch.dof += options.ljung_box_lags;
      }
      if (!x.empty()) series.push_back(std::move(x));
    }
    if (ch.n == 0) continue;
    ch.bias = sum / ch.n;
    ch.rms = std::sqrt(sum2 / ch.n);
    ch.rho1 = PooledLag1(series);
    ch.q_critical = ChiSquare95(ch.dof);
    ch.white = ch.dof > 0 && ch.ljung_box_q < ch.q_critical;

    // Across runs: each run's bias, weighted by its sample count.
    std::vector<int> used;
    for (std::size_t r = 0; r < runs && r < fit.run_stats.size(); ++r)
      if (fit.run_stats[r][c].n > 0) used.push_back(static_cast<int>(r));
    const int m = static_cast<int>(used.size());
    Eigen::VectorXd y(m), w(m), speed(m), inv_u2(m), rpm(m), depth(m), psi(m);
    for (int i = 0; i < m; ++i) {
      const RunResiduals& rr = fit.residuals[used[i]];
      y(i) = fit.run_stats[used[i]][c].bias * f;
      w(i) = static_cast<double>(fit.run_stats[used[i]][c].n);
      speed(i) = rr.mean_speed_mps;
      inv_u2(i) = rr.mean_speed_mps > 0.05 ? 1.0 / (rr.mean_speed_mps * rr.mean_speed_mps) : 0.0;
      rpm(i) = rr.mean_rpm;
      depth(i) = rr.mean_depth_m;
      psi(i) = rr.mean_heading_rad;
    }
    if (m > 0) w /= w.mean();
    const double min_change = options.min_change_of_noise * fit.sigma[c] * f;
    const std::string unit = kChannelUnits[c];
    auto linear = [&](const char* name, const std::string& per, const Eigen::VectorXd& x) {
      BiasTrend t;
      t.regressor = name;
      t.unit = unit + per;
      Eigen::MatrixXd X(m, 2);
      X.col(0).setOnes();
      X.col(1) = x;
      FitTrend(X, y, w, options.significance, min_change, &t);
      ch.trends.push_back(t);
    };
    linear("speed", " per m/s", speed);
    linear("1/u^2", " per s^2/m^2", inv_u2);
    linear("rpm", " per rpm", rpm);
    linear("depth", " per m", depth);
    BiasTrend h;
    h.regressor = "heading";
    h.unit = unit + " (amplitude)";
    Eigen::MatrixXd X(m, 3);
    X.col(0).setOnes();
    X.col(1) = psi.array().cos().matrix();
    X.col(2) = psi.array().sin().matrix();
    FitTrend(X, y, w, options.significance, min_change, &h);
    ch.trends.push_back(h);
    out.channels.push_back(std::move(ch));
  }
  return out;
}

}  // namespace simauv::identify
