// Manoeuvre-metric identification: Levenberg-Marquardt over flown dive-and-climb metrics,
// and the cross-validated forward selection of what to refit.
#include "identify/manoeuvre_fit.h"

#include <fmt/core.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/stop_request.h"
#include "core/units.h"

namespace simauv::identify {

namespace {

double Clamp(const ParameterDef& d, double s) { return std::clamp(s, d.SLower(), d.SUpper()); }

// Normalised residuals of every case, or false when a case does not fly.
struct Evaluation {
  bool ok = false;
  std::string message;
  Eigen::VectorXd r;
  double chi2 = 0;
};

Evaluation Evaluate(const Vehicle& vehicle, const ControllerGains& gains,
    const std::vector<ManoeuvreParameter>& params, const std::vector<double>& s,
    const std::vector<ManoeuvreCase>& cases, const ManoeuvreSigmas& sig, int* flights) {
  Evaluation e;
  e.r.resize(static_cast<Eigen::Index>(cases.size()) * kNumManoeuvreMetrics);
  for (std::size_t c = 0; c < cases.size(); ++c) {
    Vehicle v = vehicle;
    ControllerGains g = gains;
    Environment env = cases[c].spec.environment;
    ApplyManoeuvreParameters(params, s, &v, &g, &env);
    const ManoeuvrePrediction p = PredictManoeuvre(v, g, cases[c], env);
    ++*flights;
    if (!p.ok) {
      e.message = cases[c].label + ": " + p.message;
      return e;
    }
    for (int m = 0; m < kNumManoeuvreMetrics; ++m)
      e.r(static_cast<Eigen::Index>(c) * kNumManoeuvreMetrics + m) =
          (p.metrics[m] - cases[c].measured[m]) / sig.Of(m);
  }
  e.chi2 = e.r.squaredNorm();
  e.ok = true;
  return e;
}

double HeldOutRms(const std::vector<ManoeuvrePrediction>& predicted,
    const std::vector<ManoeuvreCase>& cases, int train, const ManoeuvreSigmas& sig) {
  double sum = 0;
  int n = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    if (static_cast<int>(c) == train) continue;
    if (!predicted[c].ok) return std::numeric_limits<double>::infinity();
    for (int m = 0; m < kNumManoeuvreMetrics; ++m) {
      const double z = (predicted[c].metrics[m] - cases[c].measured[m]) / sig.Of(m);
      sum += z * z;
      ++n;
    }
  }
  return n > 0 ? std::sqrt(sum / n) : 0;
}

std::vector<ManoeuvrePrediction> PredictAll(const Vehicle& vehicle, const ControllerGains& gains,
    const std::vector<ManoeuvreParameter>& params, const std::vector<double>& s,
    const std::vector<ManoeuvreCase>& cases, int* flights) {
  std::vector<ManoeuvrePrediction> out;
  for (const ManoeuvreCase& c : cases) {
    Vehicle v = vehicle;
    ControllerGains g = gains;
    Environment env = c.spec.environment;
    ApplyManoeuvreParameters(params, s, &v, &g, &env);
    out.push_back(PredictManoeuvre(v, g, c, env));
    ++*flights;
  }
  return out;
}

// The folds of one parameter set: fit on each case, predict all.
std::vector<ManoeuvreFold> RunFolds(const Vehicle& vehicle, const ControllerGains& gains,
    const std::vector<ManoeuvreParameter>& params, const std::vector<ManoeuvreCase>& cases,
    const ManoeuvreFitOptions& options, int* flights) {
  std::vector<ManoeuvreFold> folds;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    ManoeuvreFold f;
    f.train = static_cast<int>(k);
    f.fit = FitManoeuvres(vehicle, gains, params, {cases[k]}, options);
    *flights += f.fit.flights;
    const std::vector<double> s = f.fit.ok ? f.fit.s : std::vector<double>(params.size(), 0.0);
    f.predicted = PredictAll(vehicle, gains, params, s, cases, flights);
    f.held_out_rms = f.fit.ok ? HeldOutRms(f.predicted, cases, f.train, options.sigmas)
                              : std::numeric_limits<double>::infinity();
    folds.push_back(std::move(f));
  }
  return folds;
}

double MeanHeldOut(const std::vector<ManoeuvreFold>& folds) {
  double sum = 0;
  for (const ManoeuvreFold& f : folds) sum += f.held_out_rms;
  return folds.empty() ? 0 : sum / static_cast<double>(folds.size());
}

}  // namespace

const char* ManoeuvreMetricKey(int metric) {
  static const char* const kKeys[kNumManoeuvreMetrics] = {"dive_rate", "climb_rate", "dive_trajectory",
      "climb_trajectory", "max_transient_dive_pitch", "max_transient_climb_pitch"};
  return kKeys[metric];
}

MetricVector ToMetricVector(const DiveClimbMetrics& m) {
  return {m.dive_rate_mps, m.climb_rate_mps, m.dive_trajectory_rad, m.climb_trajectory_rad,
      m.max_dive_pitch_rad, m.max_climb_pitch_rad};
}

ManoeuvreParameter ResolveManoeuvreParameter(
    const std::string& name, const Vehicle& vehicle, const ControllerGains& gains) {
  ManoeuvreParameter p;
  p.name = name;
  p.def = ResolveParameter(name, vehicle, gains);  // throws for an unknown name
  if (p.def.per_run)
    throw std::invalid_argument("manoeuvre parameter '" + name +
                                "': per-run quantities (currents) are not fitted to manoeuvre metrics");
  p.control = p.def.kind == ParameterKind::kControl;
  // Scales for the manoeuvre: a unit of s moves the metrics visibly (10 % of a gain, half a
  // degree of pitch correction, 10 kg, 5 mm of cg); bounds inside the quantity table's range.
  const double deg = 1.0 / kDegPerRad;
  const double ref = p.def.reference;
  auto narrow = [&p](double lo, double hi) {
    p.def.lower = std::max(p.def.lower, lo);
    p.def.upper = std::min(p.def.upper, hi);
  };
  if (p.control) {
    if (name.rfind("control.feedback.", 0) == 0 || name.rfind("control.integral.", 0) == 0 ||
        name.rfind("control.feedforward.", 0) == 0) {
      // A gain keeps its sign sense (the row's range) and stays below ten times its value.
      p.def.scale = ref != 0 ? 0.1 * std::abs(ref) : 0.01;
      narrow(ref > 0 ? 0.0 : (ref < 0 ? 10 * ref : -1.0), ref > 0 ? 10 * ref : (ref < 0 ? 0.0 : 1.0));
    } else if (name == "control.pitch_correction_deg") {
      p.def.scale = 0.5 * deg;
      narrow(-5 * deg, 5 * deg);
    } else if (name == "control.virtual_limit_deg") {
      p.def.scale = 2 * deg;
      narrow(5 * deg, 45 * deg);
    } else if (name == "control.set_point_limits.depth_rate_mps") {
      p.def.scale = 0.05;
      narrow(0.02, 2.0);
    }
    return p;
  }
  if (p.def.kind == ParameterKind::kNetWeight) p.def.scale = 10.0;
  if (name == "cg_x") p.def.scale = 0.005;
  if (p.def.kind == ParameterKind::kPlaneEffectiveness) p.def.scale = 0.1 * std::abs(p.def.reference);
  return p;
}

void ApplyManoeuvreParameters(const std::vector<ManoeuvreParameter>& params,
    const std::vector<double>& s, Vehicle* vehicle, ControllerGains* gains, Environment* env) {
  std::vector<ParameterDef> defs;
  defs.reserve(params.size());
  for (const ManoeuvreParameter& p : params) defs.push_back(p.def);
  ApplyControlParameters(defs, s.data(), -1, gains);  // kControl only
  SensorOffsets<double> sensors;
  ApplyParameters<double>(defs, s.data(), -1, TowPointZ(*vehicle), vehicle, env, &sensors);
}

ManoeuvrePrediction PredictManoeuvre(const Vehicle& vehicle, const ControllerGains& gains,
    const ManoeuvreCase& c, const Environment& env) {
  ManoeuvrePrediction p;
  try {
    MissionSpec spec = c.spec;
    spec.environment = env;
    const MissionResult r = RunMission(vehicle, gains, spec);
    if (!r.ok) {
      p.message = "the run failed: " + r.message;
      return p;
    }
    const DiveClimbAnalysis a = AnalyseDiveClimb(r.samples, c.request);
    if (!a.metrics.valid) {
      p.message = a.metrics.message;
      return p;
    }
    p.metrics = ToMetricVector(a.metrics);
    p.ok = true;
  } catch (const Interrupted&) {
    throw;  // SIGINT / SIGTERM: not a failed candidate
  } catch (const std::exception& e) {
    p.message = e.what();
  }
  return p;
}

double ManoeuvreSigmas::Of(int metric) const {
  if (metric <= kClimbRate) return rate_mps;
  if (metric <= kClimbTrajectory) return trajectory_rad;
  return pitch_rad;
}

bool ManoeuvreFitOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& w) {
    if (why) *why = w;
    return false;
  };
  if (!(sigmas.rate_mps > 0 && sigmas.trajectory_rad > 0 && sigmas.pitch_rad > 0))
    return fail("the metric sigmas must be positive");
  if (max_iterations < 1) return fail("max_iterations must be at least 1");
  if (!(fd_step > 0 && fd_step < 1)) return fail("fd_step must be in (0, 1)");
  if (!(function_tolerance > 0)) return fail("function_tolerance must be positive");
  if (!(min_relative_improvement >= 0 && min_relative_improvement < 1))
    return fail("min_relative_improvement must be in [0, 1)");
  if (!(min_absolute_improvement >= 0 && std::isfinite(min_absolute_improvement)))
    return fail("min_absolute_improvement must be finite and >= 0");
  return true;
}

ManoeuvreFit FitManoeuvres(const Vehicle& vehicle, const ControllerGains& gains,
    const std::vector<ManoeuvreParameter>& params, const std::vector<ManoeuvreCase>& cases,
    const ManoeuvreFitOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("manoeuvre fit options: " + why);
  if (cases.empty()) throw std::invalid_argument("manoeuvre fit: no case to fit");
  const int n = static_cast<int>(params.size());
  ManoeuvreFit fit;
  for (const ManoeuvreParameter& p : params) {
    fit.names.push_back(p.name);
    fit.units.push_back(p.def.unit);
  }
  std::vector<double> s(n, 0.0);
  for (int k = 0; k < n; ++k) s[k] = Clamp(params[k].def, 0.0);
  Evaluation cur = Evaluate(vehicle, gains, params, s, cases, options.sigmas, &fit.flights);
  if (!cur.ok) {
    fit.message = "the start does not fly: " + cur.message;
    return fit;
  }
  fit.chi2_start = cur.chi2;
  const Eigen::Index m = cur.r.size();
  Eigen::MatrixXd J(m, n);
  double lambda = 1e-3;
  bool have_j = false;
  for (fit.iterations = 0; n > 0 && fit.iterations < options.max_iterations; ++fit.iterations) {
    if (!have_j) {
      for (int k = 0; k < n; ++k) {
        std::vector<double> sp = s;
        double h = options.fd_step;
        if (s[k] + h > params[k].def.SUpper()) h = -h;  // step inside the bounds
        sp[k] = s[k] + h;
        const Evaluation e = Evaluate(vehicle, gains, params, sp, cases, options.sigmas, &fit.flights);
        if (!e.ok) {
          fit.message = "a difference step does not fly: " + e.message;
          J.col(k).setZero();
          continue;
        }
        J.col(k) = (e.r - cur.r) / h;
      }
      have_j = true;
    }
    const Eigen::MatrixXd H = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * cur.r;
    bool accepted = false;
    double decrease = 0, step = 0;
    for (int tries = 0; tries < 6; ++tries) {
      Eigen::MatrixXd A = H;
      for (int k = 0; k < n; ++k) A(k, k) += lambda * std::max(H(k, k), 1e-12);
      const Eigen::VectorXd ds = A.ldlt().solve(-g);
      std::vector<double> trial = s;
      for (int k = 0; k < n; ++k) trial[k] = Clamp(params[k].def, s[k] + ds(k));
      const Evaluation e = Evaluate(vehicle, gains, params, trial, cases, options.sigmas, &fit.flights);
      if (e.ok && e.chi2 < cur.chi2) {
        decrease = (cur.chi2 - e.chi2) / std::max(cur.chi2, 1e-300);
        for (int k = 0; k < n; ++k) step = std::max(step, std::abs(trial[k] - s[k]));
        s = trial;
        cur = e;
        lambda = std::max(lambda / 10, 1e-9);
        accepted = true;
        have_j = false;
        break;
      }
      lambda *= 10;
    }
    const bool exact = cur.chi2 < 1e-12 * static_cast<double>(m);
    if (!accepted || decrease < options.function_tolerance || step < options.step_tolerance || exact) {
      fit.converged = true;
      fit.message = !accepted ? "converged: no step lowers the cost"
                    : exact   ? "converged: the metrics are matched"
                              : "converged: the cost or the step is below its tolerance";
      ++fit.iterations;
      break;
    }
  }
  if (n == 0) fit.converged = true;
  if (!fit.converged)
    fit.message =
        fmt::format("stopped at the iteration limit ({}) before converging", options.max_iterations);
  // The Jacobian at the solution, for the statistics.
  if (!have_j && n > 0) {
    for (int k = 0; k < n; ++k) {
      std::vector<double> sp = s;
      double h = options.fd_step;
      if (s[k] + h > params[k].def.SUpper()) h = -h;
      sp[k] = s[k] + h;
      const Evaluation e = Evaluate(vehicle, gains, params, sp, cases, options.sigmas, &fit.flights);
      J.col(k) = e.ok ? Eigen::VectorXd((e.r - cur.r) / h) : Eigen::VectorXd::Zero(m);
    }
  }
  fit.ok = true;
  fit.chi2 = cur.chi2;
  fit.s = s;
  if (n > 0) {
    fit.identifiability = AnalyseInformation(J.transpose() * J, fit.names, options.identifiability);
    if (m < n)
      fit.identifiability.warnings.push_back(
          fmt::format("{} parameters from {} metrics: underdetermined", n, m));
  }
  for (int k = 0; k < n; ++k) {
    const ParameterDef& d = params[k].def;
    fit.value.push_back(d.FileValue(s[k]));
    fit.sigma.push_back(d.FileSigma(fit.identifiability.sigma(k)));
    const double tol = 1e-9 * std::max(1.0, std::abs(s[k]));
    fit.at_bound.push_back(std::abs(s[k] - d.SLower()) < tol || std::abs(s[k] - d.SUpper()) < tol);
  }
  return fit;
}

ManoeuvreCrossValidation CrossValidateManoeuvres(const Vehicle& vehicle, const ControllerGains& gains,
    const std::vector<std::string>& candidates, const std::vector<ManoeuvreCase>& cases,
    const ManoeuvreFitOptions& options, const std::function<void(const SelectionStep&)>& on_step) {
  if (cases.size() < 2)
    throw std::invalid_argument("manoeuvre cross-validation needs at least two cases");
  std::vector<ManoeuvreParameter> pool;
  for (const std::string& name : candidates)
    pool.push_back(ResolveManoeuvreParameter(name, vehicle, gains));
  ManoeuvreCrossValidation cv;
  for (const ManoeuvreCase& c : cases) {
    cv.labels.push_back(c.label);
    cv.measured.push_back(c.measured);
  }
  cv.baseline = PredictAll(vehicle, gains, {}, {}, cases, &cv.flights);
  for (std::size_t c = 0; c < cases.size(); ++c)
    if (!cv.baseline[c].ok) {
      cv.message = cases[c].label + ": the given vehicle does not fly it: " + cv.baseline[c].message;
      return cv;
    }
  // With nothing fitted every fold predicts the baseline: its held-out RMS is the RMS over all.
  cv.baseline_held_out_rms = HeldOutRms(cv.baseline, cases, -1, options.sigmas);
  double best = cv.baseline_held_out_rms;
  std::vector<ManoeuvreParameter> kept;
  std::vector<bool> used(pool.size(), false);
  for (int round = 1;; ++round) {
    int best_k = -1;
    std::vector<ManoeuvreFold> best_folds;
    double round_best =
        std::min(best * (1 - options.min_relative_improvement), best - options.min_absolute_improvement);
    for (std::size_t k = 0; k < pool.size(); ++k) {
      if (used[k]) continue;
      std::vector<ManoeuvreParameter> trial = kept;
      trial.push_back(pool[k]);
      std::vector<ManoeuvreFold> folds = RunFolds(vehicle, gains, trial, cases, options, &cv.flights);
      SelectionStep step;
      step.round = round;
      step.candidate = pool[k].name;
      step.held_out_rms = MeanHeldOut(folds);
      for (const ManoeuvreFold& f : folds) {
        if (!f.fit.converged && step.note.empty()) step.note = f.fit.message;
        step.fold_value.push_back(f.fit.ok ? f.fit.value.back() : std::nan(""));
        step.fold_sigma.push_back(f.fit.ok ? f.fit.sigma.back() : std::nan(""));
      }
      cv.steps.push_back(step);
      if (on_step) on_step(step);
      if (step.held_out_rms < round_best) {
        round_best = step.held_out_rms;
        best_k = static_cast<int>(k);
        best_folds = std::move(folds);
      }
    }
    if (best_k < 0) break;
    used[best_k] = true;
    kept.push_back(pool[best_k]);
    cv.kept.push_back(pool[best_k].name);
    best = round_best;
    cv.folds = std::move(best_folds);
    for (SelectionStep& st : cv.steps)
      if (st.round == round && st.candidate == pool[best_k].name) st.kept = true;
  }
  cv.held_out_rms = best;
  const std::size_t nc = cases.size();
  cv.held_out_prediction.assign(nc, MetricVector{});
  for (std::size_t c = 0; c < nc; ++c) {
    if (cv.folds.empty()) {
      cv.held_out_prediction[c] = cv.baseline[c].metrics;
      continue;
    }
    MetricVector sum{};
    int count = 0;
    for (const ManoeuvreFold& f : cv.folds) {
      if (f.train == static_cast<int>(c) || !f.predicted[c].ok) continue;
      for (int m = 0; m < kNumManoeuvreMetrics; ++m) sum[m] += f.predicted[c].metrics[m];
      ++count;
    }
    for (int m = 0; m < kNumManoeuvreMetrics; ++m) sum[m] /= std::max(count, 1);
    cv.held_out_prediction[c] = sum;
  }
  cv.ok = true;
  return cv;
}

}  // namespace simauv::identify
