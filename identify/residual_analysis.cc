// Residual analysis after a time-series fit: bias trends across runs, whiteness.
#include "identify/residual_analysis.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <tuple>

#include <fmt/format.h>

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

// Amplitude of the strongest sinusoid in the series (per run, power averaged over runs), over
// periods from 8 samples to half the shortest run: {period_s, amplitude}.
std::pair<double, double> StrongestPeriod(
    const std::vector<std::vector<double>>& series, const std::vector<double>& dt) {
  std::pair<double, double> best{0.0, 0.0};
  std::size_t shortest = std::numeric_limits<std::size_t>::max();
  for (const auto& x : series) shortest = std::min(shortest, x.size());
  if (series.empty() || shortest < 32) return best;
  const double dt0 = dt.empty() ? 1.0 : dt[0];
  const double pmin = 8 * dt0, pmax = 0.5 * static_cast<double>(shortest) * dt0;
  constexpr int kPeriods = 120;
  for (int i = 0; i < kPeriods; ++i) {
    const double period = pmin * std::pow(pmax / pmin, i / (kPeriods - 1.0));
    double power = 0, weight = 0;
    for (std::size_t r = 0; r < series.size(); ++r) {
      const auto& x = series[r];
      const double w = 2 * M_PI * dt[r] / period;
      double c = 0, sn = 0, mean = 0;
      for (double v : x) mean += v;
      mean /= static_cast<double>(x.size());
      for (std::size_t j = 0; j < x.size(); ++j) {
        c += (x[j] - mean) * std::cos(w * static_cast<double>(j));
        sn += (x[j] - mean) * std::sin(w * static_cast<double>(j));
      }
      const double n = static_cast<double>(x.size());
      power += (c * c + sn * sn) * 4 / (n * n) * n;  // amplitude^2, weighted by n
      weight += n;
    }
    const double amp = std::sqrt(power / weight);
    if (amp > best.second) best = {period, amp};
  }
  return best;
}

}  // namespace

std::pair<double, double> VariogramNoise(const std::vector<std::vector<double>>& series, int lags) {
  return VariogramNoiseOf(Variogram(series, lags));
}

std::vector<double> Variogram(const std::vector<std::vector<double>>& series, int lags) {
  if (lags < 2) return {};
  std::vector<double> D(lags + 1, 0.0);
  std::vector<long> cnt(lags + 1, 0);
  for (const auto& x : series)
    for (int k = 1; k <= lags; ++k)
      for (std::size_t j = static_cast<std::size_t>(k); j < x.size(); ++j) {
        const double d = x[j] - x[j - k];
        D[k] += d * d;
        ++cnt[k];
      }
  for (int k = 1; k <= lags; ++k) {
    if (cnt[k] < 8) return {};
    D[k] /= static_cast<double>(cnt[k]);
  }
  return D;
}

std::pair<double, double> VariogramNoiseOf(const std::vector<double>& D) {
  const int lags = static_cast<int>(D.size()) - 1;
  if (lags < 2) return {0.0, 0.0};
  // For each phi on a grid: D_k = a (1 - phi^k) + c k^2 + d k^4 (a, c >= 0; d takes the
  // curvature of a periodic misfit over the lags), least squares relative to D_k (each lag's
  // error as a fraction); the best phi wins.
  double best_sse = std::numeric_limits<double>::infinity(), best_a = 0, best_phi = 0;
  for (int i = 0; i <= 96; ++i) {
    const double phi = 0.01 * i;
    Eigen::MatrixXd X(lags, 3);
    Eigen::VectorXd y(lags);
    for (int k = 1; k <= lags; ++k) {
      const double w = D[k] > 0 ? 1 / D[k] : 0.0;
      X(k - 1, 0) = w * (1 - std::pow(phi, k));
      X(k - 1, 1) = w * k * k;
      X(k - 1, 2) = w * std::pow(k, 4) / (lags * lags);
      y(k - 1) = w * D[k];
    }
    Eigen::Vector3d beta = X.colPivHouseholderQr().solve(y);
    if (beta(1) < 0 || beta(0) < 0) {
      // On the boundary: drop the negative one (and the quartic with it) and refit.
      const int k = beta(0) < 0 ? 1 : 0;
      const Eigen::VectorXd b = X.col(k).dot(y) / X.col(k).squaredNorm() * Eigen::VectorXd::Ones(1);
      beta.setZero();
      beta(k) = std::max(0.0, b(0));
    }
    const double sse = (X * beta - y).squaredNorm();
    if (sse < best_sse) best_sse = sse, best_a = beta(0), best_phi = phi;
  }
  return {std::sqrt(std::max(0.0, best_a) / 2), best_phi};
}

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

    // The honest ending: the noise without the model, and whether the rest is that noise.
    std::tie(ch.noise, ch.noise_phi) = VariogramNoise(series, options.variogram_lags);
    int idof = 0;
    for (const auto& x : series) {
      if (static_cast<int>(x.size()) <= 2 * options.ljung_box_lags + 1) continue;
      std::vector<double> e(x.size() - 1);
      for (std::size_t j = 1; j < x.size(); ++j) e[j - 1] = x[j] - ch.noise_phi * x[j - 1];
      ch.innovation_q +=
          LjungBox(Autocorrelation(e, options.ljung_box_lags), e.size(), options.ljung_box_lags);
      idof += options.ljung_box_lags;
    }
    ch.innovation_q95 = ChiSquare95(idof);
    ch.innovations_white = idof > 0 && ch.innovation_q < ch.innovation_q95;
    const double ratio = ch.noise > 0 ? ch.rms / ch.noise : 0.0;
    ch.unexplained =
        ch.noise > 0 && (ratio > options.max_rms_of_noise ||
                            (!ch.innovations_white && ratio > options.nonwhite_rms_of_noise));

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
      speed(i) = rr.mean_stw_mps;
      inv_u2(i) = rr.mean_stw_mps > 0.05 ? 1.0 / (rr.mean_stw_mps * rr.mean_stw_mps) : 0.0;
      rpm(i) = rr.mean_rpm;
      depth(i) = rr.mean_depth_m;
      psi(i) = rr.mean_heading_rad;
    }
    if (m > 0) w /= w.mean();
    const double min_change = options.min_change_of_noise * fit.sigma[c] * f;
    const std::string unit = kChannelUnits[c];
    // Weighted correlation across the runs of two regressors (0 when either has no spread).
    auto correlation = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
      const double ws = w.sum();
      if (m < 2 || !(ws > 0)) return 0.0;
      const double ma = a.dot(w) / ws, mb = b.dot(w) / ws;
      const Eigen::VectorXd da = (a.array() - ma).matrix(), db = (b.array() - mb).matrix();
      const double saa = da.cwiseProduct(w).dot(da), sbb = db.cwiseProduct(w).dot(db);
      if (!(saa > 1e-300 && sbb > 1e-300)) return 0.0;
      return da.cwiseProduct(w).dot(db) / std::sqrt(saa * sbb);
    };
    std::vector<std::pair<const char*, const Eigen::VectorXd*>> fitted_regressors;
    auto linear = [&](const char* name, const std::string& per, const Eigen::VectorXd& x) {
      BiasTrend t;
      t.regressor = name;
      t.unit = unit + per;
      for (const auto& [other, ox] : fitted_regressors) {
        const double r = correlation(x, *ox);
        if (std::abs(r) > options.max_regressor_correlation) {
          t.refused = fmt::format(
              "collinear with {} across these runs (correlation {:+.3f}): the runs cannot tell the two "
              "trends apart",
              other, r);
          break;
        }
      }
      if (t.refused.empty()) {
        Eigen::MatrixXd X(m, 2);
        X.col(0).setOnes();
        X.col(1) = x;
        FitTrend(X, y, w, options.significance, min_change, &t);
        if (t.fitted) fitted_regressors.push_back({name, &x});
      }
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
    {
      // Can the headings determine a sinusoid?  The weighted design with unit columns must have
      // three well-separated directions (headings 0 and 180 deg leave sin psi without spread).
      Eigen::MatrixXd A = w.cwiseSqrt().asDiagonal() * X;
      for (int j = 0; j < 3; ++j)
        if (A.col(j).norm() > 0) A.col(j).normalize();
      double ratio = 0;
      if (m >= 3) {
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
        const Eigen::VectorXd sv = svd.singularValues();
        ratio = sv(0) > 0 ? sv(sv.size() - 1) / sv(0) : 0.0;
      }
      if (ratio < options.min_heading_design) {
        std::string hs;
        for (int i = 0; i < m && i < 8; ++i)
          hs += fmt::format("{}{:.0f}", i ? ", " : "", std::fmod(psi(i) * kDegPerRad + 360.0, 360.0));
        h.refused = fmt::format(
            "the headings of these runs ({} deg) cannot determine a sinusoid (design ratio {:.2f} < "
            "{:.2f}): runs on at least three well-spread headings are needed",
            hs, ratio, options.min_heading_design);
      }
    }
    if (h.refused.empty()) FitTrend(X, y, w, options.significance, min_change, &h);
    ch.trends.push_back(h);
    if (ch.unexplained) {
      std::vector<double> dts;
      for (std::size_t r = 0; r < runs; ++r) {
        const auto& t = fit.residuals[r].t_s;
        if (fit.residuals[r].r[c].empty()) continue;
        dts.push_back(t.size() >= 2 ? (t.back() - t.front()) / static_cast<double>(t.size() - 1) : 1.0);
      }
      if (dts.size() == series.size())
        std::tie(ch.period_s, ch.period_amplitude) = StrongestPeriod(series, dts);
      const BiasTrend* big = nullptr;
      for (const BiasTrend& t : ch.trends)
        if (t.fitted && t.significant && (!big || t.change > big->change)) big = &t;
      const std::string u = kChannelUnits[c];
      ch.statement = fmt::format(
          "an unexplained residual remains in {}: RMS {:.3g} {} against noise {:.3g} {} (AR(1) phi "
          "{:.2f}, model-free); the residual is {}; biggest trend: {}; strongest period {:.3g} s "
          "(amplitude {:.3g} {})",
          kChannelNames[c], ch.rms, u, ch.noise, u, ch.noise_phi,
          ch.innovations_white ? "that noise's colour (innovations white)"
                               : fmt::format("not that noise (innovations Ljung-Box Q {:.4g} > {:.4g})",
                                     ch.innovation_q, ch.innovation_q95),
          big ? fmt::format("{} {:+.3g} {} ± {:.2g} (R^2 {:.2f})", big->regressor, big->slope, big->unit,
                    big->sigma, big->r2)
              : "none across the runs (the misfit is within the runs)",
          ch.period_s, ch.period_amplitude, u);
      out.unexplained.push_back(ch.statement);
    }
    out.channels.push_back(std::move(ch));
  }
  return out;
}

}  // namespace simauv::identify
