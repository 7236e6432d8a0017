// Residual to physics: dictionary regression of the residual wrench, sparse selection, physical
// statements and the output-error refit (identify/README.md, "Residual to physics").
#include "identify/term_search.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

namespace simauv::identify {
namespace {

constexpr double kKgPer100m = 100.0;  // volume loss statements: kg of buoyancy per 100 m

// One dictionary column: a registry parameter (s = solver variable) or a generic term.
struct Column {
  std::string name, parameter, unit;
  ParameterDef def;
  bool generic = false;
  int dof = -1;                     // generic: the DOF it acts in
  std::vector<Vec6T<double>> phi;   // per sample: d(residual reduction)/d(coefficient)
  std::vector<Vec6T<double>> zeta;  // the same at the fit's predicted state: the instrument
};

// Sufficient statistics of the whitened regression, per run and DOF.
struct Grams {
  // [run][dof]
  // G = Phi'Phi, b = Phi'y, yy = y'y (the residual sums of squares); A = Z'Phi, z = Z'y,
  // ZZ = Z'Z (the instrumental-variable estimate c = A^-1 z and its covariance).
  std::vector<std::array<Eigen::MatrixXd, 6>> G, A;
  std::vector<std::array<Eigen::VectorXd, 6>> b, z;
  std::vector<std::array<double, 6>> yy;
  Eigen::MatrixXd Gt, At, ZZt;
  Eigen::VectorXd bt, zt;
  double yyt = 0;
  long rows = 0;
};

// RMS per DOF of the residual wrench the selected columns leave (none selected: r0's own).
Vec6T<double> RemainingRms(const std::vector<Vec6T<double>>& r0, const std::vector<Column>& cols,
    const std::vector<int>& selected, const Eigen::VectorXd& coef) {
  Vec6T<double> ss = Vec6T<double>::Zero();
  for (std::size_t i = 0; i < r0.size(); ++i) {
    Vec6T<double> e = r0[i];
    for (std::size_t j = 0; j < selected.size(); ++j) e -= coef(j) * cols[selected[j]].phi[i];
    ss += e.cwiseProduct(e);
  }
  return (ss / static_cast<double>(r0.size())).cwiseSqrt();
}

Grams MakeGrams(const InverseData& d, const std::vector<Vec6T<double>>& r0,
    const std::vector<Column>& cols, const std::array<double, 6>& sigma, int runs) {
  const int P = static_cast<int>(cols.size());
  Grams g;
  g.G.resize(runs);
  g.A.resize(runs);
  g.b.resize(runs);
  g.z.resize(runs);
  g.yy.resize(runs);
  for (int ri = 0; ri < runs; ++ri)
    for (int k = 0; k < 6; ++k) {
      g.G[ri][k] = g.A[ri][k] = Eigen::MatrixXd::Zero(P, P);
      g.b[ri][k] = g.z[ri][k] = Eigen::VectorXd::Zero(P);
      g.yy[ri][k] = 0;
    }
  g.ZZt = Eigen::MatrixXd::Zero(P, P);
  Eigen::VectorXd a(P), zeta(P);
  for (std::size_t i = 0; i < d.samples.size(); ++i) {
    const int ri = d.samples[i].run;
    for (int k = 0; k < 6; ++k) {
      for (int j = 0; j < P; ++j) {
        a(j) = cols[j].phi[i](k) / sigma[k];
        zeta(j) = cols[j].zeta[i](k) / sigma[k];
      }
      const double y = r0[i](k) / sigma[k];
      g.G[ri][k].selfadjointView<Eigen::Lower>().rankUpdate(a);
      g.A[ri][k].noalias() += zeta * a.transpose();
      g.ZZt.selfadjointView<Eigen::Lower>().rankUpdate(zeta);
      g.b[ri][k] += y * a;
      g.z[ri][k] += y * zeta;
      g.yy[ri][k] += y * y;
      ++g.rows;
    }
  }
  const Eigen::MatrixXd zz = g.ZZt.selfadjointView<Eigen::Lower>();
  g.ZZt = zz;
  g.Gt = g.At = Eigen::MatrixXd::Zero(P, P);
  g.bt = g.zt = Eigen::VectorXd::Zero(P);
  for (int ri = 0; ri < runs; ++ri)
    for (int k = 0; k < 6; ++k) {
      const Eigen::MatrixXd full = g.G[ri][k].selfadjointView<Eigen::Lower>();
      g.G[ri][k] = full;
      g.Gt += g.G[ri][k];
      g.At += g.A[ri][k];
      g.bt += g.b[ri][k];
      g.zt += g.z[ri][k];
      g.yyt += g.yy[ri][k];
    }
  return g;
}

Eigen::MatrixXd Sub(const Eigen::MatrixXd& G, const std::vector<int>& S) {
  Eigen::MatrixXd out(S.size(), S.size());
  for (std::size_t i = 0; i < S.size(); ++i)
    for (std::size_t j = 0; j < S.size(); ++j) out(i, j) = G(S[i], S[j]);
  return out;
}
Eigen::VectorXd Sub(const Eigen::VectorXd& b, const std::vector<int>& S) {
  Eigen::VectorXd out(S.size());
  for (std::size_t i = 0; i < S.size(); ++i) out(i) = b(S[i]);
  return out;
}

// Instrumental-variable least squares on support S from (A = Z'Phi, z = Z'y): coefficients
// (empty S: none).  With Z = Phi it is ordinary least squares.
Eigen::VectorXd Solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& z, const std::vector<int>& S) {
  if (S.empty()) return {};
  return Sub(A, S).completeOrthogonalDecomposition().solve(Sub(z, S));
}

double Rss(const Eigen::MatrixXd& G, const Eigen::VectorXd& b, double yy, const std::vector<int>& S,
    const Eigen::VectorXd& c) {
  if (S.empty()) return yy;
  return yy - 2 * c.dot(Sub(b, S)) + c.dot(Sub(G, S) * c);
}

struct Scorer {
  const Grams& g;
  int runs;
  double n_eff = 1;

  double Bic(const std::vector<int>& S) const {
    const Eigen::VectorXd c = Solve(g.At, g.zt, S);
    const double rss = std::max(Rss(g.Gt, g.bt, g.yyt, S, c), 1e-300);
    return n_eff * std::log(rss / static_cast<double>(g.rows)) +
           static_cast<double>(S.size()) * std::log(n_eff);
  }
  // Leave-one-run-out: fit on the other runs, whitened SS predicted on the run left out.
  double Loo(const std::vector<int>& S) const {
    double total = 0;
    for (int ri = 0; ri < runs; ++ri) {
      Eigen::MatrixXd A = g.At;
      Eigen::VectorXd z = g.zt;
      double Gr_yy = 0;
      Eigen::MatrixXd Gr = Eigen::MatrixXd::Zero(g.Gt.rows(), g.Gt.cols());
      Eigen::VectorXd br = Eigen::VectorXd::Zero(g.bt.size());
      for (int k = 0; k < 6; ++k) {
        Gr += g.G[ri][k];
        br += g.b[ri][k];
        Gr_yy += g.yy[ri][k];
        A -= g.A[ri][k];
        z -= g.z[ri][k];
      }
      const Eigen::VectorXd c = Solve(A, z, S);
      total += Rss(Gr, br, Gr_yy, S, c);
    }
    return total;
  }
  // Whitened SS of DOF k over all runs with support S fitted jointly.
  double DofRss(int k, const std::vector<int>& S, const Eigen::VectorXd& c) const {
    double out = 0;
    for (int ri = 0; ri < runs; ++ri) out += Rss(g.G[ri][k], g.b[ri][k], g.yy[ri][k], S, c);
    return out;
  }
};

std::string Percent(double f) { return fmt::format("{:.1f} %", 100 * std::abs(f)); }

// The physical statement of a selected registry parameter (values in file units).
std::string Statement(const Column& col, double declared, double value, double sigma) {
  const ParameterDef& d = col.def;
  if (col.generic) {
    const std::string unit = kDofUnits[col.dof];
    if (col.name.rfind("constant", 0) == 0)
      return fmt::format("a constant {} of {:.4g} +- {:.2g} {} that no named quantity explains",
          kDofNames[col.dof], value, sigma, unit);
    return fmt::format("a {} that drifts by {:.4g} +- {:.2g} {} per hour within each run, unexplained",
        kDofNames[col.dof], value, sigma, unit);
  }
  switch (d.kind) {
    case ParameterKind::kPlaneEffectiveness: {
      const std::string group = d.name.substr(0, d.name.rfind('.'));
      return fmt::format("the {} planes' lift is {:.3f} +- {:.3f} of the declared", group,
          value / declared, sigma / std::abs(declared));
    }
    case ParameterKind::kPlaneOffset:
      return fmt::format("the {} planes read {:.3f} +- {:.3f} deg from their true zero",
          d.name.substr(0, d.name.rfind('.')), value - declared, sigma);
    case ParameterKind::kNetWeight:
      return fmt::format("the vehicle is {:.2f} +- {:.2f} kg {} than declared", std::abs(value), sigma,
          value > 0 ? "heavier" : "lighter");
    default:
      break;
  }
  if (d.kind == ParameterKind::kQuantity) {
    switch (d.quantity.field) {
      case QuantityField::kThrustFactor:
        return fmt::format(
            "thrust at a given rpm is {} {} ({:.3f} +- {:.3f} of the declared; or the drag "
            "that much higher: see the confusable terms)",
            Percent(value / declared - 1), value < declared ? "low" : "high", value / declared,
            sigma / declared);
      case QuantityField::kTorqueFactor:
        return fmt::format("propeller torque at a given rpm is {} {} ({:.3f} +- {:.3f} of the declared)",
            Percent(value / declared - 1), value < declared ? "low" : "high", value / declared,
            sigma / declared);
      case QuantityField::kVolumeLoss: {
        const double rho = Environment{}.rho_kgpm3;
        return fmt::format(
            "buoyancy {} {:.2f} +- {:.2f} kg per 100 m of depth (hull compression: {:.3g} "
            "m^3 lost per metre)",
            value > 0 ? "falls" : "rises", std::abs(rho * value * kKgPer100m), rho * sigma * kKgPer100m,
            value);
      }
      case QuantityField::kCg:
      case QuantityField::kCb: {
        static const char* axis[3][2] = {
            {"forward", "aft"}, {"to starboard", "to port"}, {"lower", "higher"}};
        const double dv = value - declared;
        return fmt::format("the {} is {:.2f} +- {:.2f} mm {} than declared",
            d.quantity.field == QuantityField::kCg ? "cg" : "cb", std::abs(dv) * 1e3, sigma * 1e3,
            axis[d.quantity.index][dv > 0 ? 0 : 1]);
      }
      case QuantityField::kHullPrime:
        return fmt::format("hull derivative {} is {:.4g} +- {:.2g} (declared {:.4g}{})", d.name, value,
            sigma, declared,
            declared != 0 ? fmt::format(", {:+.0f} %", 100 * (value / declared - 1)) : ": missing");
      default:
        break;
    }
  }
  return fmt::format(
      "{} is {:.4g} +- {:.2g} {} (declared {:.4g})", d.name, value, sigma, d.unit, declared);
}

}  // namespace

bool TermSearchOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!smoothing.IsValid(why)) return false;
  if (!(min_significance >= 0)) return fail("min_significance must be >= 0");
  if (!(min_explained >= 0 && min_explained < 1)) return fail("min_explained must be in [0, 1)");
  if (!(confusable_correlation > 0 && confusable_correlation <= 1))
    return fail("confusable_correlation must be in (0, 1]");
  if (max_terms < 1) return fail("max_terms must be >= 1");
  return true;
}

std::vector<std::string> DefaultTermDictionary(const Vehicle& v) {
  std::vector<std::string> out = {"thrust_factor", "torque_factor", "volume_loss_m3_per_m",
      "net_weight_kg", "cg_x", "cg_y", "crossflow_scale"};
  std::vector<std::string> groups;
  for (const auto& p : v.planes) {
    const std::string prefix = p.name.substr(0, p.name.find('_'));
    if (std::find(groups.begin(), groups.end(), prefix) == groups.end()) groups.push_back(prefix);
  }
  for (const std::string& g : groups) {
    out.push_back(g + ".effectiveness");
    out.push_back(g + ".offset_deg");
  }
  for (const char* h : {"Xuu", "Xvv", "Xww", "Xqq", "Xrr", "Ystar", "Yv", "Yr", "Yvabsv", "Yrabsr",
           "Zstar", "Zw", "Zq", "Zwabsw", "Zqabsq", "Kstar", "Kp", "Kv", "Mstar", "Mw", "Mq", "Mwabsw",
           "Mqabsq", "Nstar", "Nv", "Nr", "Nvabsv", "Nrabsr"})
    out.emplace_back(h);
  return out;
}

TermSearch SearchResidualTerms(
    const LogProblem& problem, const LogFitResult& fit, const TermSearchOptions& o) {
  const auto wall0 = std::chrono::steady_clock::now();
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("residual term search: " + why);
  TermSearch out;
  auto done = [&]() {
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return out;
  };
  // The fitted vehicle and sensor offsets (per-run effects such as currents move nothing here).
  Vehicle v = problem.vehicle();
  Environment env;
  SensorOffsets<double> sensors;
  const double tow_z = TowPointZ(problem.vehicle());
  ApplyParameters<double>(fit.defs, fit.state.s.data(), -1, tow_z, &v, &env, &sensors);
  std::vector<std::array<std::vector<double>, kNumLogChannels>> predicted;
  for (const RunResiduals& rr : fit.residuals) predicted.push_back(rr.r);
  const InverseData data = SmoothTrajectory(problem.runs(), v, sensors, o.smoothing,
      predicted.size() == problem.runs().size() ? &predicted : nullptr);
  if (!data.skipped.empty()) {
    out.skipped = data.skipped;
    return done();
  }
  const int N = static_cast<int>(data.samples.size());
  const int runs = static_cast<int>(problem.runs().size());
  if (N < 20) {
    out.skipped = fmt::format("only {} evaluation points (at least 20 needed)", N);
    return done();
  }
  out.samples = N;
  std::vector<Vec6T<double>> r0(N);
  for (int i = 0; i < N; ++i) r0[i] = ResidualWrench(v, data.samples[i]);

  // Dictionary columns: -d(residual)/ds by central differences of core's physics (s = +-1,
  // one solver scale), so that residual = sum_k phi_k s_k to first order.
  std::set<std::string> fitted;
  for (const ParameterDef& d : fit.defs) fitted.insert(d.name);
  const std::vector<std::string> names =
      o.dictionary.empty() ? DefaultTermDictionary(problem.vehicle()) : o.dictionary;
  std::vector<Column> cols;
  for (const std::string& name : names) {
    if (fitted.count(name)) continue;
    Column c;
    c.def = ResolveParameter(name, v);
    if (c.def.per_run || c.def.kind == ParameterKind::kPitchSensorOffset ||
        c.def.kind == ParameterKind::kRollSensorOffset ||
        c.def.kind == ParameterKind::kHeadingSensorOffset)
      continue;  // no force: the fixed list's kinematic effects
    c.name = c.parameter = name;
    c.unit = c.def.unit;
    c.phi.resize(N);
    c.zeta.resize(N);
    Vehicle vk[2] = {v, v};
    for (int k = 0; k < 2; ++k) {
      Environment ek;
      SensorOffsets<double> sk;
      const double s = k == 0 ? -1.0 : 1.0;
      ApplyParameters<double>({c.def}, &s, -1, tow_z, &vk[k], &ek, &sk);
    }
    double norm = 0;
    for (int i = 0; i < N; ++i) {
      const InverseSample& smp = data.samples[i];
      c.phi[i] = 0.5 * (ResidualWrench(vk[0], smp) - ResidualWrench(vk[1], smp));
      if (smp.has_pred) {
        c.zeta[i] = 0.5 * (ResidualWrench(vk[0], smp, true) - ResidualWrench(vk[1], smp, true));
      } else {
        c.zeta[i] = c.phi[i];
      }
      norm += c.phi[i].squaredNorm();
    }
    if (norm > 0 && std::isfinite(norm)) cols.push_back(std::move(c));
  }
  if (o.generic_terms) {
    std::vector<double> t_mid(runs, 0.0);
    std::vector<int> count(runs, 0);
    for (const InverseSample& s : data.samples) t_mid[s.run] += s.t_s, ++count[s.run];
    for (int ri = 0; ri < runs; ++ri) t_mid[ri] /= std::max(1, count[ri]);
    for (int k = 0; k < 6; ++k) {
      for (int kind = 0; kind < 2; ++kind) {
        if (kind == 0 && (k == 2 || k == 4)) continue;  // Z and M constants: net weight and cg_x
        Column c;
        c.generic = true;
        c.dof = k;
        c.name = fmt::format("{} {}", kind == 0 ? "constant" : "time-linear", kDofNames[k]);
        c.unit = kind == 0 ? kDofUnits[k] : std::string(kDofUnits[k]) + "/h";
        c.phi.assign(N, Vec6T<double>::Zero());
        for (int i = 0; i < N; ++i)
          c.phi[i](k) = kind == 0 ? 1.0 : (data.samples[i].t_s - t_mid[data.samples[i].run]) / 3600.0;
        c.zeta = c.phi;  // exact regressors: their own instruments
        cols.push_back(std::move(c));
      }
    }
  }
  for (const Column& c : cols) out.dictionary.push_back(c.name);
  const int P = static_cast<int>(cols.size());

  // Whitening scale per DOF: the residual's RMS, then (second pass) that of the selected model.
  for (int k = 0; k < 6; ++k) {
    double ss = 0;
    for (int i = 0; i < N; ++i) ss += r0[i](k) * r0[i](k);
    out.rms_before[k] = std::sqrt(ss / N);
    out.sigma[k] = std::max(out.rms_before[k], 1e-9);
  }
  std::vector<int> best;
  Eigen::VectorXd coef;
  for (int pass = 0; pass < 2; ++pass) {
    const Grams g = MakeGrams(data, r0, cols, out.sigma, runs);
    Scorer sc{g, runs, static_cast<double>(g.rows)};
    // Candidate supports: forward stepwise and thresholded least squares on normalised columns.
    std::vector<std::pair<std::vector<int>, std::string>> supports;
    {
      std::vector<int> S;
      for (int step = 0; step < std::min(o.max_terms, P); ++step) {
        int jbest = -1;
        double rbest = 0;
        for (int j = 0; j < P; ++j) {
          if (std::find(S.begin(), S.end(), j) != S.end() || g.Gt(j, j) <= 0) continue;
          std::vector<int> T = S;
          T.push_back(j);
          const double r = Rss(g.Gt, g.bt, g.yyt, T, Solve(g.At, g.zt, T));
          if (jbest < 0 || r < rbest - 1e-12 * g.yyt) jbest = j, rbest = r;
        }
        if (jbest < 0) break;
        S.push_back(jbest);
        supports.push_back({S, "stepwise"});
      }
    }
    {
      Eigen::VectorXd dn(P), dz(P);
      for (int j = 0; j < P; ++j) {
        dn(j) = g.Gt(j, j) > 0 ? 1 / std::sqrt(g.Gt(j, j)) : 0;
        dz(j) = g.ZZt(j, j) > 0 ? 1 / std::sqrt(g.ZZt(j, j)) : 0;
      }
      const Eigen::MatrixXd Gn = dz.asDiagonal() * g.At * dn.asDiagonal();
      const Eigen::VectorXd bn = dz.asDiagonal() * g.zt;
      std::vector<int> all;
      for (int j = 0; j < P; ++j)
        if (dn(j) > 0) all.push_back(j);
      const Eigen::VectorXd c_all = Solve(Gn, bn, all);
      const double cmax = c_all.size() ? c_all.cwiseAbs().maxCoeff() : 0;
      for (int l = 0; l < 30 && cmax > 0; ++l) {
        const double lambda = cmax * std::pow(10.0, -3.0 * l / 29.0);
        std::vector<int> S = all;
        Eigen::VectorXd c = c_all;
        for (int it = 0; it < 20; ++it) {
          std::vector<int> keep;
          for (std::size_t i = 0; i < S.size(); ++i)
            if (std::abs(c(i)) >= lambda) keep.push_back(S[i]);
          if (keep.size() == S.size()) break;
          S = keep;
          c = Solve(Gn, bn, S);
        }
        if (S.empty() || static_cast<int>(S.size()) > o.max_terms) continue;
        std::sort(S.begin(), S.end());
        supports.push_back({S, "thresholded"});
      }
    }
    // Effective sample size from the richest support's residual autocorrelation.
    {
      std::vector<int> R;  // the largest stepwise support
      for (const auto& sup : supports)
        if (sup.second == "stepwise" && sup.first.size() > R.size()) R = sup.first;
      const Eigen::VectorXd c = Solve(g.At, g.zt, R);
      double num = 0, den = 0;
      std::array<double, 6> prev{};
      for (int i = 0; i < N; ++i) {
        Vec6T<double> e = r0[i];
        for (std::size_t j = 0; j < R.size(); ++j) e -= c(j) * cols[R[j]].phi[i];
        for (int k = 0; k < 6; ++k) {
          const double z = e(k) / out.sigma[k];
          if (i > 0 && data.samples[i - 1].run == data.samples[i].run) num += z * prev[k];
          den += z * z;
          prev[k] = z;
        }
      }
      out.rho1 = den > 0 ? std::clamp(num / den, 0.0, 0.98) : 0.0;
      sc.n_eff = std::max(10.0, g.rows * (1 - out.rho1) / (1 + out.rho1));
      out.n_eff = sc.n_eff;
    }
    out.bic_empty = sc.Bic({});
    out.loo_empty = sc.Loo({});
    out.path.clear();
    std::set<std::vector<int>> seen;
    for (auto& [S, src] : supports) {
      std::vector<int> key = S;
      std::sort(key.begin(), key.end());
      if (!seen.insert(key).second) continue;
      TermSupport ts;
      for (int j : S) ts.terms.push_back(cols[j].name);
      ts.bic = sc.Bic(S);
      ts.loo = sc.Loo(S);
      ts.source = src;
      out.path.push_back(ts);
    }
    // Best: lowest BIC among supports that beat the empty model by the threshold and predict
    // the left-out runs better; then each term must be significant and material.
    best.clear();
    double best_bic = out.bic_empty + o.bic_threshold;
    for (const auto& sup : supports) {
      const double bic = sc.Bic(sup.first);
      if (bic < best_bic && sc.Loo(sup.first) < out.loo_empty) best_bic = bic, best = sup.first;
    }
    out.rejected.clear();
    while (!best.empty()) {
      coef = Solve(g.At, g.zt, best);
      const double rss = Rss(g.Gt, g.bt, g.yyt, best, coef);
      const double s2 = rss / std::max(1.0, sc.n_eff - best.size());
      const Eigen::MatrixXd Ainv = Sub(g.At, best).completeOrthogonalDecomposition().pseudoInverse();
      const Eigen::MatrixXd cov = Ainv * Sub(g.ZZt, best) * Ainv.transpose() * s2;
      int worst = -1;
      std::string reason;
      for (std::size_t i = 0; i < best.size(); ++i) {
        const double z = std::abs(coef(i)) / std::sqrt(std::max(cov(i, i), 1e-300));
        std::vector<int> T = best;
        T.erase(T.begin() + i);
        const Eigen::VectorXd cT = Solve(g.At, g.zt, T);
        double explained = 0;
        for (int k = 0; k < 6; ++k) {
          const double empty = sc.DofRss(k, {}, {});
          if (empty > 0)
            explained = std::max(explained, (sc.DofRss(k, T, cT) - sc.DofRss(k, best, coef)) / empty);
        }
        if (z < o.min_significance || explained < o.min_explained) {
          worst = static_cast<int>(i);
          reason = fmt::format(
              "{}: {:.1f} sigma, explains {:.1f} % of a DOF's residual (rules: {} sigma, {} %)",
              cols[best[i]].name, z, 100 * explained, o.min_significance, 100 * o.min_explained);
          break;
        }
      }
      if (worst < 0) break;
      out.rejected.push_back(reason);
      best.erase(best.begin() + worst);
      if (!best.empty() &&
          (sc.Bic(best) > out.bic_empty + o.bic_threshold || sc.Loo(best) >= out.loo_empty))
        best.clear();
    }
    if (best.empty()) break;
    if (pass == 0) {
      const Vec6T<double> rms = RemainingRms(r0, cols, best, coef);
      for (int k = 0; k < 6; ++k) out.sigma[k] = std::max(rms(k), 1e-6 * out.sigma[k]);
    }
  }
  out.ran = true;

  // Below the force-domain evidence, the top-ranked stepwise term (if it predicts the left-out
  // runs better) is a candidate for the output error to decide: that fit sees the same force
  // through the whole trajectory, where the window noise of the measured state is absent.
  if (best.empty() && o.screen_by_output_error) {
    for (const TermSupport& p : out.path)
      if (p.source == "stepwise" && p.terms.size() == 1 && p.loo < out.loo_empty)
        for (int j = 0; j < P; ++j)
          if (cols[j].name == p.terms[0] && !cols[j].generic) best = {j}, out.screened = true;
  }
  // The selected terms: values, statements, confusable partners.
  if (!best.empty()) {
    const Grams g = MakeGrams(data, r0, cols, out.sigma, runs);
    Scorer sc{g, runs, out.n_eff};
    coef = Solve(g.At, g.zt, best);
    const double rss = Rss(g.Gt, g.bt, g.yyt, best, coef);
    const double s2 = rss / std::max(1.0, sc.n_eff - best.size());
    const Eigen::MatrixXd Ainv = Sub(g.At, best).completeOrthogonalDecomposition().pseudoInverse();
    const Eigen::MatrixXd cov = Ainv * Sub(g.ZZt, best) * Ainv.transpose() * s2;
    const double bic = sc.Bic(best);
    for (std::size_t i = 0; i < best.size(); ++i) {
      const Column& c = cols[best[i]];
      SelectedTerm t;
      t.term = c.name;
      t.parameter = c.parameter;
      t.unit = c.unit;
      const double sd = std::sqrt(std::max(cov(i, i), 0.0));
      if (c.generic) {
        t.declared = 0;
        t.value = coef(i);
        t.sigma = sd;
      } else {
        t.declared = c.def.FileValue(0);
        t.value = c.def.FileValue(coef(i));
        t.sigma = std::abs(c.def.FileSigma(sd));
      }
      std::vector<int> T = best;
      T.erase(T.begin() + i);
      const Eigen::VectorXd cT = Solve(g.At, g.zt, T);
      for (int k = 0; k < 6; ++k) {
        const double empty = sc.DofRss(k, {}, {});
        if (empty > 0)
          t.explained = std::max(t.explained, (sc.DofRss(k, T, cT) - sc.DofRss(k, best, coef)) / empty);
      }
      t.statement = Statement(c, t.declared, t.value, t.sigma);
      const int a = best[i];
      for (int j = 0; j < P; ++j) {
        if (std::find(best.begin(), best.end(), j) != best.end()) continue;
        const double corr = g.Gt(a, j) / std::sqrt(g.Gt(a, a) * g.Gt(j, j));
        if (!(std::abs(corr) >= o.confusable_correlation)) continue;
        std::vector<int> W = best;
        W[i] = j;
        const double dbic = sc.Bic(W) - bic;
        if (dbic < o.swap_bic)
          t.confusable.push_back(
              fmt::format("{} (column correlation {:.3f}, BIC {:+.1f} if it replaces {})", cols[j].name,
                  corr, dbic, c.name));
      }
      out.selected.push_back(t);
    }
    const Vec6T<double> rms = RemainingRms(r0, cols, best, coef);
    for (int k = 0; k < 6; ++k) out.rms_after[k] = rms(k);
  } else {
    out.rms_after = out.rms_before;
  }

  // Output-error refit with the selected parameters added.
  out.stats_before = fit.stats;
  out.stats_after = fit.stats;
  std::vector<ParameterDef> defs = fit.defs;
  std::vector<std::size_t> added;
  for (const SelectedTerm& t : out.selected)
    if (!t.parameter.empty()) {
      added.push_back(defs.size());
      defs.push_back(ResolveParameter(t.parameter, problem.vehicle()));
    }
  if (o.refit && !added.empty()) {
    // Output error at the fit's channel sigmas (so chi-square compares), from its solution.
    out.refit = true;
    LogFitState start = fit.state;
    start.s.resize(defs.size(), 0.0);
    const LogFitResult r = problem.Fit(defs, &start, fit.sigma);
    out.refit_ok = r.ok;
    out.refit_message = r.message;
    out.refit_iterations = r.iterations;
    out.refit_converged = r.ok && r.iterations < problem.options().max_iterations;
    const double n_eff = std::max(r.n_eff, 1.0);
    out.refit_delta_bic = r.ok && fit.chi2 > 0 ? n_eff * std::log(r.chi2 / fit.chi2) +
                                                     static_cast<double>(added.size()) * std::log(n_eff)
                                               : 0.0;
    double best_drop = 0;
    for (int c = 0; c < kNumLogChannels; ++c)
      if (fit.stats[c].n > 0 && fit.stats[c].rms > 0)
        best_drop = std::max(best_drop, 1 - r.stats[c].rms / fit.stats[c].rms);
    std::size_t a = 0;
    double min_z = std::numeric_limits<double>::infinity();
    for (SelectedTerm& t : out.selected) {
      if (t.parameter.empty()) continue;
      const std::size_t k = added[a++];
      if (k < r.parameters.size()) {
        t.refit_value = r.parameters[k].value;
        t.refit_sigma =
            r.parameters[k].sigma_inflated > 0 ? r.parameters[k].sigma_inflated : r.parameters[k].sigma;
        min_z = std::min(
            min_z, t.refit_sigma > 0 ? std::abs(t.refit_value - t.declared) / t.refit_sigma : 0.0);
        const Column* c = nullptr;
        for (const Column& cc : cols)
          if (cc.name == t.term) c = &cc;
        if (c) t.statement = Statement(*c, t.declared, t.refit_value, t.refit_sigma);
      }
    }
    const bool accepted = r.ok && out.refit_delta_bic < o.bic_threshold &&
                          best_drop >= o.min_rms_reduction && min_z >= o.min_significance;
    if (accepted) {
      out.stats_after = r.stats;
      out.refit_parameters = r.parameters;
      out.refit_defs = r.defs;
      out.refit_s = r.state.s;
    } else {
      for (const SelectedTerm& t : out.selected)
        out.rejected.push_back(
            fmt::format("{}: not confirmed by the output-error refit (delta BIC {:+.1f}, best channel "
                        "RMS drop {:.1f} %, "
                        "{:.1f} sigma; rules {} , {} %, {} sigma){}",
                t.term, out.refit_delta_bic, 100 * best_drop, min_z, o.bic_threshold,
                100 * o.min_rms_reduction, o.min_significance, r.ok ? "" : ": " + r.message));
      out.selected.clear();
      out.refit = false;
      out.rms_after = out.rms_before;
    }
  }
  return done();
}

}  // namespace simauv::identify
