// The separating run: fly each manoeuvre with the current model, add its information, invert.
#include "identify/separation.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "identify/parameter_registry.h"
#include "identify/synthetic_logs.h"

namespace simauv::identify {

void SetManoeuvreRun(const Manoeuvre& m, SyntheticLogOptions* o) {
  SyntheticRunSpec spec;
  spec.sog_mps = m.schedule.front()[3];
  spec.heading_deg = m.schedule.front()[2];
  spec.depth_m = m.schedule.front()[1];
  spec.duration_s = m.duration_s;
  o->runs = {spec};
  o->schedules = {m.schedule};
}

std::vector<Manoeuvre> ManoeuvreList(double u, double z, double psi) {
  auto h = [&](double d) { return std::fmod(psi + d + 720.0, 360.0); };
  const double up = std::max(5.0, z - 10);
  const double slow = std::max(0.8, u - 0.4);
  return {
      {"speed steps",
          {{0, z, h(0), u}, {60, z, h(0), u + 0.5}, {120, z, h(0), slow}, {180, z, h(0), u + 0.5}}, 240},
      {"zig-zag",
          {{0, z, h(0), u}, {30, z, h(20), u}, {60, z, h(-20), u}, {90, z, h(20), u},
              {120, z, h(-20), u}, {150, z, h(20), u}, {180, z, h(-20), u}, {210, z, h(0), u}},
          240},
      {"dive-climb", {{0, z, h(0), u}, {40, z + 15, h(0), u}, {120, up, h(0), u}, {200, z, h(0), u}},
          240},
      {"turn", {{0, z, h(0), u}, {40, z, h(90), u}, {120, z, h(180), u}, {200, z, h(270), u}}, 240},
  };
}

namespace {

Eigen::MatrixXd PseudoInverse(const Eigen::MatrixXd& S) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (S + S.transpose()));
  const double lmax = es.eigenvalues().size() ? std::max(es.eigenvalues().maxCoeff(), 1e-300) : 1.0;
  Eigen::VectorXd d(es.eigenvalues().size());
  for (int i = 0; i < d.size(); ++i)
    d(i) = es.eigenvalues()(i) > 1e-12 * lmax ? 1 / es.eigenvalues()(i)
                                              : std::numeric_limits<double>::infinity();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(S.rows(), S.cols());
  for (int i = 0; i < d.size(); ++i) {
    if (!std::isfinite(d(i))) {
      // A null direction: infinite variance along it (kept finite elsewhere).
      out += 1e300 * es.eigenvectors().col(i) * es.eigenvectors().col(i).transpose();
      continue;
    }
    out += d(i) * es.eigenvectors().col(i) * es.eigenvectors().col(i).transpose();
  }
  return out;
}

double MedianInterval(const LoggedRun& r) {
  std::vector<double> d;
  for (std::size_t k = 1; k < r.t_s.size(); ++k) d.push_back(r.t_s[k] - r.t_s[k - 1]);
  if (d.empty()) return 0.5;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

}  // namespace

void SuggestSeparatingRuns(const LogProblem& P, const ControllerGains& gains, LogEffectSearch* search) {
  if (search->confusions.empty() || !search->final.ok) return;
  const LogFitResult& fin = search->final;
  const Vehicle corrected = VehicleWithValues(P.vehicle(), fin.defs, fin.state.s);
  // The base of the manoeuvres: the runs' mean through-water speed and depth, the first
  // run's heading.
  double su = 0, sz = 0;
  long n = 0;
  for (const LoggedRun& r : P.runs())
    for (std::size_t j = 0; j < r.size(); ++j) {
      su += r.Has(kChU) ? r.y[kChU][j] : (r.Has(kChStw) ? r.y[kChStw][j] : 1.5);
      sz += r.Has(kChDepth) ? r.y[kChDepth][j] : 30.0;
      ++n;
    }
  const LoggedRun& r0 = P.runs().front();
  const double psi0 = r0.Has(kChHeading) ? r0.y[kChHeading][0] * kDegPerRad : 0.0;
  const double dt = std::clamp(MedianInterval(r0), 0.05, 10.0);
  const double inflate =
      fin.n_eff > 0 ? std::sqrt(static_cast<double>(fin.n_residuals) / fin.n_eff) : 1.0;

  // Fly each manoeuvre once with the corrected model (noise-free: only its Jacobian is used).
  struct Flown {
    std::string name;
    std::vector<LoggedRun> runs;
  };
  std::vector<Flown> flown;
  for (const Manoeuvre& m : ManoeuvreList(su / std::max(n, 1L), sz / std::max(n, 1L), psi0)) {
    SyntheticLogOptions o;
    SetManoeuvreRun(m, &o);
    o.output_interval_s = dt;
    o.plane_noise_rad = 0;
    o.rpm_noise = 0;
    const SyntheticLog log = MakeSyntheticLog(corrected, gains, o);
    if (!log.ok) continue;
    std::vector<LoggedRun> runs = log.clean;
    // Log the same channels as the runs in hand.
    for (LoggedRun& r : runs)
      for (int c = 0; c < kNumLogChannels; ++c)
        if (!r0.Has(static_cast<Channel>(c))) r.y[c].clear();
    flown.push_back({m.name, std::move(runs)});
  }
  if (flown.empty()) return;

  for (Confusion& cf : search->confusions) {
    // The final model's parameters plus the rival's (at its reference), as one list.
    std::vector<ParameterDef> all = fin.defs;
    std::vector<double> s_all = fin.state.s;
    std::vector<ParameterDef> extra;
    if (!cf.other_accepted)
      for (const CandidateEffect& c : CandidateLibrary())
        if (c.name == cf.other) {
          std::vector<ParameterDef> d;
          for (const auto& nm : c.parameters) d.push_back(ResolveParameter(nm, P.vehicle()));
          extra = P.Expand(d);
        }
    for (const ParameterDef& e : extra) all.push_back(e), s_all.push_back(0.0);
    // The parameter of interest: the rival's first shared parameter, else the effect's.
    auto first_shared = [&](const std::string& effect) {
      for (const CandidateEffect& c : CandidateLibrary())
        if (c.name == effect)
          for (std::size_t k = 0; k < all.size(); ++k)
            for (const auto& nm : c.parameters)
              if (all[k].name == nm && !all[k].per_run) return static_cast<int>(k);
      return -1;
    };
    int target = first_shared(cf.other);
    if (target < 0) target = first_shared(cf.effect);
    if (target < 0) continue;
    const ReducedInformation now = P.Score(fin.defs, fin.state, extra, fin.sigma);
    const Eigen::MatrixXd cov_now = PseudoInverse(now.S);
    cf.parameter = all[target].Label();
    cf.unit = all[target].unit;
    const double v_now = cov_now(target, target);
    cf.sigma_now = v_now > 1e100 ? std::numeric_limits<double>::infinity()
                                 : all[target].FileSigma(std::sqrt(std::max(0.0, v_now))) * inflate;
    double best = std::numeric_limits<double>::infinity();
    for (const Flown& f : flown) {
      // The new run's parameters: every shared one, and one copy of each per-run one for it.
      const LogProblem Q(P.vehicle(), Environment{}, f.runs, P.options());
      std::vector<ParameterDef> dq;
      std::vector<double> sq;
      std::vector<int> to_all;  // index in `all`, -1 for the new run's own per-run parameters
      std::map<std::string, bool> per_run_done;
      for (std::size_t k = 0; k < all.size(); ++k) {
        ParameterDef d = all[k];
        if (d.per_run) {
          if (per_run_done[d.name]) continue;
          per_run_done[d.name] = true;
          d.run = 0;
          d.run_label = f.runs.front().label;
          dq.push_back(d);
          sq.push_back(0.0);
          to_all.push_back(-1);
        } else {
          dq.push_back(d);
          sq.push_back(s_all[k]);
          to_all.push_back(static_cast<int>(k));
        }
      }
      LogFitState start;
      start.s = sq;
      const LogFitResult states = Q.Fit(dq, &start, fin.sigma, {}, std::vector<bool>(dq.size(), true));
      if (!states.ok) continue;
      const ReducedInformation add = Q.Score(dq, states.state, {}, fin.sigma);
      // Eliminate the new run's own per-run parameters (nuisance for the shared ones).
      std::vector<int> keep, drop;
      for (std::size_t k = 0; k < dq.size(); ++k)
        (to_all[k] >= 0 ? keep : drop).push_back(static_cast<int>(k));
      Eigen::MatrixXd Skk(keep.size(), keep.size());
      for (std::size_t i = 0; i < keep.size(); ++i)
        for (std::size_t j = 0; j < keep.size(); ++j) Skk(i, j) = add.S(keep[i], keep[j]);
      if (!drop.empty()) {
        Eigen::MatrixXd Skd(keep.size(), drop.size()), Sdd(drop.size(), drop.size());
        for (std::size_t i = 0; i < keep.size(); ++i)
          for (std::size_t j = 0; j < drop.size(); ++j) Skd(i, j) = add.S(keep[i], drop[j]);
        for (std::size_t i = 0; i < drop.size(); ++i)
          for (std::size_t j = 0; j < drop.size(); ++j) Sdd(i, j) = add.S(drop[i], drop[j]);
        Skk -= Skd * Sdd.completeOrthogonalDecomposition().pseudoInverse() * Skd.transpose();
      }
      Eigen::MatrixXd S = now.S;
      for (std::size_t i = 0; i < keep.size(); ++i)
        for (std::size_t j = 0; j < keep.size(); ++j) S(to_all[keep[i]], to_all[keep[j]]) += Skk(i, j);
      const Eigen::MatrixXd cov = PseudoInverse(S);
      const double v = cov(target, target);
      const double sg = v > 1e100 ? std::numeric_limits<double>::infinity()
                                  : all[target].FileSigma(std::sqrt(std::max(0.0, v))) * inflate;
      cf.sigma_by_manoeuvre.push_back({f.name, sg});
      if (sg < best) best = sg, cf.manoeuvre = f.name, cf.sigma_with = sg;
    }
  }
}

}  // namespace simauv::identify
