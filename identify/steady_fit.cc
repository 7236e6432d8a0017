// Steady-run fit: closed-loop trim per row, central differences, Ceres LM and covariance.
#include "identify/steady_fit.h"

#include <ceres/ceres.h>
#include <ceres/dynamic_numeric_diff_cost_function.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/trim.h"
#include "identify/prior_cost.h"

namespace simauv::identify {

bool SteadyFitOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (!(stw_sigma_mps > 0 && rpm_sigma > 0 && pitch_sigma_rad > 0 && roll_sigma_rad > 0))
    return fail("default sigmas must be positive");
  if (!(relative_step > 0 && relative_step < 0.1)) return fail("relative_step must be in (0, 0.1)");
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  return true;
}

SteadyPrediction PredictSteady(const Vehicle& vehicle, const ControllerGains& gains,
    const std::vector<ParameterDef>& defs, const std::vector<double>& s, double stw_mps,
    const SteadyRun& row) {
  Vehicle v = vehicle;
  Environment env;
  SensorOffsets<double> off;
  // The vehicle's and the control computer's parameters: a steady row is flown closed loop.
  ControllerGains g = gains;
  if (!defs.empty()) {
    ApplyParameters<double>(defs, s.data(), -1, TowPointZ(vehicle), &v, &env, &off);
    ApplyControlParameters(defs, s.data(), -1, &g);
  }
  env.current_N_mps.setZero();
  SteadyPrediction p;
  TrimOptions to;
  to.stw_mps = stw_mps;
  to.depth_m = row.depth_m;
  to.controller = &g;
  to.tolerance = 1e-12;
  std::string why;
  if (!to.IsValid(&why)) {
    p.message = why;
    return p;
  }
  const TrimResult t = SolveTrim(v, env, to);
  p.converged = t.converged;
  p.message = t.message;
  p.rpm = t.rpm;
  p.pitch_rad = t.pitch_rad + off.pitch;
  p.roll_rad = t.roll_rad + off.roll;
  p.sternplane_rad = t.sternplane_rad;
  p.bowplane_rad = t.bowplane_rad;
  return p;
}

namespace {

struct Sigmas {
  double v, rpm, pitch, roll;
  bool assumed;
};

Sigmas RowSigmas(const SteadyRun& r, const SteadyFitOptions& o) {
  Sigmas s{r.stw_sigma_mps > 0 ? r.stw_sigma_mps : o.stw_sigma_mps,
      r.rpm_sigma > 0 ? r.rpm_sigma : o.rpm_sigma,
      r.pitch_sigma_rad > 0 ? r.pitch_sigma_rad : o.pitch_sigma_rad,
      r.roll_sigma_rad > 0 ? r.roll_sigma_rad : o.roll_sigma_rad, false};
  s.assumed = !(r.stw_sigma_mps > 0) || !(r.rpm_sigma > 0) ||
              (r.has_pitch && !(r.pitch_sigma_rad > 0)) || (r.has_roll && !(r.roll_sigma_rad > 0));
  return s;
}

int RowResiduals(const SteadyRun& r) { return 2 + (r.has_pitch ? 1 : 0) + (r.has_roll ? 1 : 0); }

struct RowCost {
  const Vehicle* v;
  const ControllerGains* g;
  const SteadyRun* row;
  const std::vector<ParameterDef>* defs;
  Sigmas sig;
  bool theta_block;
  std::vector<double> theta_const;

  bool operator()(double const* const* p, double* r) const {
    const double speed = p[0][0];
    std::vector<double> s = theta_const;
    if (theta_block) s.assign(p[1], p[1] + defs->size());
    const SteadyPrediction pr = PredictSteady(*v, *g, *defs, s, speed, *row);
    if (!pr.converged) return false;
    int k = 0;
    r[k++] = (speed - row->stw_mps) / sig.v;
    r[k++] = (pr.rpm - row->rpm) / sig.rpm;
    if (row->has_pitch) r[k++] = (pr.pitch_rad - row->pitch_rad) / sig.pitch;
    if (row->has_roll) r[k++] = (pr.roll_rad - row->roll_rad) / sig.roll;
    return true;
  }
};

ceres::CostFunction* MakeRowCost(RowCost* f, int np, const SteadyFitOptions& o) {
  ceres::NumericDiffOptions nd;
  nd.relative_step_size = o.relative_step;
  auto* c =
      new ceres::DynamicNumericDiffCostFunction<RowCost, ceres::CENTRAL>(f, ceres::TAKE_OWNERSHIP, nd);
  c->AddParameterBlock(1);
  if (np > 0) c->AddParameterBlock(np);
  c->SetNumResiduals(RowResiduals(*f->row));
  return c;
}

}  // namespace

double SteadyRowChi2(const Vehicle& vehicle, const ControllerGains& gains, const SteadyRun& row,
    const std::vector<ParameterDef>& defs, const std::vector<double>& s, const SteadyFitOptions& o) {
  double speed = row.stw_mps;
  ceres::Problem problem;
  RowCost* f = new RowCost{&vehicle, &gains, &row, &defs, RowSigmas(row, o), false, s};
  problem.AddResidualBlock(MakeRowCost(f, 0, o), nullptr, &speed);
  ceres::Solver::Options so;
  so.logging_type = ceres::SILENT;
  so.max_num_iterations = o.max_iterations;
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);
  return sum.IsSolutionUsable() ? 2 * sum.final_cost : std::numeric_limits<double>::infinity();
}

SteadyFitResult FitSteadyRuns(const Vehicle& vehicle, const ControllerGains& gains,
    const std::vector<SteadyRun>& runs, const std::vector<ParameterDef>& defs, const SteadyFitOptions& o,
    const std::vector<int>& rows_used_in, const std::vector<double>& start) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("steady fit options: " + why);
  if (runs.empty()) throw std::invalid_argument("no steady runs to fit");
  std::vector<int> rows_used = rows_used_in;
  if (rows_used.empty())
    for (std::size_t i = 0; i < runs.size(); ++i) rows_used.push_back(static_cast<int>(i));
  const int np = static_cast<int>(defs.size());
  SteadyFitResult out;
  out.defs = defs;
  out.s = start.size() == defs.size() ? start : std::vector<double>(np, 0.0);
  const std::vector<double> zero(np, 0.0);
  std::vector<double> speed(rows_used.size());
  ceres::Problem problem;
  std::vector<ceres::ResidualBlockId> rids;
  for (std::size_t i = 0; i < rows_used.size(); ++i) {
    const SteadyRun& r = runs[rows_used[i]];
    speed[i] = r.stw_mps;
    RowCost* f = new RowCost{&vehicle, &gains, &r, &out.defs, RowSigmas(r, o), np > 0, out.s};
    std::vector<double*> blocks = {&speed[i]};
    if (np > 0) blocks.push_back(out.s.data());
    rids.push_back(problem.AddResidualBlock(MakeRowCost(f, np, o), nullptr, blocks));
    problem.SetParameterLowerBound(&speed[i], 0, 0.1);
  }
  std::vector<int> pidx;
  std::vector<double> pmean, psig;
  for (int k = 0; k < np; ++k)
    if (defs[k].prior) {
      pidx.push_back(k);
      pmean.push_back(defs[k].SFromFile(defs[k].prior->mean));
      psig.push_back(defs[k].prior->sigma / (defs[k].scale * defs[k].file_factor));
    }
  if (!pidx.empty())
    rids.push_back(
        problem.AddResidualBlock(new PriorCost(np, pidx, pmean, psig), nullptr, out.s.data()));
  for (int k = 0; k < np; ++k)
    if (defs[k].Bounded()) {
      if (std::isfinite(defs[k].lower))
        problem.SetParameterLowerBound(out.s.data(), k, defs[k].SLower());
      if (std::isfinite(defs[k].upper))
        problem.SetParameterUpperBound(out.s.data(), k, defs[k].SUpper());
    }

  // Error before: reference parameters at the measured speeds.
  for (int i : rows_used) {
    const SteadyRun& r = runs[i];
    const Sigmas sg = RowSigmas(r, o);
    SteadyRowResult rr;
    rr.label = r.label;
    rr.speed_measured = r.stw_mps;
    rr.speed_sigma = sg.v;
    rr.rpm_measured = r.rpm;
    rr.rpm_sigma = sg.rpm;
    rr.has_pitch = r.has_pitch;
    rr.has_roll = r.has_roll;
    rr.pitch_measured = r.pitch_rad;
    rr.pitch_sigma = sg.pitch;
    rr.roll_measured = r.roll_rad;
    rr.roll_sigma = sg.roll;
    rr.sigmas_assumed = sg.assumed;
    const SteadyPrediction b = PredictSteady(vehicle, gains, defs, zero, r.stw_mps, r);
    rr.rpm_before = b.rpm;
    rr.pitch_before = b.pitch_rad;
    rr.roll_before = b.roll_rad;
    out.chi2_before += std::pow((b.rpm - r.rpm) / sg.rpm, 2) +
                       (r.has_pitch ? std::pow((b.pitch_rad - r.pitch_rad) / sg.pitch, 2) : 0.0) +
                       (r.has_roll ? std::pow((b.roll_rad - r.roll_rad) / sg.roll, 2) : 0.0);
    out.rows.push_back(rr);
  }

  ceres::Solver::Options so;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.function_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);
  out.ok = sum.IsSolutionUsable();
  out.message = sum.message;
  out.iterations = static_cast<int>(sum.iterations.size()) - 1;

  // Residuals and the Jacobian at the solution; the speeds are eliminated (Schur) for the
  // identifiability analysis of the parameters.
  std::vector<double*> blocks;
  for (double& v : speed) blocks.push_back(&v);
  if (np > 0) blocks.push_back(out.s.data());
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = blocks;
  eo.residual_blocks = rids;
  double cost = 0;
  std::vector<double> res;
  ceres::CRSMatrix crs;
  problem.Evaluate(eo, &cost, &res, nullptr, &crs);
  out.n_residuals = static_cast<int>(res.size()) - static_cast<int>(pidx.size());
  out.chi2 = 0;
  for (int i = 0; i < out.n_residuals; ++i) out.chi2 += res[i] * res[i];
  if (np > 0) {
    const int nv = static_cast<int>(speed.size());
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
    for (int r = 0; r < crs.num_rows; ++r)
      for (int k = crs.rows[r]; k < crs.rows[r + 1]; ++k) J(r, crs.cols[k]) = crs.values[k];
    const Eigen::MatrixXd Jv = J.leftCols(nv), Jt = J.rightCols(np);
    const Eigen::MatrixXd Avv = Jv.transpose() * Jv;
    const Eigen::MatrixXd S =
        Jt.transpose() * Jt - Jt.transpose() * Jv * Avv.ldlt().solve(Jv.transpose() * Jt);
    std::vector<std::string> names;
    for (const auto& d : defs) names.push_back(d.Label());
    out.identifiability = AnalyseInformation(0.5 * (S + S.transpose()), names, o.identifiability);
    // ceres::Covariance (DENSE_SVD, pseudo-inverse) for the reported sigmas.
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    co.null_space_rank = -1;
    ceres::Covariance cov(co);
    std::vector<std::pair<const double*, const double*>> pairs = {{out.s.data(), out.s.data()}};
    Eigen::MatrixXd C(np, np);
    if (cov.Compute(pairs, &problem) && cov.GetCovarianceBlock(out.s.data(), out.s.data(), C.data())) {
      out.ceres_covariance_ok = true;
      C.transposeInPlace();  // row-major from Ceres
      for (int k = 0; k < np; ++k)
        if (std::isfinite(out.identifiability.sigma(k)))
          out.identifiability.sigma(k) = std::sqrt(std::max(0.0, C(k, k)));
    }
  }
  for (int k = 0; k < np; ++k) {
    FittedParameter fp;
    fp.label = defs[k].Label();
    fp.unit = defs[k].unit;
    fp.initial = defs[k].FileValue(0.0);
    fp.value = defs[k].FileValue(out.s[k]);
    fp.prior = defs[k].prior;
    fp.at_bound = defs[k].Bounded() &&
                  (std::abs(out.s[k] - defs[k].SLower()) < 1e-9 * (1 + std::abs(out.s[k])) ||
                      std::abs(out.s[k] - defs[k].SUpper()) < 1e-9 * (1 + std::abs(out.s[k])));
    const double sg = out.identifiability.sigma.size() > k ? out.identifiability.sigma(k) : 0.0;
    fp.sigma = std::isfinite(sg) ? defs[k].FileSigma(sg) : std::numeric_limits<double>::infinity();
    fp.sigma_inflated = fp.sigma;
    out.parameters.push_back(fp);
  }
  for (std::size_t i = 0; i < rows_used.size(); ++i) {
    const SteadyRun& r = runs[rows_used[i]];
    const SteadyPrediction a = PredictSteady(vehicle, gains, defs, out.s, speed[i], r);
    SteadyRowResult& rr = out.rows[i];
    rr.speed_fitted = speed[i];
    rr.rpm_after = a.rpm;
    rr.pitch_after = a.pitch_rad;
    rr.roll_after = a.roll_rad;
    rr.sternplane_after = a.sternplane_rad;
  }
  // Per-channel errors (file units).
  auto add = [&](const std::string& name, const std::string& unit, double factor, auto meas, auto before,
                 auto after, auto has) {
    SteadyChannelError e{name, unit};
    double sb = 0, sb2 = 0, sa = 0, sa2 = 0;
    for (const auto& rr : out.rows) {
      if (!has(rr)) continue;
      const double b = (before(rr) - meas(rr)) * factor, a = (after(rr) - meas(rr)) * factor;
      sb += b, sb2 += b * b, sa += a, sa2 += a * a, ++e.n;
    }
    if (e.n == 0) return;
    e.rms_before = std::sqrt(sb2 / e.n);
    e.bias_before = sb / e.n;
    e.rms_after = std::sqrt(sa2 / e.n);
    e.bias_after = sa / e.n;
    out.errors.push_back(e);
  };
  auto yes = [](const SteadyRowResult&) { return true; };
  add(
      "rpm", "rpm", 1.0, [](const auto& r) { return r.rpm_measured; },
      [](const auto& r) { return r.rpm_before; }, [](const auto& r) { return r.rpm_after; }, yes);
  add(
      "pitch", "deg", kDegPerRad, [](const auto& r) { return r.pitch_measured; },
      [](const auto& r) { return r.pitch_before; }, [](const auto& r) { return r.pitch_after; },
      [](const auto& r) { return r.has_pitch; });
  add(
      "roll", "deg", kDegPerRad, [](const auto& r) { return r.roll_measured; },
      [](const auto& r) { return r.roll_before; }, [](const auto& r) { return r.roll_after; },
      [](const auto& r) { return r.has_roll; });
  add(
      "speed", "m/s", 1.0, [](const auto& r) { return r.speed_measured; },
      [](const auto& r) { return r.speed_measured; }, [](const auto& r) { return r.speed_fitted; }, yes);
  return out;
}

}  // namespace simauv::identify
