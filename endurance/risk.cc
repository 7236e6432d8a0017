// Mission risk: Monte Carlo of each plan under the study's uncertainty, and its statistics.
#include "endurance/risk.h"

#include <Eigen/Dense>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

#include "core/parallel_for.h"
#include "core/quantity_table.h"
#include "core/units.h"
#include "endurance/risk_statistics.h"
#include "endurance/steady_tables.h"

namespace simauv::endurance {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// The physical interval of each case input (a law is truncated to it).
struct Bounds {
  double lo, hi;
};
constexpr Bounds kCapacityBounds{0, kInf};
constexpr Bounds kHealthBounds{1e-3, 1.0};
constexpr Bounds kColdBounds{1e-3, 1.2};
constexpr Bounds kHotelBounds{0, kInf};
constexpr Bounds kDensityBounds{900, 1100};

double Draw(const Distribution& law, double plan_value, Bounds b, double u) {
  Distribution d = law.Centered(plan_value);
  d.min = std::max(d.min, b.lo);
  d.max = std::min(d.max, b.hi);
  return std::clamp(d.Quantile(u), b.lo, b.hi);
}

// The leg's current as sampled: along-track (> 0 following) and cross-track components.
struct LegCurrent {
  double length_m = 0, along_mps = 0, cross_mps = 0;
};

struct Walk {
  bool feasible = true;
  double range_m = 0;
  double route_energy_J = 0;
};

// Flies the legs in order at through-water speed V drawing battery power P, crabbing into the
// cross-track current: ground speed along the track w = sqrt(V^2 - c_x^2) + c_a.  Beyond the
// route the last leg's conditions continue.  A leg the vehicle cannot make good on (w below
// min_sog) ends the range at its start and makes the route infeasible.
Walk WalkLegs(const std::vector<LegCurrent>& legs, double V, double P, double usable_J, double min_sog) {
  Walk w;
  double energy = 0, distance = 0;
  bool spent = false;
  double last_w = 0;
  for (const LegCurrent& leg : legs) {
    const double ground = std::abs(leg.cross_mps) < V
                              ? std::sqrt(V * V - leg.cross_mps * leg.cross_mps) + leg.along_mps
                              : -kInf;
    if (!(ground >= min_sog)) {
      w.feasible = false;
      if (!spent) w.range_m = distance;
      w.route_energy_J = kInf;
      return w;
    }
    const double e = P * leg.length_m / ground;
    if (!spent && energy + e > usable_J) {
      w.range_m = distance + (usable_J - energy) * ground / P;
      spent = true;
    }
    energy += e;
    distance += leg.length_m;
    last_w = ground;
  }
  w.route_energy_J = energy;
  if (!spent) w.range_m = distance + (usable_J - energy) * last_w / P;
  return w;
}

// What every evaluation shares, built once.
struct Context {
  const Vehicle& vehicle;
  const ControllerGains& gains;
  const Study& study;
  const StudyResult& plans;
  const Uncertainty& u;
  RiskInputs inputs;
  int blocks = 1;
  bool needs_trim = false;  // the sampled inputs change the trim: no shared table
  std::unique_ptr<SteadyTables> tables;
  std::vector<QuantityRow> rows;  // identified parameters
  Eigen::MatrixXd factor;         // theta = theta_hat + factor z (file units)
  IntegratorOptions integrator;
};

std::vector<double> PointOf(const Context& c, int block, int sample) {
  const int dims = c.inputs.dims;
  if (block == 0) return UnitSample(c.u.seed, 0, sample, dims);
  std::vector<double> b = UnitSample(c.u.seed, 1, sample, dims);
  if (block == 1) return b;
  std::vector<double> a = UnitSample(c.u.seed, 0, sample, dims);
  const RiskFactor& f = c.inputs.factors[block - 2];
  for (int d = f.first_dim; d < f.first_dim + f.dims; ++d) a[d] = b[d];
  return a;
}

RiskSample Evaluate(const Context& c, int plan, int block, int sample) {
  RiskSample s;
  s.plan = plan;
  s.block = block;
  s.sample = sample;
  const CaseResult& r = c.plans.cases[plan];
  if (r.status != CaseStatus::kOk) return s;
  s.evaluated = true;
  const std::vector<double> x = PointOf(c, block, sample);
  const Uncertainty& u = c.u;
  const StudyOptions& o = c.study.options;
  CaseSpec spec = r.spec;
  spec.capacity_kWh = r.conditions.capacity_J / kJPerKWh;
  spec.hotel_W = r.conditions.hotel_W;
  std::vector<double> values;
  int d = 0;
  if (u.capacity_kWh)
    values.push_back(
        spec.capacity_kWh = Draw(*u.capacity_kWh, spec.capacity_kWh, kCapacityBounds, x[d++]));
  if (u.capacity_fraction)
    values.push_back(spec.capacity_fraction =
                         Draw(*u.capacity_fraction, spec.capacity_fraction, kHealthBounds, x[d++]));
  if (u.temperature_factor)
    values.push_back(spec.temperature_factor =
                         Draw(*u.temperature_factor, spec.temperature_factor, kColdBounds, x[d++]));
  if (u.hotel_W) values.push_back(spec.hotel_W = Draw(*u.hotel_W, spec.hotel_W, kHotelBounds, x[d++]));
  Environment env;
  env.rho_kgpm3 = o.water_density_kgpm3;
  if (u.water_density_kgpm3)
    values.push_back(
        env.rho_kgpm3 = Draw(*u.water_density_kgpm3, env.rho_kgpm3, kDensityBounds, x[d++]));
  std::vector<LegCurrent> legs;
  if (u.legs.empty()) {
    legs.push_back({o.route_length_m, r.conditions.current_mps, 0});
  } else {
    for (const RouteLeg& leg : u.legs) {
      Distribution speed;
      speed.mean = leg.current_mps;
      speed.sd = leg.current_sd_mps;
      speed.min = 0;
      const double c_mps = std::max(0.0, speed.Quantile(x[d++]));
      const double dir = leg.direction_rad + leg.direction_sd_rad * NormalQuantile(x[d++]);
      values.push_back(c_mps);
      values.push_back(dir * kDegPerRad);
      legs.push_back({leg.length_m, c_mps * std::cos(dir), c_mps * std::sin(dir)});
    }
  }
  CaseConditions cond;
  Vehicle v;
  try {
    v = CaseVehicle(c.vehicle, o, spec, &cond);
  } catch (const std::invalid_argument&) {
    s.feasible = false;
    s.route_energy_J = kInf;
    if (block == 0) s.inputs = values;
    return s;
  }
  if (u.identified) {
    const int n = static_cast<int>(c.rows.size());
    Eigen::VectorXd z(n);
    for (int k = 0; k < n; ++k) z(k) = NormalQuantile(x[d++]);
    const Eigen::VectorXd delta = c.factor * z;
    for (int k = 0; k < n; ++k) {
      const double file_value = u.identified->value[k] + delta(k);
      values.push_back(file_value);
      QuantityRef(v, c.rows[k]) = file_value / c.rows[k].file_factor;
    }
  }
  if (block == 0) s.inputs = values;
  s.usable_J = cond.usable_J;
  const double V = r.stw_mps;
  SteadyPerformancePoint point;
  const SteadyPerformance* table = c.tables ? c.tables->ForCase(plan) : nullptr;
  if (!c.needs_trim && table) {
    const CruiseModel model(v, env, o.quick_model, c.gains, cond.ballast, cond.depth_m, table);
    point = model.Performance(V);
  } else {
    point = TrimmedPerformance(
        v, env, QuickModelOptions(o.quick_model, c.gains, cond.ballast, cond.depth_m), V);
  }
  if (!point.ok || !point.within_motor_limits) {
    s.feasible = false;
    s.route_energy_J = kInf;
    return s;
  }
  const double P = point.ElectricalPower(v, cond.hotel_W);
  const Walk w = WalkLegs(legs, V, P, cond.usable_J, o.min_sog_mps);
  s.feasible = w.feasible;
  s.range_m = w.range_m;
  s.route_energy_J = w.route_energy_J;
  s.reserve_kept = w.feasible && w.route_energy_J <= cond.usable_J;
  if (block == 0 && sample < u.full_samples && r.spec.confirm) {
    s.full_flown = true;
    const FullSimulationFigures f = ConfirmByMission(v, c.gains, env, cond.ballast, V, 0.0, cond.depth_m,
        cond.usable_J, o.confirmation, c.integrator);
    s.full_ok = f.ok;
    if (f.ok) {
      s.full_power_W = f.power_W;
      const Walk fw = WalkLegs(legs, V, f.power_W, cond.usable_J, o.min_sog_mps);
      s.full_ok = fw.feasible;
      s.full_range_m = fw.range_m;
      s.full_route_energy_J = fw.route_energy_J;
      s.full_reserve_kept = fw.feasible && fw.route_energy_J <= cond.usable_J;
    }
  }
  return s;
}

int Blocks(const Study& study, const RiskInputs& in) {
  return study.uncertainty->sobol ? static_cast<int>(in.factors.size()) + 2 : 1;
}

Estimate Proportion(int k, int n) {
  const double p = n > 0 ? static_cast<double>(k) / n : kNaN;
  return {p, n > 0 ? std::sqrt(p * (1 - p) / n) : kNaN};
}

Quantiles QuantilesOf(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  Quantiles q;
  q.p5 = {SortedQuantile(x, 0.05), QuantileError(x, 0.05)};
  q.p50 = {SortedQuantile(x, 0.50), QuantileError(x, 0.50)};
  q.p95 = {SortedQuantile(x, 0.95), QuantileError(x, 0.95)};
  return q;
}

}  // namespace

RiskInputs DescribeInputs(const Uncertainty& u) {
  RiskInputs in;
  auto scalar = [&](const std::string& factor, const std::string& name) {
    in.factors.push_back({factor, in.dims, 1});
    in.scalars.push_back(name);
    ++in.dims;
  };
  if (u.capacity_kWh) scalar("battery capacity", "capacity_kWh");
  if (u.capacity_fraction) scalar("state of health", "capacity_fraction");
  if (u.temperature_factor) scalar("cold derating", "temperature_factor");
  if (u.hotel_W) scalar("hotel load", "hotel_W");
  if (u.water_density_kgpm3) scalar("water density", "water_density_kgpm3");
  for (std::size_t i = 0; i < u.legs.size(); ++i) {
    const std::string leg = "leg" + std::to_string(i + 1);
    in.factors.push_back({"current on " + leg, in.dims, 2});
    in.scalars.push_back(leg + "_current_mps");
    in.scalars.push_back(leg + "_current_direction_deg");
    in.dims += 2;
  }
  if (u.identified && !u.identified->names.empty()) {
    const int n = static_cast<int>(u.identified->names.size());
    in.factors.push_back({"identified parameters", in.dims, n});
    for (const std::string& name : u.identified->names) in.scalars.push_back(name);
    in.dims += n;
  }
  return in;
}

std::vector<double> UnitSample(unsigned long long seed, int stream, int sample, int dims) {
  const std::uint64_t key = SplitMix64(
      SplitMix64(seed) ^
      SplitMix64((static_cast<std::uint64_t>(stream) << 40) ^ static_cast<std::uint64_t>(sample)));
  std::mt19937_64 gen(key);
  std::vector<double> x(dims);
  for (double& xi : x) xi = (static_cast<double>(gen() >> 11) + 0.5) * 0x1.0p-53;
  return x;
}

std::vector<double> RiskSample::Pack() const {
  std::vector<double> p = {static_cast<double>(plan), static_cast<double>(block),
      static_cast<double>(sample), evaluated ? 1.0 : 0.0, feasible ? 1.0 : 0.0, range_m, route_energy_J,
      usable_J, reserve_kept ? 1.0 : 0.0, full_flown ? 1.0 : 0.0, full_ok ? 1.0 : 0.0, full_power_W,
      full_range_m, full_route_energy_J, full_reserve_kept ? 1.0 : 0.0,
      static_cast<double>(inputs.size())};
  p.insert(p.end(), inputs.begin(), inputs.end());
  return p;
}

RiskSample RiskSample::Unpack(const double* p, int n_inputs) {
  RiskSample s;
  s.plan = static_cast<int>(p[0]);
  s.block = static_cast<int>(p[1]);
  s.sample = static_cast<int>(p[2]);
  s.evaluated = p[3] != 0;
  s.feasible = p[4] != 0;
  s.range_m = p[5];
  s.route_energy_J = p[6];
  s.usable_J = p[7];
  s.reserve_kept = p[8] != 0;
  s.full_flown = p[9] != 0;
  s.full_ok = p[10] != 0;
  s.full_power_W = p[11];
  s.full_range_m = p[12];
  s.full_route_energy_J = p[13];
  s.full_reserve_kept = p[14] != 0;
  const int have = std::min(static_cast<int>(p[15]), n_inputs);
  s.inputs.assign(p + 16, p + 16 + have);
  return s;
}

long long RiskEvaluations(const Study& study) {
  if (!study.uncertainty) return 0;
  return static_cast<long long>(study.cases.size()) * study.uncertainty->samples *
         Blocks(study, DescribeInputs(*study.uncertainty));
}

std::vector<RiskSample> RunRiskSamples(const Vehicle& vehicle, const ControllerGains& gains,
    const Study& study, const StudyResult& plans, const RiskRunOptions& options) {
  if (!study.uncertainty) throw std::invalid_argument("the study has no uncertainty section");
  const Uncertainty& u = *study.uncertainty;
  std::string why;
  if (!u.IsValid(&why)) throw std::invalid_argument("uncertainty: " + why);
  if (plans.cases.size() != study.cases.size())
    throw std::invalid_argument("the plans are not this study's result");
  if (options.ranks < 1 || options.rank < 0 || options.rank >= options.ranks)
    throw std::invalid_argument("rank out of range");
  Context c{vehicle, gains, study, plans, u, DescribeInputs(u), 1, false, nullptr, {}, {}, {}};
  c.blocks = Blocks(study, c.inputs);
  c.integrator = options.integrator;
  c.needs_trim = u.water_density_kgpm3.has_value() || (u.identified && !u.identified->names.empty()) ||
                 study.options.quick_model != QuickModel::kSteady;
  if (!c.needs_trim) c.tables = std::make_unique<SteadyTables>(vehicle, study);
  if (u.identified) {
    const int n = static_cast<int>(u.identified->names.size());
    Eigen::MatrixXd cov(n, n);
    for (int i = 0; i < n; ++i) {
      const std::optional<QuantityRow> row = FindQuantity(u.identified->names[i], vehicle);
      if (!row)
        throw std::invalid_argument("identified parameter '" + u.identified->names[i] +
                                    "' is not a quantity of the vehicle (core/quantity_table.h)");
      c.rows.push_back(*row);
      for (int j = 0; j < n; ++j)
        cov(i, j) = u.identified->sigma[i] * u.identified->correlation[i][j] * u.identified->sigma[j];
    }
    // The eigen-decomposition (not Cholesky): a near-singular covariance keeps its null directions.
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
    c.factor = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  }
  const long long per_plan = static_cast<long long>(u.samples) * c.blocks;
  const long long total = per_plan * static_cast<long long>(study.cases.size());
  std::vector<long long> mine;
  for (long long g = options.rank; g < total; g += options.ranks) mine.push_back(g);
  const int n = static_cast<int>(mine.size());
  std::vector<RiskSample> out(n);
  int threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, std::max(1, n));
  std::mutex progress_mutex;
  int done = 0;
  // Stops at SIGINT / SIGTERM (then Interrupted here) and rethrows a sample's exception.
  ParallelFor(n, threads, [&](int i) {
    const long long g = mine[i];
    const int plan = static_cast<int>(g / per_plan);
    const long long within = g % per_plan;
    out[i] =
        Evaluate(c, plan, static_cast<int>(within / u.samples), static_cast<int>(within % u.samples));
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      options.progress(++done, n);
    }
  });
  return out;
}

RiskResult SummarizeRisk(const Study& study, const StudyResult& plans, std::vector<RiskSample> samples) {
  if (!study.uncertainty) throw std::invalid_argument("the study has no uncertainty section");
  const Uncertainty& u = *study.uncertainty;
  RiskResult res;
  res.inputs = DescribeInputs(u);
  const int blocks = Blocks(study, res.inputs);
  const int P = static_cast<int>(study.cases.size());
  res.evaluations = static_cast<long long>(samples.size());
  // [plan][block][sample]
  std::vector<std::vector<std::vector<const RiskSample*>>> at(
      P, std::vector<std::vector<const RiskSample*>>(blocks, std::vector<const RiskSample*>(u.samples)));
  for (const RiskSample& s : samples) {
    if (s.plan < 0 || s.plan >= P || s.block < 0 || s.block >= blocks || s.sample < 0 ||
        s.sample >= u.samples)
      throw std::invalid_argument("a risk sample out of the study's range");
    at[s.plan][s.block][s.sample] = &s;
  }
  for (int p = 0; p < P; ++p) {
    RiskPlan rp;
    rp.plan = p;
    rp.label = study.cases[p].label;
    rp.series = study.cases[p].series;
    rp.stw_mps = p < static_cast<int>(plans.cases.size()) ? plans.cases[p].stw_mps : 0;
    for (int b = 0; b < blocks; ++b)
      for (const RiskSample* s : at[p][b])
        if (!s) throw std::invalid_argument("risk samples missing for case " + std::to_string(p));
    const std::vector<const RiskSample*>& A = at[p][0];
    rp.evaluated = A.front()->evaluated;
    if (!rp.evaluated) {
      res.plans.push_back(rp);
      continue;
    }
    const int n = u.samples;
    rp.samples = n;
    std::vector<double> range(n), energy(n);
    int kept = 0, stops = 0;
    int nf = 0, f_kept = 0, f_stops = 0;
    std::vector<double> ratio;
    for (int j = 0; j < n; ++j) {
      range[j] = A[j]->range_m;
      energy[j] = A[j]->route_energy_J;
      kept += A[j]->reserve_kept ? 1 : 0;
      stops += A[j]->feasible ? 0 : 1;
      if (A[j]->full_flown) {
        ++nf;
        ++res.full_flights;
        f_kept += A[j]->full_reserve_kept ? 1 : 0;
        f_stops += A[j]->full_ok ? 0 : 1;
        if (A[j]->full_ok && A[j]->feasible && A[j]->range_m > 0)
          ratio.push_back(A[j]->full_range_m / A[j]->range_m - 1);
      }
    }
    double m = 0;
    for (double x : range) m += x;
    m /= n;
    double ss = 0;
    for (double x : range) ss += (x - m) * (x - m);
    rp.sd_range_m = std::sqrt(ss / (n - 1));
    rp.mean_range_m = {m, rp.sd_range_m / std::sqrt(static_cast<double>(n))};
    rp.range_m = QuantilesOf(range);
    rp.route_energy_J = QuantilesOf(energy);
    rp.p_reserve_kept = Proportion(kept, n);
    rp.p_stop = Proportion(stops, n);
    rp.full_samples = nf;
    if (nf > 0) {
      rp.full_p_reserve_kept = Proportion(f_kept, nf);
      rp.full_p_stop = Proportion(f_stops, nf);
      double rm = 0, rs = 0;
      for (double x : ratio) rm += x;
      rm = ratio.empty() ? kNaN : rm / ratio.size();
      for (double x : ratio) rs += (x - rm) * (x - rm);
      rp.full_over_quick_range = {
          rm, ratio.size() > 1 ? std::sqrt(rs / (ratio.size() - 1) / ratio.size()) : kNaN};
    }
    const int k = static_cast<int>(res.inputs.scalars.size());
    for (int i = 0; i < k; ++i) {
      std::vector<double> xi(n);
      for (int j = 0; j < n; ++j)
        xi[j] = i < static_cast<int>(A[j]->inputs.size()) ? A[j]->inputs[i] : kNaN;
      rp.spearman.push_back(Spearman(xi, range));
    }
    const int F = static_cast<int>(res.inputs.factors.size());
    std::vector<double> score(F, 0);
    if (u.sobol) {
      std::vector<double> fB(n);
      for (int j = 0; j < n; ++j) fB[j] = at[p][1][j]->range_m;
      for (int f = 0; f < F; ++f) {
        std::vector<double> fAB(n);
        for (int j = 0; j < n; ++j) fAB[j] = at[p][2 + f][j]->range_m;
        const SobolEstimate s1 = SobolFirstOrder(range, fB, fAB), st = SobolTotal(range, fB, fAB);
        rp.sobol_first.push_back({s1.value, s1.error});
        rp.sobol_total.push_back({st.value, st.error});
        score[f] = s1.value;
      }
    } else {
      int scalar = 0;
      for (int f = 0; f < F; ++f) {
        const int count = res.inputs.factors[f].dims;
        for (int q = 0; q < count; ++q, ++scalar)
          score[f] = std::max(score[f], std::abs(rp.spearman[scalar]));
      }
    }
    rp.ranking.resize(F);
    for (int f = 0; f < F; ++f) rp.ranking[f] = f;
    std::stable_sort(
        rp.ranking.begin(), rp.ranking.end(), [&](int a, int b) { return score[a] > score[b]; });
    res.plans.push_back(rp);
  }
  return res;
}

}  // namespace simauv::endurance
